// The refinement planner (where a sweep adds points) and the schedulers of tasks that wait for
// others: run_all_tasks on threads, TaskQueue (the MPI coordinator's and the runner's), and
// shard_tasks keeping linked tasks in one shard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/study/frf_intervals.hpp"
#include "pdamp/study/point_study.hpp"
#include "pdamp/study/sweep_refinement.hpp"

namespace pdamp::study {
namespace {

// |X| of a linear SDOF of natural frequency fn and damping ratio z (unit static deflection).
double sdof(double f, double fn = 20.0, double z = 0.02) {
  const double r = f / fn;
  return 1.0 / std::hypot(1 - r * r, 2 * z * r);
}

// Runs the planner round after round as a study does (each round planned from all points so
// far); returns the points added and whether the curve was resolved within `budget`.
struct Refined {
  std::vector<double> f, a;
  std::size_t added = 0;
  bool resolved = false;
};
Refined refine(std::vector<double> f, double tol, std::size_t budget, double fn = 20.0) {
  Refined r;
  r.f = f;
  for (double x : f) r.a.push_back(sdof(x, fn));
  for (std::size_t used = 0; used < budget; used += kRefineRoundPoints) {
    const RefineRound round = plan_refinement_round(r.f, r.a, tol);
    for (const auto& s : round)
      if (s) {
        r.f.push_back(*s);
        r.a.push_back(sdof(*s, fn));
        ++r.added;
      }
  }
  r.resolved = refinement_resolved(r.f, r.a, tol);
  return r;
}

TEST(SweepRefinement, SlotsAreAPureFunctionOfTheSamples) {
  const std::vector<double> f = {15.0, 17.5, 20.0, 22.5, 25.0};
  std::vector<double> a;
  for (double x : f) a.push_back(sdof(x));
  const RefineRound one = plan_refinement_round(f, a, 0.005);
  // The same samples in another order (a journal read back, another rank) plan the same bits.
  std::vector<double> fr(f.rbegin(), f.rend()), ar(a.rbegin(), a.rend());
  const RefineRound two = plan_refinement_round(fr, ar, 0.005);
  for (std::size_t s = 0; s < kRefineRoundPoints; ++s) {
    ASSERT_EQ(one[s].has_value(), two[s].has_value());
    if (one[s]) EXPECT_EQ(*one[s], *two[s]);
  }
  // On this grid the peak sample is 20 Hz: both sides are 2.5 Hz wide (> 0.005 x 20 Hz), so the
  // round proposes their midpoints; the half-power crossings (19.6 and 20.4 Hz) lie in the same
  // intervals, so those slots would repeat a frequency and are not needed.
  ASSERT_TRUE(one[0] && one[1]);
  EXPECT_EQ(*one[0], 18.75);
  EXPECT_EQ(*one[1], 21.25);
  EXPECT_FALSE(one[2]);
  EXPECT_FALSE(one[3]);
}

TEST(SweepRefinement, ConvergesToTheToleranceOnALinearPeak) {
  const double tol = 0.005;
  const Refined r = refine({15.0, 17.5, 20.0, 22.5, 25.0}, tol, 40);
  ASSERT_TRUE(r.resolved);
  EXPECT_LE(r.added, 40u);
  // Resolved means: the samples beside the highest are within tol f_r of it, and the
  // interpolated peak then sits within a small fraction of that of the true one. The SDOF peak
  // is at f_n sqrt(1 - 2 z^2) = 19.992 Hz, amplitude 1 / (2 z sqrt(1 - z^2)) = 25.005.
  const PeakMetrics m = peak_metrics(
      [&] {
        std::vector<double> f = r.f;
        std::sort(f.begin(), f.end());
        return f;
      }(),
      [&] {
        std::vector<double> f = r.f, a;
        std::sort(f.begin(), f.end());
        for (double x : f) a.push_back(sdof(x));
        return a;
      }());
  const double fr = 20.0 * std::sqrt(1 - 2 * 0.02 * 0.02), xr = 1.0 / (2 * 0.02 * std::sqrt(1 - 0.02 * 0.02));
  EXPECT_NEAR(m.frequency / fr, 1.0, tol);
  EXPECT_NEAR(m.amplitude / xr, 1.0, tol);
  // Once resolved, every later round needs nothing (the budget's rest is recorded as skipped).
  const RefineRound after = plan_refinement_round(r.f, r.a, tol);
  for (const auto& s : after) EXPECT_FALSE(s.has_value());
}

TEST(SweepRefinement, StopsAtTheBudget) {
  // 2.5 Hz spacing to 0.0005 x 20 Hz = 0.01 Hz takes 8 halvings per side: 8 rounds, more than 2.
  const Refined r = refine({15.0, 17.5, 20.0, 22.5, 25.0}, 0.0005, 8);
  EXPECT_FALSE(r.resolved);
  EXPECT_LE(r.added, 8u);
  EXPECT_GE(r.added, 4u);  // both rounds added both sides of the peak
}

TEST(SweepRefinement, APeakAtTheSweepEndIsRefinedInwardOnly) {
  const std::vector<double> f = {20.0, 22.5, 25.0};
  std::vector<double> a;
  for (double x : f) a.push_back(sdof(x));
  const RefineRound r = plan_refinement_round(f, a, 0.005);
  EXPECT_FALSE(r[0]);  // nothing below the first sample
  ASSERT_TRUE(r[1]);
  EXPECT_EQ(*r[1], 21.25);
}

TEST(FrfIntervals, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(30), 2.042);
  // The expansion beyond the table: t(60) = 2.0003, t(120) = 1.9799 (tables), to 1e-3.
  EXPECT_NEAR(student_t_975(60), 2.0003, 1e-3);
  EXPECT_NEAR(student_t_975(120), 1.9799, 1e-3);
  EXPECT_TRUE(std::isnan(student_t_975(0)));
  // u = s / sqrt(n); a linear point is exact; one block has no spread.
  EXPECT_DOUBLE_EQ(point_standard_error(0.4, 4, false), 0.2);
  EXPECT_EQ(point_standard_error(0.4, 4, true), 0.0);
  EXPECT_TRUE(std::isnan(point_standard_error(0.4, 1, false)));
}

TEST(FrfIntervals, ResolutionTermShrinksWithTheSpacingAndCoversTheTruth) {
  // Noise-free samples of a linear SDOF: the interval is the resolution term alone. It must hold
  // the true peak at every spacing (the inverse-square model is exact here, so the term is the
  // |X|-parabola's own error), and shrink as the spacing does.
  const double fr = 20.0 * std::sqrt(1 - 2 * 0.02 * 0.02), xr = 1.0 / (2 * 0.02 * std::sqrt(1 - 0.02 * 0.02));
  double last = 1e300;
  for (double h : {1.0, 0.5, 0.25, 0.1}) {
    std::vector<double> f, a, u;
    std::vector<int> b;
    for (double x = 15.0 + 0.37 * h; x <= 25.0; x += h) {
      f.push_back(x);
      a.push_back(sdof(x));
      u.push_back(0.0);
      b.push_back(2);
    }
    const PeakMetrics m = peak_metrics(f, a);
    const PeakIntervals i = peak_intervals(f, a, u, b, m);
    EXPECT_LE(i.frequency.low, fr * (1 + 1e-12)) << h;
    EXPECT_GE(i.frequency.high, fr * (1 - 1e-12)) << h;
    EXPECT_LE(i.amplitude.low, xr * (1 + 1e-12)) << h;
    EXPECT_GE(i.amplitude.high, xr * (1 - 1e-12)) << h;
    const double width = i.amplitude.high - i.amplitude.low;
    EXPECT_LT(width, last) << h;
    last = width;
  }
}

TEST(FrfIntervals, DampingRatioIntervalStopsAtZero) {
  // A chaotic bed's points scatter by tens of per cent from block to block: on a lightly sampled
  // peak the propagated half-width of zeta can exceed zeta itself. Damping of a passive structure
  // with its dampers is never negative, so the interval's low end is 0 there; the high end keeps
  // the whole half-width (the same noise without the bound gives a negative low end, checked
  // through the symmetric high end).
  std::vector<double> f, a, u;
  std::vector<int> b;
  for (double x = 16.0; x <= 24.0; x += 1.0) {
    f.push_back(x);
    a.push_back(sdof(x));
    u.push_back(0.4 * sdof(x));
    b.push_back(2);
  }
  const PeakMetrics m = peak_metrics(f, a);
  ASSERT_TRUE(m.resolved);
  const PeakIntervals i = peak_intervals(f, a, u, b, m);
  EXPECT_EQ(i.damping_ratio.low, 0.0);
  EXPECT_GT(i.damping_ratio.high - m.damping_ratio, m.damping_ratio);
}

TEST(FrfIntervals, AScatterLargerThanThePeakGivesAnUnboundedReduction) {
  // A peak sample whose standard error exceeds its amplitude: the amplitude's interval starts at
  // 0 m (never below), and the reduction's low end is -inf dB, not a missing value.
  std::vector<double> f, a, u;
  std::vector<int> b;
  for (double x = 16.0; x <= 24.0; x += 0.5) {
    f.push_back(x);
    a.push_back(sdof(x));
    u.push_back(std::abs(x - 20.0) < 0.3 ? 2.0 * sdof(x) : 0.0);
    b.push_back(6);
  }
  const PeakMetrics m = peak_metrics(f, a);
  const PeakIntervals i = peak_intervals(f, a, u, b, m);
  EXPECT_EQ(i.amplitude.low, 0.0);
  const Interval r = reduction_interval_exact(i.amplitude, 2.0 * m.amplitude);
  EXPECT_TRUE(std::isinf(r.low) && r.low < 0) << r.low;
  EXPECT_NEAR(r.high, 20.0 * std::log10(i.amplitude.high / (2.0 * m.amplitude)), 1e-12);
}

// A study of fake points: each point's payload is its index; records the order in which tasks
// start and checks that every task it comes after is finished by then.
class FakeStudy : public PointStudy {
 public:
  explicit FakeStudy(std::vector<StudyTask> tasks, std::size_t points) { set_tasks(std::move(tasks), points); }
  std::string point_label(std::size_t p) const override { return std::to_string(p); }
  std::string point_identity(std::size_t p) const override { return std::to_string(p); }
  std::uint64_t task_steps(std::size_t) const override { return 1; }
  std::vector<std::size_t> started;
  bool order_violated = false;

 protected:
  void run_task(std::size_t task, const TaskContext& context) override {
    {
      std::lock_guard lock(mutex_);
      for (std::size_t a : tasks()[task].after)
        if (!task_done(a)) order_violated = true;
      started.push_back(task);
    }
    for (std::size_t p : tasks()[task].points) context.done(p, std::to_string(p));
  }
  void store(std::size_t, std::string_view) override {}

 private:
  std::mutex mutex_;
};

// Two "runs" of three tasks: two requested points, then two rounds of one slot each.
std::vector<StudyTask> linked_tasks() {
  std::vector<StudyTask> t;
  for (std::size_t run = 0; run < 2; ++run) {
    const std::size_t b = t.size();
    t.push_back({{b}, 5.0, {}});
    t.push_back({{b + 1}, 4.0, {}});
    t.push_back({{b + 2}, 9.0, {b, b + 1}});      // the most costly, but it must wait
    t.push_back({{b + 3}, 9.0, {b, b + 1, b + 2}});
  }
  return t;
}

TEST(TaskScheduling, RunAllTasksHonoursDependenciesOnThreads) {
  for (int jobs : {1, 2, 4}) {
    FakeStudy s(linked_tasks(), 8);
    run_all_tasks(s, jobs, true);
    EXPECT_TRUE(s.complete()) << jobs;
    EXPECT_FALSE(s.order_violated) << jobs;
    EXPECT_EQ(s.started.size(), 8u);
  }
}

TEST(TaskScheduling, QueueHandsOutOnlyReadyTasksAndSaysWhenToWait) {
  FakeStudy s(linked_tasks(), 8);
  TaskQueue q(s, longest_first(s.tasks()));
  // Longest first, but tasks 2, 3, 6, 7 wait: the ready ones come first.
  std::vector<std::size_t> got;
  while (auto t = q.next()) got.push_back(*t);
  EXPECT_EQ(got, (std::vector<std::size_t>{0, 4, 1, 5}));
  EXPECT_TRUE(q.waiting());  // handed out, not finished: ask again
  s.accept(0, "0");
  s.accept(1, "1");
  auto t = q.next();
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 2u);
  EXPECT_FALSE(q.next());  // 3 waits for 2, run 1 for its points
  s.accept(4, "4");
  s.accept(5, "5");
  s.accept(2, "2");
  got.clear();
  while (auto n = q.next()) got.push_back(*n);
  EXPECT_EQ(got, (std::vector<std::size_t>{3, 6}));  // both cost 9: by index
  s.accept(6, "6");
  s.accept(3, "3");
  EXPECT_EQ(q.next(), std::optional<std::size_t>(7));
  s.accept(7, "7");
  EXPECT_FALSE(q.next());
  EXPECT_FALSE(q.waiting());
  EXPECT_TRUE(q.empty());
}

TEST(TaskScheduling, QueueDoesNotWaitForTasksNobodyRuns) {
  // A task whose dependency is not in the queue and not finished can never start: no waiting.
  FakeStudy s(linked_tasks(), 8);
  TaskQueue q(s, {2});
  EXPECT_FALSE(q.next());
  EXPECT_FALSE(q.waiting());
}

TEST(TaskScheduling, ShardsKeepLinkedTasksTogether) {
  const std::vector<StudyTask> t = linked_tasks();
  std::set<std::size_t> all;
  for (std::size_t shard = 1; shard <= 2; ++shard) {
    const std::vector<std::size_t> mine = shard_tasks(t, shard, 2);
    EXPECT_EQ(mine.size(), 4u);  // one run each: the groups cost the same
    for (std::size_t x : mine) {
      all.insert(x);
      for (std::size_t a : t[x].after) EXPECT_TRUE(std::count(mine.begin(), mine.end(), a)) << x << " " << a;
    }
  }
  EXPECT_EQ(all.size(), t.size());
  // Tasks with no links are dealt one by one, as before: longest first to the least loaded.
  const std::vector<StudyTask> free = {{{0}, 3.0, {}}, {{1}, 2.0, {}}, {{2}, 2.0, {}}, {{3}, 1.0, {}}};
  EXPECT_EQ(shard_tasks(free, 1, 2), (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(shard_tasks(free, 2, 2), (std::vector<std::size_t>{1, 2}));
}

const char* kSdofCase = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.02, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.012] }
particles = { diameter = 0.002, count = 4 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 2.0
[[response]]
point = [0, 0, 0]
)";

std::string refine_error(const std::string& sweep) {
  try {
    (void)config::read_case_text(std::string(kSdofCase) + "[sweep]\nfrequencies = [19.0, 20.0]\n" + sweep, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepRefinementConfig, DefaultsRoundingAndRanges) {
  const auto c = config::read_case_text(std::string(kSdofCase) + "[sweep]\nfrequencies = [19.0, 20.0]\n", "case.toml");
  EXPECT_TRUE(c.sweep.refine);
  EXPECT_EQ(c.sweep.refine_tolerance, 0.005);
  EXPECT_EQ(c.sweep.refine_points, 24);
  const auto r = config::read_case_text(
      std::string(kSdofCase) + "[sweep]\nfrequencies = [19.0, 20.0]\nrefine_points = 5\n", "case.toml");
  EXPECT_EQ(r.sweep.refine_points, 8);  // whole rounds of 4
  EXPECT_NE(refine_error("refine_tolerance = 0.0\n").find("sweep.refine_tolerance"), std::string::npos);
  EXPECT_NE(refine_error("refine_tolerance = 0.7\n").find("sweep.refine_tolerance"), std::string::npos);
  EXPECT_NE(refine_error("refine_points = -4\n").find("sweep.refine_points"), std::string::npos);
  EXPECT_NE(refine_error("refine = 1\n").find("sweep.refine"), std::string::npos);
}

}  // namespace
}  // namespace pdamp::study

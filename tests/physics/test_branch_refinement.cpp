// Refinement along a continuation branch. An SDOF (f_n = 19.07 Hz with the cavity, zeta = 1 %)
// carries a 12 x 12 x 30 mm box holding one 10 mm sphere: an impact damper whose sphere rattles
// over a 20 mm gap near resonance. Swept up from 15 to 23 Hz at 1 Hz, 1 N, the branch follows
// the impacting response past the resonance and drops from it between 21 and 22 Hz (a factor of
// about 2.3 where the linear curve changes by 1.6: a jump, branch_jumps.hpp). With refinement on,
// the run's slots bisect the jump until its interval is narrower than sweep.refine_tolerance x f;
// a branch stopped (before its last requested point, or after its second slot) and resumed from
// its journal and its checkpoints gives the same bytes as one run through.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp {
namespace {

config::CaseConfig impact_branch(bool refine) {
  const std::string text = R"(
[structure]
kind = "sdof"
sdof = { mass = 0.5, stiffness = 7895.6835, damping_ratio = 0.01, axis = "z" }
[[damper]]
cavity = { shape = "box", size = [0.012, 0.012, 0.03] }
attachment = { mass = 0.05 }
particles = { diameter = 0.01, youngs_modulus = 2.0e8, count = 1 }
[excitation]
kind = "force"
point = [0, 0, 0]
amplitude = 1.0
[sweep]
frequencies = [15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 22.0, 23.0]
mode = "up"
min_cycles = 4
block_cycles = 2
max_cycles = 10
refine = )" + std::string(refine ? "true" : "false") + R"(
[[response]]
point = [0, 0, 0]
)";
  return config::read_case_text(text, "impact_branch.toml");
}

study::FrfStudyOptions quiet() {
  study::FrfStudyOptions o;
  o.quiet = true;
  o.plot = false;
  return o;
}

// Runs `s` on one worker as the runner does (the journal is `journal`, in finishing order;
// checkpoints are kept with the identity their point had when written and given back only to a
// point of the same identity); stops once `stop_after` points have finished in this call (0: never).
struct Store {
  std::vector<std::pair<std::size_t, std::string>> journal;
  std::map<std::size_t, std::pair<std::string, std::string>> checkpoints;  // point: identity, state
};

std::vector<std::size_t> run_study(study::FrfStudy& s, Store& store, std::size_t stop_after) {
  std::vector<std::size_t> order, finished;
  for (std::size_t t = 0; t < s.tasks().size(); ++t)
    if (!s.task_done(t)) order.push_back(t);
  study::TaskQueue queue(s, order);
  std::atomic<int> stop{0};
  study::TaskHooks hooks;
  hooks.next_task = [&] { return queue.next(); };
  hooks.waiting = [&] { return queue.waiting(); };
  hooks.on_point = [&](std::size_t p, const std::string& payload) {
    store.journal.emplace_back(p, payload);
    finished.push_back(p);
    if (stop_after > 0 && finished.size() == stop_after) stop = 1;
  };
  hooks.on_checkpoint = [&](std::size_t p, std::uint64_t, const std::string& state) {
    store.checkpoints[p] = {s.point_identity(p), state};
  };
  hooks.resume_state = [&](std::size_t p) {
    const auto it = store.checkpoints.find(p);
    return it != store.checkpoints.end() && it->second.first == s.point_identity(p) ? it->second.second
                                                                                     : std::string();
  };
  hooks.stop = &stop;
  s.run(1, hooks);
  return finished;
}

TEST(BranchRefinement, SlotsBisectTheJumpOfAnUpSweep) {
  const auto c = impact_branch(true);
  const auto r = study::run_frf_study(c, quiet());
  const study::CaseResult& cr = r.cases.at(0);
  ASSERT_TRUE(cr.jump) << "the impact damper's up branch drops from its impacting response";
  // Resolved: the planner stops once the interval is within tolerance x its midpoint (the budget
  // of 24 allows ~3 halvings of a 1 Hz step already at 4 points); without refinement on the branch
  // the interval is a whole 1 Hz requested step, 10x the tolerance's 0.11 Hz.
  const double width = cr.jump->high() - cr.jump->low();
  EXPECT_LE(width, c.sweep.refine_tolerance * 0.5 * (cr.jump->low() + cr.jump->high()));
  EXPECT_GT(cr.refined_points, 0u);
  EXPECT_LE(cr.refined_points, static_cast<std::size_t>(c.sweep.refine_points));
  // The tables list the branch in frequency order, refined = 1 on the inserted points; every
  // inserted point is a bisection of a requested 1 Hz step (a dyadic fraction of it, exactly).
  ASSERT_EQ(cr.points.size(), c.sweep.frequencies.size() + cr.refined_points);
  std::size_t refined = 0;
  for (std::size_t i = 0; i < cr.points.size(); ++i) {
    if (i > 0) EXPECT_LT(cr.points[i - 1].frequency, cr.points[i].frequency);
    const double f = cr.points[i].frequency;
    if (!cr.refined[i]) {
      EXPECT_NE(std::find(c.sweep.frequencies.begin(), c.sweep.frequencies.end(), f), c.sweep.frequencies.end());
      continue;
    }
    ++refined;
    const double scaled = std::ldexp(f - std::floor(f), static_cast<int>(cr.refined_points));
    EXPECT_EQ(scaled, std::floor(scaled)) << f << " Hz is not a bisection of a 1 Hz step";
    EXPECT_NE(f, std::floor(f));
  }
  EXPECT_EQ(refined, cr.refined_points);
  // The jump's ends are neighbours in the table (nothing sampled inside the interval).
  std::size_t lo = 0;
  while (lo < cr.points.size() && cr.points[lo].frequency != cr.jump->low()) ++lo;
  ASSERT_LT(lo + 1, cr.points.size());
  EXPECT_EQ(cr.points[lo + 1].frequency, cr.jump->high());
}

TEST(BranchRefinement, WithoutRefinementTheJumpIsARequestedStep) {
  const auto c = impact_branch(false);
  const auto r = study::run_frf_study(c, quiet());
  const study::CaseResult& cr = r.cases.at(0);
  ASSERT_TRUE(cr.jump);
  EXPECT_EQ(cr.refined_points, 0u);
  EXPECT_EQ(cr.jump->high() - cr.jump->low(), 1.0);
}

TEST(BranchRefinement, StoppedBranchResumesFromItsJournalBitwise) {
  const auto c = impact_branch(true);
  const std::size_t nf = c.sweep.frequencies.size();
  Store whole;
  study::FrfStudy reference(c, quiet());
  run_study(reference, whole, 0);
  ASSERT_TRUE(reference.complete());
  std::map<std::size_t, std::string> expect(whole.journal.begin(), whole.journal.end());

  // Stopped (a) at the last requested point, so that the jump's point before it finished before
  // the stop and is reached again by running the branch up to it, and (b) once the second slot is
  // recorded, the slot after it having its start state stored.
  for (const std::size_t stop_after : {nf - 1, nf + 2}) {
    Store store;
    {
      study::FrfStudy first(c, quiet());
      run_study(first, store, stop_after);
      ASSERT_FALSE(first.complete());
    }
    ASSERT_EQ(store.journal.size(), stop_after);
    std::set<std::size_t> journalled;
    for (const auto& [p, payload] : store.journal) journalled.insert(p);
    // Resumed: the journal read back in its order (each slot's identity, its planned frequency,
    // regenerated from the points before it), then the branch run on from its first unfinished
    // point: no finished point runs again.
    study::FrfStudy resumed(c, quiet());
    for (const auto& [p, payload] : store.journal) {
      resumed.accept(p, payload);
      EXPECT_EQ(resumed.point_identity(p), reference.point_identity(p)) << "point " << p;
    }
    const std::vector<std::size_t> again = run_study(resumed, store, 0);
    ASSERT_TRUE(resumed.complete());
    for (std::size_t p : again) EXPECT_EQ(journalled.count(p), 0u) << "point " << p << " ran again";
    for (const auto& [p, payload] : store.journal) EXPECT_EQ(payload, expect.at(p)) << "point " << p;
    EXPECT_EQ(store.journal.size(), expect.size());
  }
}

}  // namespace
}  // namespace pdamp

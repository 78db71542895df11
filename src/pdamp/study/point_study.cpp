#include "pdamp/study/point_study.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

namespace pdamp::study {

void PointStudy::set_tasks(std::vector<StudyTask> tasks, std::size_t points) {
  tasks_ = std::move(tasks);
  have_.assign(points, 0);
}

void PointStudy::accept(std::size_t point, std::string_view payload) {
  store(point, payload);
  have_.at(point) = 1;
}

bool PointStudy::task_done(std::size_t task) const {
  for (std::size_t p : tasks_.at(task).points)
    if (!have_[p]) return false;
  return true;
}

bool PointStudy::complete() const {
  return std::all_of(have_.begin(), have_.end(), [](char c) { return c != 0; });
}

std::size_t PointStudy::points_done() const {
  return static_cast<std::size_t>(std::count(have_.begin(), have_.end(), 1));
}

bool PointStudy::run(int jobs, const TaskHooks& hooks) {
  std::mutex mutex;  // guards next_task, on_point, the point table and `failure`
  std::exception_ptr failure;
  bool stopped = false;
  auto stop_requested = [&] { return hooks.stop != nullptr && hooks.stop->load() != 0; };
  auto worker = [&] {
    for (;;) {
      std::optional<std::size_t> t;
      {
        std::lock_guard lock(mutex);
        if (failure || stopped || stop_requested()) return;
        t = hooks.next_task();
      }
      if (!t) return;
      try {
        TaskContext context;
        context.done = [&](std::size_t point, std::string payload) {
          std::lock_guard lock(mutex);
          accept(point, payload);
          if (hooks.on_point) hooks.on_point(point, payload);
        };
        context.on_steps = [&](std::uint64_t n) {
          if (hooks.progress != nullptr) hooks.progress->advance(n);
          if (stop_requested()) throw PointInterrupted{};
        };
        context.add_total = [&](std::uint64_t n) {
          if (hooks.progress != nullptr) hooks.progress->add_total(n);
        };
        if (hooks.on_checkpoint) {
          context.checkpoint = hooks.on_checkpoint;
          if (hooks.resume_state) context.resume = hooks.resume_state;
        }
        context.stopping = stop_requested;
        run_task(*t, context);
      } catch (const PointInterrupted&) {
        std::lock_guard lock(mutex);
        stopped = true;
        return;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return !stopped && !stop_requested();
}

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

CheckpointSchedule::CheckpointSchedule(std::uint64_t cycles, double minutes, std::function<bool()> stopping)
    : cycles_(cycles), seconds_(60.0 * minutes), stopping_(std::move(stopping)), last_(now_seconds()) {}

bool CheckpointSchedule::due(std::uint64_t cycles_run) {
  if (stopping_ && stopping_()) return true;
  if (cycles_ > 0 && cycles_run % cycles_ == 0) return true;
  return seconds_ > 0.0 && now_seconds() - last_ >= seconds_;
}

void CheckpointSchedule::taken() { last_ = now_seconds(); }

std::vector<std::size_t> longest_first(const std::vector<StudyTask>& tasks) {
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return tasks[a].cost > tasks[b].cost; });
  return order;
}

std::vector<std::size_t> shard_tasks(const std::vector<StudyTask>& tasks, std::size_t index, std::size_t count) {
  std::vector<double> load(count, 0.0);
  std::vector<std::size_t> mine;
  for (std::size_t t : longest_first(tasks)) {
    const auto s = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    // A task of no cost (the linear response of an empty case) still counts, so such tasks are
    // dealt round the shards rather than all to one.
    load[s] += std::max(tasks[t].cost, 1.0);
    if (s + 1 == index) mine.push_back(t);
  }
  std::sort(mine.begin(), mine.end(), [&](std::size_t a, std::size_t b) {
    return tasks[a].cost != tasks[b].cost ? tasks[a].cost > tasks[b].cost : a < b;
  });
  return mine;
}

void run_all_tasks(PointStudy& study, int jobs, bool quiet) {
  std::uint64_t expected = 0;
  for (std::size_t t = 0; t < study.tasks().size(); ++t) expected += study.task_steps(t);
  Progress progress("pdamp run", expected, "steps");
  progress.set_enabled(!quiet);
  const std::vector<std::size_t> order = longest_first(study.tasks());
  std::size_t next = 0;
  TaskHooks hooks;
  hooks.next_task = [&]() -> std::optional<std::size_t> {
    if (next >= order.size()) return std::nullopt;
    return order[next++];
  };
  hooks.progress = &progress;
  study.run(jobs, hooks);
  progress.finish();
}

}  // namespace pdamp::study

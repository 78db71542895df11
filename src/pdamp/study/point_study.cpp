#include "pdamp/study/point_study.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

namespace pdamp::study {

void PointStudy::set_tasks(std::vector<StudyTask> tasks, std::size_t points) {
  tasks_ = std::move(tasks);
  have_.assign(points, 0);
  payloads_.assign(points, {});
}

void PointStudy::accept(std::size_t point, std::string_view payload) {
  store(point, payload);
  have_.at(point) = 1;
  payloads_.at(point) = std::string(payload);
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
  std::condition_variable changed;  // a point or a task finished: a waiting task may be ready
  std::exception_ptr failure;
  bool stopped = false;
  auto stop_requested = [&] { return hooks.stop != nullptr && hooks.stop->load() != 0; };
  auto worker = [&] {
    for (;;) {
      std::optional<std::size_t> t;
      {
        std::unique_lock lock(mutex);
        for (;;) {
          if (failure || stopped || stop_requested()) return;
          t = hooks.next_task();
          if (t) break;
          if (!hooks.waiting || !hooks.waiting()) return;
          // Woken by a finished point; the timeout also polls a stop request.
          changed.wait_for(lock, std::chrono::milliseconds(50));
        }
      }
      try {
        TaskContext context;
        context.done = [&](std::size_t point, std::string payload) {
          std::lock_guard lock(mutex);
          accept(point, payload);
          if (hooks.on_point) hooks.on_point(point, payload);
          changed.notify_all();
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
        std::lock_guard lock(mutex);
        changed.notify_all();
      } catch (const PointInterrupted&) {
        std::lock_guard lock(mutex);
        stopped = true;
        changed.notify_all();
        return;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        changed.notify_all();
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

TaskQueue::TaskQueue(const PointStudy& study, std::vector<std::size_t> order)
    : study_(study), left_(std::move(order)) {}

bool TaskQueue::ready(std::size_t task) const {
  for (std::size_t a : study_.tasks().at(task).after)
    if (!study_.task_done(a)) return false;
  return true;
}

std::optional<std::size_t> TaskQueue::next() {
  for (auto it = left_.begin(); it != left_.end(); ++it)
    if (ready(*it)) {
      const std::size_t t = *it;
      left_.erase(it);
      running_.push_back(t);
      return t;
    }
  return std::nullopt;
}

bool TaskQueue::waiting() const {
  if (left_.empty()) return false;
  return std::any_of(running_.begin(), running_.end(), [&](std::size_t t) { return !study_.task_done(t); });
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
  // The groups of linked tasks (union-find over `after`), each named by its lowest task index.
  std::vector<std::size_t> root(tasks.size());
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&](std::size_t t) {
    while (root[t] != t) t = root[t] = root[root[t]];
    return t;
  };
  for (std::size_t t = 0; t < tasks.size(); ++t)
    for (std::size_t a : tasks[t].after) {
      const std::size_t x = find(t), y = find(a);
      if (x != y) root[std::max(x, y)] = std::min(x, y);
    }
  std::vector<StudyTask> groups;  // one per group, in the order of their lowest tasks: the summed cost
  std::vector<std::size_t> group_of(tasks.size());
  std::vector<double> weight;  // what a group adds to its shard's load
  std::vector<std::size_t> group_index(tasks.size(), tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const std::size_t r = find(t);
    if (group_index[r] == tasks.size()) {
      group_index[r] = groups.size();
      groups.emplace_back();
      weight.push_back(0.0);
    }
    group_of[t] = group_index[r];
    // A task of no cost (the linear response of an empty case) still counts, so such tasks are
    // dealt round the shards rather than all to one.
    groups[group_of[t]].cost += tasks[t].cost;
    weight[group_of[t]] += std::max(tasks[t].cost, 1.0);
  }
  std::vector<double> load(count, 0.0);
  std::vector<char> in_mine(groups.size(), 0);
  for (std::size_t g : longest_first(groups)) {
    const auto s = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[s] += weight[g];
    if (s + 1 == index) in_mine[g] = 1;
  }
  std::vector<std::size_t> mine;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    if (in_mine[group_of[t]]) mine.push_back(t);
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
  TaskQueue queue(study, longest_first(study.tasks()));
  TaskHooks hooks;
  hooks.next_task = [&] { return queue.next(); };
  hooks.waiting = [&] { return queue.waiting(); };
  hooks.progress = &progress;
  study.run(jobs, hooks);
  progress.finish();
}

}  // namespace pdamp::study

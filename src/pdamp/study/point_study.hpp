#pragma once
// A study as a set of points and the tasks that compute them, whoever runs them: this process's
// threads, a shard of a job array, or the ranks of an MPI job. The study only computes; finished
// points leave it as bytes (point_codec.hpp) through `on_point`, and the writer (io, apps) decides
// what is stored where. Points come back in with accept() (from a result folder's journal, a
// shard's folder, another rank), so a study whose points are all in hand is assembled without
// running anything.
//   point: one result row set (a run, i.e. a case on one fill seed, at one frequency or drive
//          point); points are numbered run-major: index = run x points_per_run + point.
//   task:  the unit of work: one point, or a whole continuation branch (a sweep up or down
//          carries its state from one frequency to the next, so its points run in order, on
//          one worker). A task is finished when all its points are.
//   after: the tasks a task waits for (a refinement round of a sweep needs its run's earlier
//          points: their results choose its frequencies). Every scheduler hands a task out only
//          once all of them are finished (TaskQueue), and a shard holds a task together with all
//          the tasks it is linked to (shard_tasks).
// Serial runs are bitwise repeatable: every task starts from its run's settled beds, so results
// do not depend on which worker runs it or in which order.
// Checkpoints: a point in progress may hand out its state as bytes at a cycle boundary
// (TaskHooks::on_checkpoint; frequency_point.hpp, PointCheckpointing), and a task started again
// continues from the newest state it is given back (TaskHooks::resume_state), with the same
// result bytes; the study never writes a file.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/core/progress.hpp"

namespace pdamp::study {

struct StudyTask {
  std::vector<std::size_t> points;  // run in this order
  double cost = 0.0;                // expected particle-steps (check's estimate), for scheduling
  std::vector<std::size_t> after;   // tasks that must be finished before this one starts
};

// Thrown inside a point when a stop is requested: the point is abandoned (never recorded).
struct PointInterrupted {};

struct TaskHooks {
  // The next task to run, or none: called from the worker threads, one at a time.
  std::function<std::optional<std::size_t>()> next_task;
  // After next_task gave none: true when tasks remain that wait for tasks still running, so the
  // worker waits and asks again (null: none gives the end).
  std::function<bool()> waiting;
  // A point finished (its encoded result): called one at a time, in finishing order.
  std::function<void(std::size_t point, const std::string& payload)> on_point;
  // Polled during points (about once per cycle); true stops every worker at once, abandoning
  // the points in progress.
  const std::atomic<int>* stop = nullptr;  // non-zero: stop (the signal number, from the program)
  Progress* progress = nullptr;  // told of steps done; may be null
  // Checkpoints of the points in progress (none when on_checkpoint is null): a point's state as
  // bytes at a cycle boundary (frequency_point.hpp, PointCheckpointing), handed out by the worker
  // running it, for different points from several workers at once. `resume_state(point)`: the
  // newest stored state of a point not finished yet, or an empty string (may be null).
  std::function<void(std::size_t point, std::uint64_t cycles, const std::string& state)> on_checkpoint;
  std::function<std::string(std::size_t point)> resume_state;
};

// When a point in progress takes a checkpoint: at every multiple of `cycles` cycles of the point
// (0: not by count), once `minutes` of wall time have passed since its last checkpoint (or since
// it started or resumed in this process; 0: not by time), and at the first cycle boundary after a
// stop is requested (`stopping`). The wall clock is read once per cycle, never per step.
class CheckpointSchedule {
 public:
  CheckpointSchedule(std::uint64_t cycles, double minutes, std::function<bool()> stopping);
  bool due(std::uint64_t cycles_run);
  void taken();  // a checkpoint was written now

 private:
  std::uint64_t cycles_;
  double seconds_;
  std::function<bool()> stopping_;
  double last_ = 0.0;  // steady-clock seconds
};

class PointStudy {
 public:
  virtual ~PointStudy() = default;

  const std::vector<StudyTask>& tasks() const { return tasks_; }
  std::size_t point_count() const { return have_.size(); }
  // What the point is ("case 2 seed 1 f = 60 Hz"), for logs.
  virtual std::string point_label(std::size_t point) const = 0;
  // What identifies the point's inputs among the cases of a study (case parameters, fill seed,
  // frequency, amplitude and time step, as exact bits): a finished point of a changed case
  // (--restart) is reused only where this is unchanged.
  virtual std::string point_identity(std::size_t point) const = 0;
  // Expected steps of a task (for the progress line).
  virtual std::uint64_t task_steps(std::size_t task) const = 0;

  // Takes a finished point's result; throws pdamp::Error on a payload of another layout.
  void accept(std::size_t point, std::string_view payload);
  bool has(std::size_t point) const { return have_.at(point) != 0; }
  bool task_done(std::size_t task) const;
  bool complete() const;
  std::size_t points_done() const;
  // The payload a finished point was accepted with (an MPI coordinator sends a task the results
  // of the tasks it waits for).
  const std::string& payload(std::size_t point) const { return payloads_.at(point); }

  // Runs the tasks handed out by hooks.next_task on `jobs` threads until none is left. Returns
  // false when stopped (hooks.stop); rethrows the first error once every thread has joined.
  bool run(int jobs, const TaskHooks& hooks);

 protected:
  // Sizes the point table; called once by the derived study's constructor.
  void set_tasks(std::vector<StudyTask> tasks, std::size_t points);
  // What a running task reports to: `done(point, payload)` for each point as it finishes,
  // `on_steps(n)` for progress (it throws PointInterrupted when a stop is requested), and
  // `add_total(n)` when a point needs more steps than task_steps() expected (an honest ETA).
  // `checkpoint(point, cycles, state)` stores a point's state and `resume(point)` gives the
  // newest one back (empty: none); both are null when the run keeps no checkpoints. `stopping()`
  // is true once a stop is requested (the next cycle boundary takes a checkpoint, then on_steps
  // throws).
  struct TaskContext {
    std::function<void(std::size_t, std::string)> done;
    std::function<void(std::uint64_t)> on_steps;
    std::function<void(std::uint64_t)> add_total;
    std::function<void(std::size_t, std::uint64_t, const std::string&)> checkpoint;
    std::function<std::string(std::size_t)> resume;
    std::function<bool()> stopping;
  };
  virtual void run_task(std::size_t task, const TaskContext& context) = 0;
  virtual void store(std::size_t point, std::string_view payload) = 0;

 private:
  std::vector<StudyTask> tasks_;
  std::vector<char> have_;
  std::vector<std::string> payloads_;
};

// The tasks of `order` handed out one at a time, each only once the tasks it comes after are
// finished: next() gives the first ready one in `order`; waiting() says that tasks remain which
// wait for tasks handed out and not finished yet (when none is running, what remains can never
// become ready: it is not waited for). Not thread-safe: the scheduler's lock guards it.
class TaskQueue {
 public:
  TaskQueue(const PointStudy& study, std::vector<std::size_t> order);
  std::optional<std::size_t> next();
  bool waiting() const;
  bool empty() const { return left_.empty(); }

 private:
  bool ready(std::size_t task) const;
  const PointStudy& study_;
  std::vector<std::size_t> left_;     // not handed out, in order
  std::vector<std::size_t> running_;  // handed out
};

// Runs every task of `study` in this process, longest first, on its jobs() threads, with a
// progress line (none when quiet). What run_frf_study and run_damper_study do.
void run_all_tasks(PointStudy& study, int jobs, bool quiet);

// Tasks in the order a scheduler hands them out: the largest cost first (ties by index), so the
// longest points do not start last.
std::vector<std::size_t> longest_first(const std::vector<StudyTask>& tasks);

// The tasks of shard `index` (1-based) of `count`: the longest-first list dealt greedily to the
// least loaded shard (ties to the lowest), a deterministic split of the work by its estimate.
// Tasks linked by `after` (directly or through others) are dealt as one group, of their summed
// cost, ranked by that cost (ties by their lowest task index): a shard never waits for another.
std::vector<std::size_t> shard_tasks(const std::vector<StudyTask>& tasks, std::size_t index, std::size_t count);

}  // namespace pdamp::study

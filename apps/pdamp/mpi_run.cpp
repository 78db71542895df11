// The MPI side of `pdamp run`: rank 0 schedules and writes, the other ranks compute.
//   worker thread -> rank 0   kRequest   (thread number)          "give me a task"
//   rank 0 -> worker thread   kTask+thr  (task index, -1: none,   the answer, on the thread's tag;
//                                         -2: ask again later;    a task comes with the results
//                                         then point, size, bytes  of the tasks it comes after, so
//                                         for each point of the    that the worker plans from them
//                                         tasks it comes after)    exactly what rank 0 would
//   worker -> rank 0          kResult    (point index, payload)   a finished point
//   worker -> rank 0          kFailure   (message)                a point failed (the run stops)
//   worker -> rank 0          kBye       ()                       all its threads have stopped
// A task is handed out only once the tasks it comes after are finished (study::TaskQueue); a
// thread asking while every remaining task waits for one in progress is told to ask again.
// Tasks are handed out longest first (check's estimate), one at a time, so a rank that finishes
// early takes the next one (dynamic scheduling); a continuation branch is one task, kept on one
// rank. Worker threads share the rank's MPI connection one at a time (MPI_THREAD_SERIALIZED).
// Messages from one rank arrive in the order sent, so rank 0 has every result of a rank before
// its kBye.
#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>
#include <thread>

#include "mpi_session.hpp"
#include "pdamp/core/error.hpp"
#include "study_runner.hpp"

#ifdef PDAMP_HAVE_MPI
#include <mpi.h>
#endif

namespace pdamp::cli {

namespace {

// The number of ranks the launcher started, from its environment (1 when not under a launcher).
int launcher_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return 1;
}

}  // namespace

#ifdef PDAMP_HAVE_MPI

namespace {
enum Tag : int { kRequest = 1, kResult = 2, kFailure = 3, kBye = 4, kTask = 100 };
}  // namespace

MpiSession::MpiSession() {
  if (launcher_size() <= 1) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED && size_ > 1 && rank_ == 0)
    std::fprintf(stderr, "pdamp: note: this MPI does not let threads share it; one thread per rank\n");
}

MpiSession::~MpiSession() {
  if (initialised_) MPI_Finalize();
}

void mpi_coordinate(study::PointStudy& s, const std::vector<std::size_t>& todo, const PointSink& on_point,
                    const std::atomic<int>& stop, int ranks, bool quiet) {
  study::TaskQueue queue(s, todo);
  std::size_t points = 0, received = 0;
  for (std::size_t t : todo) points += s.tasks()[t].points.size();
  Progress progress("pdamp run", points, "points");
  progress.set_enabled(!quiet);
  std::string failure;
  int running = ranks - 1;
  std::vector<char> buffer;
  while (running > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));  // rank 0 waits without spinning a core
      continue;
    }
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    buffer.resize(static_cast<std::size_t>(std::max(count, 1)));
    MPI_Recv(buffer.data(), count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == kRequest) {
      std::int32_t thread = 0;
      std::memcpy(&thread, buffer.data(), sizeof thread);
      std::int64_t task = -1;
      std::string answer;
      if (failure.empty() && stop.load() == 0) {
        if (const auto t = queue.next()) {
          task = static_cast<std::int64_t>(*t);
          for (std::size_t a : s.tasks()[*t].after)
            for (std::size_t p : s.tasks()[a].points) {
              const std::string& payload = s.payload(p);
              const std::uint64_t head[2] = {static_cast<std::uint64_t>(p), static_cast<std::uint64_t>(payload.size())};
              answer.append(reinterpret_cast<const char*>(head), sizeof head);
              answer += payload;
            }
        } else if (queue.waiting()) {
          task = -2;
        }
      }
      answer.insert(0, reinterpret_cast<const char*>(&task), sizeof task);
      MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_BYTE, st.MPI_SOURCE, kTask + thread, MPI_COMM_WORLD);
    } else if (st.MPI_TAG == kResult) {
      std::uint64_t point = 0;
      std::memcpy(&point, buffer.data(), sizeof point);
      const std::string payload(buffer.data() + sizeof point, static_cast<std::size_t>(count) - sizeof point);
      s.accept(static_cast<std::size_t>(point), payload);
      on_point(static_cast<std::size_t>(point), payload);
      ++received;
      progress.advance(1);
    } else if (st.MPI_TAG == kFailure) {
      if (failure.empty()) failure = std::string(buffer.data(), static_cast<std::size_t>(count));
    } else if (st.MPI_TAG == kBye) {
      --running;
    }
  }
  progress.finish();
  if (!failure.empty()) throw SimulationError(failure);
}

void mpi_work(study::PointStudy* s, int jobs, const std::atomic<int>& stop) {
  if (s == nullptr) {
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kBye, MPI_COMM_WORLD);
    return;
  }
  std::mutex mpi;  // one thread at a time talks to MPI
  int provided = 0;
  MPI_Query_thread(&provided);
  if (provided < MPI_THREAD_SERIALIZED) jobs = 1;
  std::int32_t thread_counter = 0;
  std::mutex counter_mutex;
  thread_local std::int32_t thread_id = -1;
  thread_local bool ask_again = false;
  study::TaskHooks hooks;
  hooks.next_task = [&]() -> std::optional<std::size_t> {
    if (thread_id < 0) {
      std::lock_guard lock(counter_mutex);
      thread_id = thread_counter++;
    }
    std::vector<char> answer;
    {
      std::lock_guard lock(mpi);
      MPI_Send(&thread_id, sizeof thread_id, MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
      MPI_Status st;
      MPI_Probe(0, kTask + thread_id, MPI_COMM_WORLD, &st);
      int count = 0;
      MPI_Get_count(&st, MPI_BYTE, &count);
      answer.resize(static_cast<std::size_t>(std::max(count, 1)));
      MPI_Recv(answer.data(), count, MPI_BYTE, 0, kTask + thread_id, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      answer.resize(static_cast<std::size_t>(count));
    }
    std::int64_t task = -1;
    if (answer.size() < sizeof task) throw Error("MPI: a task message shorter than its layout");
    std::memcpy(&task, answer.data(), sizeof task);
    ask_again = task == -2;
    if (task < 0) return std::nullopt;
    // The results the task is planned from (this thread holds the study's lock here).
    for (std::size_t at = sizeof task; at < answer.size();) {
      std::uint64_t head[2] = {0, 0};
      if (at + sizeof head > answer.size()) throw Error("MPI: a truncated task message");
      std::memcpy(head, answer.data() + at, sizeof head);
      at += sizeof head;
      if (at + head[1] > answer.size()) throw Error("MPI: a truncated task message");
      const auto point = static_cast<std::size_t>(head[0]);
      if (!s->has(point)) s->accept(point, std::string_view(answer.data() + at, static_cast<std::size_t>(head[1])));
      at += static_cast<std::size_t>(head[1]);
    }
    return static_cast<std::size_t>(task);
  };
  hooks.waiting = [&] { return ask_again; };
  hooks.on_point = [&](std::size_t point, const std::string& payload) {
    std::string message(sizeof(std::uint64_t), '\0');
    const auto p = static_cast<std::uint64_t>(point);
    std::memcpy(message.data(), &p, sizeof p);
    message += payload;
    std::lock_guard lock(mpi);
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
  };
  hooks.stop = &stop;
  try {
    s->run(jobs, hooks);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    std::lock_guard lock(mpi);
    MPI_Send(what.data(), static_cast<int>(what.size()), MPI_BYTE, 0, kFailure, MPI_COMM_WORLD);
  }
  std::lock_guard lock(mpi);
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kBye, MPI_COMM_WORLD);
}

#else  // no MPI in this build

MpiSession::MpiSession() {
  if (launcher_size() > 1)
    throw Error("this pdamp was built without MPI, so each of the ranks would run the whole study; rebuild with "
                "MPI (libopenmpi-dev) or run one process per machine with --shard i/n and `pdamp merge`");
}

MpiSession::~MpiSession() = default;

void mpi_coordinate(study::PointStudy&, const std::vector<std::size_t>&, const PointSink&, const std::atomic<int>&,
                    int, bool) {
  throw Error("this pdamp was built without MPI");
}

void mpi_work(study::PointStudy*, int, const std::atomic<int>&) { throw Error("this pdamp was built without MPI"); }

#endif

}  // namespace pdamp::cli

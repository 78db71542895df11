#include "study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "pdamp/core/error.hpp"
#include "pdamp/core/progress.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/point_checkpoint.hpp"
#include "pdamp/io/point_journal.hpp"
#include "pdamp/io/result_folder.hpp"
#include "pdamp/io/study_output.hpp"
#include "pdamp/study/point_codec.hpp"

namespace pdamp::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kCodec = study::kPointCodecVersion;

const char* signal_name(int s) { return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "a signal"; }

// The results hash the folder's earlier results belong to: the manifest's, else the journal's.
std::string folder_hash(const io::FolderState& st, const io::PointJournal::Contents& journal) {
  if (!st.hash.empty()) return st.hash;
  for (const auto& r : journal.records)
    if (!r.hash.empty()) return r.hash;
  return "";
}

// Takes the valid records of `contents` that belong to this case (same hash, or any hash when
// `any_hash`) and whose inputs are those of the point they name; returns how many.
std::size_t take_records(study::PointStudy& s, const io::PointJournal::Contents& contents, const std::string& hash,
                         bool any_hash, const io::PointJournal* rewrite_into) {
  // A changed case may number its points differently: a record goes to the point of its inputs.
  // A refinement slot is known by its planned frequency only once its run's earlier points are
  // in, so records are taken in passes until a pass takes none.
  std::vector<const io::PointRecord*> left;
  for (const auto& r : contents.records) left.push_back(&r);
  std::size_t taken = 0;
  for (bool progress = true; progress && !left.empty();) {
    progress = false;
    std::map<std::string, std::size_t> by_identity;
    if (any_hash)
      for (std::size_t p = 0; p < s.point_count(); ++p)
        if (!s.has(p)) by_identity.emplace(s.point_identity(p), p);
    std::vector<const io::PointRecord*> still;
    for (const io::PointRecord* rp : left) {
      const io::PointRecord& r = *rp;
      std::size_t point = r.point;
      if (any_hash) {
        const auto it = by_identity.find(r.identity);
        if (it == by_identity.end() || s.has(it->second)) {
          still.push_back(rp);
          continue;
        }
        point = it->second;
      } else if (r.hash != hash || r.point >= s.point_count() || s.has(r.point) ||
                 r.identity != s.point_identity(r.point)) {
        still.push_back(rp);
        continue;
      }
      try {
        s.accept(point, r.payload);
      } catch (const Error& e) {
        std::fprintf(stderr, "pdamp: note: ignoring the record of point %zu: %s\n", r.point, e.what());
        continue;
      }
      if (rewrite_into != nullptr) rewrite_into->write({point, hash, r.identity, r.payload}, kCodec);
      ++taken;
      progress = true;
    }
    left = std::move(still);
  }
  for (const auto& why : contents.rejected) std::fprintf(stderr, "pdamp: note: ignoring %s\n", why.c_str());
  return taken;
}

void refuse_if_busy(const fs::path& folder, const char* option) {
  const auto live = io::live_runs(folder);
  if (!live.empty())
    throw Error(fmt::format("{}: {} cannot move results aside while a run writes into the folder: {}", folder.string(),
                            option, live.front()));
}

}  // namespace

int run_in_folder(const config::CaseConfig& c, StudyDriver& driver, const RunOptions& o, const std::atomic<int>& stop,
                  int ranks) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path folder = c.run.output;
  fs::create_directories(folder);
  const std::string hash = io::results_hash(c);
  const bool sharded = o.shards > 0;
  const std::string tag = sharded ? fmt::format("shard-{}-of-{}", o.shard, o.shards) : "";
  const std::string manifest_name = sharded ? fmt::format("manifest.{}.json", tag) : "manifest.json";
  study::PointStudy& s = driver.study();
  const io::PointJournal journal(folder);
  // An MPI job's workers wait for rank 0's tasks: if rank 0 fails before handing any out, it
  // still tells every worker to stop, so that the job ends with the error instead of hanging.
  struct ReleaseWorkers {
    study::PointStudy& s;
    const std::atomic<int>& stop;
    int ranks;
    bool armed = true;
    ~ReleaseWorkers() {
      if (!armed || ranks <= 1) return;
      try {
        mpi_coordinate(s, {}, [](std::size_t, const std::string&) {}, stop, ranks, true);
      } catch (...) {
        // the error already on its way out is the one to report
      }
    }
  } release{s, stop, ranks};

  // 1. What the folder holds.
  const io::FolderState st = io::inspect_folder(folder);
  io::PointJournal::Contents earlier = journal.read(kCodec);
  const std::string old_hash = folder_hash(st, earlier);
  const bool has_results = st.has_results || !earlier.records.empty();
  std::vector<std::string> notes;
  std::size_t reused = 0;
  if (has_results && o.start == RunOptions::Start::Fresh) {
    refuse_if_busy(folder, "--fresh");
    notes.push_back(fmt::format("the earlier results were moved to {}", io::move_aside(folder).string()));
  } else if (has_results && old_hash != hash && o.start == RunOptions::Start::Restart) {
    refuse_if_busy(folder, "--restart");
    const fs::path previous = io::move_aside(folder);
    reused = take_records(s, io::PointJournal(previous).read(kCodec), hash, true, &journal);
    notes.push_back(fmt::format("the case changed: the earlier results were moved to {}; {} finished point(s) "
                                "with unchanged inputs are kept", previous.string(), reused));
  } else if (has_results && old_hash.empty()) {
    throw Error(fmt::format("{}: holds result files without a manifest (not written by this pdamp); --fresh "
                            "moves them to previous.<n>; or choose another --output",
                            folder.string()));
  } else if (has_results && old_hash != hash) {
    throw Error(fmt::format("{}: holds another case's results (hash {}, this case {}); --fresh moves them "
                            "aside, --restart also keeps its unchanged points; or another --output",
                            folder.string(), old_hash, hash));
  } else if (has_results) {
    reused = take_records(s, earlier, hash, false, nullptr);
  }
  earlier = {};
  const io::RunningMarker marker(folder, tag, c);
  if (!marker.note().empty()) notes.push_back(marker.note());

  // 2. The points still to do.
  std::vector<std::size_t> scope =
      sharded ? study::shard_tasks(s.tasks(), o.shard, o.shards) : study::longest_first(s.tasks());
  std::vector<std::size_t> todo;
  std::size_t scope_points = 0, todo_points = 0;
  std::uint64_t todo_steps = 0;
  for (std::size_t t : scope) {
    scope_points += s.tasks()[t].points.size();
    if (s.task_done(t)) continue;
    todo.push_back(t);
    todo_points += s.tasks()[t].points.size();
    todo_steps += s.task_steps(t);
  }
  // Checkpoints: a finished point's are stale (removed); a point still to do continues from its
  // newest valid one (a file that must not be used stops the run here, before any work).
  io::PointCheckpoints checkpoints(folder, hash);
  std::mutex checkpoint_mutex;  // guards `resume_states`, `stopped_with_checkpoint` and the log lines
  std::map<std::size_t, std::string> resume_states;
  std::set<std::size_t> stopped_with_checkpoint;
  {
    // A task continues at its first unfinished point (a continuation branch's later points have
    // no state to continue from yet).
    std::set<std::size_t> in_scope, continuing;
    for (std::size_t t : todo) {
      const auto& points = s.tasks()[t].points;
      in_scope.insert(points.begin(), points.end());
      const auto first = std::find_if(points.begin(), points.end(), [&](std::size_t p) { return !s.has(p); });
      if (first != points.end()) continuing.insert(*first);
    }
    checkpoints.remove_leftovers(std::vector<std::size_t>(in_scope.begin(), in_scope.end()));
    for (std::size_t p : checkpoints.points()) {
      if (p < s.point_count() && s.has(p)) {
        checkpoints.remove(p);
        continue;
      }
      // Not where a task continues, another shard's, not a point of this study, an MPI job's (its worker ranks keep no
      // checkpoints: their points in progress run again from their start), or a run with
      // checkpoints off (its points start again; the files go when they finish).
      if (!continuing.count(p) || ranks > 1 || !c.run.checkpoints()) continue;
      auto found = checkpoints.newest(p, s.point_identity(p));
      if (!found) continue;
      if (!found->note.empty()) notes.push_back("note: " + found->note);
      notes.push_back(fmt::format("point {} ({}) continues from its checkpoint at cycle {} ({})", p,
                                  s.point_label(p), found->cycles, found->file.filename().string()));
      resume_states[p] = std::move(found->state);
    }
  }
  io::ManifestInfo m;
  m.status = "running";
  m.points_total = s.point_count();
  m.points_done = s.points_done();
  m.shard = sharded ? fmt::format("{}/{}", o.shard, o.shards) : "";
  m.ranks = ranks;
  m.threads = driver.jobs();
  io::write_run_start(c, m, manifest_name);
  if (!o.case_text.empty()) {
    std::string settings = o.case_path + "\n";
    for (const auto& v : o.overrides) settings += v + "\n";
    io::write_file_atomic(folder / "input" / "case.toml", o.case_text);
    io::write_file_atomic(folder / "input" / "settings.txt", settings);
  }
  if (!o.quiet) {
    for (const auto& n : notes) fmt::print(stderr, "pdamp: {}\n", n);
    if (reused > 0 || s.points_done() > 0)
      fmt::print(stderr, "pdamp: resuming: {} of {} points already finished in {}/points\n", s.points_done(),
                 s.point_count(), folder.string());
    fmt::print(stderr, "pdamp: {} point(s) to run ({} task(s)){}{}\n", todo_points, todo.size(),
               sharded ? fmt::format(" of shard {}/{} ({} points)", o.shard, o.shards, scope_points) : "",
               ranks > 1 ? fmt::format(" on {} worker ranks", ranks - 1) : "");
  }

  release.armed = false;  // from here on, the workers are handed tasks (or told to stop) below

  // 3. Run them, recording each finished point at once.
  std::size_t finished_now = 0;
  const study::PointStudy& cs = s;
  auto on_point = [&](std::size_t point, const std::string& payload) {
    journal.write({point, hash, cs.point_identity(point), payload}, kCodec);
    checkpoints.remove(point);  // after the record: a kill in between leaves the point resumable
    ++finished_now;
    if (o.verbose) {
      fmt::print("finished point {} ({}), {} of {} to run\n", point, cs.point_label(point), finished_now, todo_points);
      std::fflush(stdout);
    }
  };
  try {
    if (ranks > 1) {
      mpi_coordinate(s, todo, on_point, stop, ranks, o.quiet);
    } else {
      Progress progress("pdamp run", todo_steps, "steps");
      progress.set_enabled(!o.quiet);
      study::TaskQueue queue(s, todo);
      study::TaskHooks hooks;
      hooks.next_task = [&] { return queue.next(); };
      hooks.waiting = [&] { return queue.waiting(); };
      hooks.on_point = on_point;
      hooks.on_checkpoint = [&](std::size_t point, std::uint64_t cycles, const std::string& state) {
        checkpoints.write(point, cs.point_identity(point), cycles, state);
        std::lock_guard lock(checkpoint_mutex);
        if (stop.load() != 0) stopped_with_checkpoint.insert(point);
        if (o.verbose) {
          fmt::print("checkpoint of point {} at cycle {}\n", point, cycles);
          std::fflush(stdout);
        }
      };
      hooks.resume_state = [&](std::size_t point) {
        std::lock_guard lock(checkpoint_mutex);
        const auto it = resume_states.find(point);
        if (it == resume_states.end()) return std::string();
        std::string state = std::move(it->second);
        resume_states.erase(it);
        return state;
      };
      hooks.stop = &stop;
      hooks.progress = &progress;
      s.run(driver.jobs(), hooks);
      progress.finish();
    }
  } catch (...) {
    m.status = "failed";
    m.points_done = s.points_done();
    try {
      io::write_run_start(c, m, manifest_name);
    } catch (const Error&) {
      // the error being thrown is the one to report
    }
    throw;
  }
  bool scope_done = true;
  for (std::size_t t : scope) scope_done = scope_done && s.task_done(t);
  m.points_done = s.points_done();
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!scope_done) {
    m.status = "stopped";
    io::write_run_start(c, m, manifest_name);
    const int sig = stop.load();
    const std::size_t saved = stopped_with_checkpoint.size();
    fmt::print(stderr,
               "pdamp: stopped by {}: {} of {} points finished and kept in {}/points{}; to resume, run the same "
               "command again{}\n",
               signal_name(sig), s.points_done(), s.point_count(), folder.string(),
               saved > 0 ? fmt::format(", {} point(s) in progress checkpointed there at the end of their current "
                                       "cycle (they continue from it, the others are computed again)", saved)
                         : std::string(" (the points in progress are computed again)"),
               o.command_line.empty() ? "" : ": " + o.command_line);
    return 128 + (sig > 0 ? sig : SIGINT);
  }
  if (sharded) {
    m.status = "finished";
    io::write_run_start(c, m, manifest_name);
    if (!o.quiet)
      fmt::print(stderr, "pdamp: shard {}/{} finished ({} points) in {:.1f} s; once every shard is: pdamp merge "
                 "FOLDER... -o OUTPUT\n", o.shard, o.shards, scope_points, m.wall_seconds);
    return 0;
  }
  m.status = "finished";
  driver.write_results(m);
  return 0;
}

int merge_folders(const std::vector<std::string>& folders, const std::string& output, int jobs, bool quiet,
                  bool plot) {
  if (folders.empty()) throw InputError("merge: give the result folders to merge");
  const fs::path first = folders.front();
  const fs::path input = first / "input";
  if (!fs::exists(input / "case.toml") || !fs::exists(input / "settings.txt"))
    throw InputError(fmt::format("{}: no input/case.toml: not the folder of a `pdamp run`", first.string()));
  const std::string out = output.empty() ? first.string() : output;
  // The case exactly as the shards read it: its text, its path (for the files it names) and the
  // --set settings, with the merged folder as its output.
  std::vector<std::string> settings;
  {
    std::istringstream in(io::read_text_file(input / "settings.txt"));
    for (std::string line; std::getline(in, line);) settings.push_back(line);
  }
  if (settings.empty()) throw InputError(fmt::format("{}: empty settings", (input / "settings.txt").string()));
  const std::string case_path = settings.front();
  settings.erase(settings.begin());
  std::string quoted;
  for (char ch : out) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  settings.push_back(fmt::format("run.output=\"{}\"", quoted));
  const config::CaseConfig c = config::read_case_text(io::read_text_file(input / "case.toml"), case_path, settings);
  const std::string hash = io::results_hash(c);
  if (std::find(folders.begin(), folders.end(), out) == folders.end()) {
    const io::FolderState st = io::inspect_folder(out);
    if (st.has_results && st.hash != hash)
      throw InputError(fmt::format("merge: {} holds other results (results hash {}, the shards' {}); choose another "
                                   "--output", out, st.hash.empty() ? "unknown" : st.hash, hash));
  }
  RunOptions o;
  o.jobs = jobs;
  o.quiet = quiet;
  o.plot = plot;
  const auto driver = make_driver(c, o);
  study::PointStudy& s = driver->study();
  std::vector<std::string> payloads(s.point_count());
  std::vector<std::string> source(s.point_count());
  for (const auto& f : folders) {
    const io::FolderState st = io::inspect_folder(f);
    if (!st.hash.empty() && st.hash != hash)
      throw InputError(fmt::format("merge: {} holds another configuration (results hash {}; {} has {})", f, st.hash,
                                   first.string(), hash));
    const auto contents = io::PointJournal(f).read(kCodec);
    for (const auto& why : contents.rejected) std::fprintf(stderr, "pdamp: note: ignoring %s\n", why.c_str());
    for (const auto& r : contents.records) {
      if (r.hash != hash)
        throw InputError(fmt::format("merge: {}: point {} belongs to another configuration (results hash {}, not {})",
                                     f, r.point, r.hash, hash));
      if (r.point >= s.point_count() || r.identity != s.point_identity(r.point))
        throw InputError(fmt::format("merge: {}: point {} does not match this study's points", f, r.point));
      if (!payloads[r.point].empty() && payloads[r.point] != r.payload)
        throw InputError(fmt::format("merge: point {} ({}) differs between {} and {} (other builds or machines?)",
                                     r.point, s.point_label(r.point), source[r.point], f));
      if (payloads[r.point].empty()) {
        payloads[r.point] = r.payload;
        source[r.point] = f;
        s.accept(r.point, r.payload);
      }
    }
  }
  if (!s.complete()) {
    std::size_t missing = 0, example = 0;
    for (std::size_t p = s.point_count(); p-- > 0;)
      if (!s.has(p)) {
        ++missing;
        example = p;
      }
    throw InputError(fmt::format("merge: {} of {} points are missing (the first: {}); run the shards that did not "
                                 "finish (the same command resumes them), then merge again",
                                 missing, s.point_count(), s.point_label(example)));
  }
  // The merged folder is a complete result folder: its journal holds every point.
  const io::PointJournal journal(out);
  for (std::size_t p = 0; p < s.point_count(); ++p)
    if (fs::path(source[p]) != fs::path(out)) journal.write({p, hash, s.point_identity(p), payloads[p]}, kCodec);
  io::ManifestInfo m;
  m.status = "finished";
  m.points_total = m.points_done = s.point_count();
  m.threads = driver->jobs();
  driver->write_results(m);
  if (!quiet) fmt::print(stderr, "pdamp: merged {} points from {} folder(s) into {}\n", s.point_count(), folders.size(), out);
  return 0;
}

}  // namespace pdamp::cli

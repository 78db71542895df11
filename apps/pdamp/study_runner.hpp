#pragma once
// How `pdamp run` drives a study into its result folder, whatever runs the points (threads of
// this process, a shard, MPI ranks):
//   1. the folder: results of the same case (same results hash) are resumed: the journal's
//      finished points are taken and skipped; another case's results are refused (--fresh moves
//      them to previous.<n> and starts over; --restart moves them aside too but keeps the
//      finished points whose inputs are unchanged); a running marker says a run is in progress;
//   2. the points still to do are run, each finished one recorded in the journal at once;
//   3. when every point is in, the one writer writes the tables (a shard leaves that to
//      `pdamp merge`); when stopped by a signal, the manifest says "stopped" and the program
//      says how to resume.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/io/run_manifest.hpp"
#include "pdamp/study/point_study.hpp"

namespace pdamp::cli {

struct RunOptions {
  enum class Start { Resume, Fresh, Restart };
  Start start = Start::Resume;
  std::size_t shard = 0, shards = 0;  // 1-based shard of `shards`; 0 = the whole study
  int jobs = 0;
  bool quiet = false;
  bool verbose = false;  // one line per finished point
  bool plot = true;
  std::string command_line;  // to repeat in the "how to resume" line
  // The case as given (file, its text, the --set overrides but run.output), kept in the folder
  // (input/) so that `pdamp merge` reads exactly the same configuration.
  std::string case_path, case_text;
  std::vector<std::string> overrides;
};

// One study kind, as the runner needs it.
class StudyDriver {
 public:
  virtual ~StudyDriver() = default;
  virtual study::PointStudy& study() = 0;
  virtual int jobs() const = 0;
  // Assemble (every point in), write every result file and print the summary.
  virtual void write_results(const io::ManifestInfo& m) = 0;
};

// The driver of the case's study kind (frequency response or isolated damper); `c` must outlive it.
std::unique_ptr<StudyDriver> make_driver(const config::CaseConfig& c, const RunOptions& o);

// Runs the study into c.run.output; returns the exit code (0 done, 128 + signal when stopped).
// `ranks` > 1: this is rank 0 of an MPI job, the points are computed by the other ranks.
int run_in_folder(const config::CaseConfig& c, StudyDriver& driver, const RunOptions& o,
                  const std::atomic<int>& stop, int ranks);

// Folders written by shards (or any runs of one case) into one: checks that they hold the same
// case, takes every finished point, writes the tables into `output` (the first folder when empty).
int merge_folders(const std::vector<std::string>& folders, const std::string& output, int jobs, bool quiet,
                  bool plot);

// The ordered list of tasks a scheduler hands out (MPI, serial), and the rank-0 side of an MPI
// job: hands `todo` out to the worker ranks, longest first, and passes every result they send
// to `on_point`; returns when every worker has stopped (stop: no new task is handed out).
using PointSink = std::function<void(std::size_t point, const std::string& payload)>;
void mpi_coordinate(study::PointStudy& s, const std::vector<std::size_t>& todo, const PointSink& on_point,
                    const std::atomic<int>& stop, int ranks, bool quiet);
// A worker rank: runs the tasks rank 0 hands out on its threads, sends the results back (null:
// this rank cannot take part, it only tells rank 0 so).
void mpi_work(study::PointStudy* s, int jobs, const std::atomic<int>& stop);

}  // namespace pdamp::cli

#pragma once
// A result folder's identity and state: which case its results belong to, whether a run is
// writing into it now, and moving a previous case's results out of the way.
//   results hash: FNV-1a of the resolved configuration without the keys that cannot change a
//     result (run.output, run.jobs, output.plot); stored in manifest.json and in every point
//     record. Same hash: a rerun resumes; another hash: the folder holds another case.
//   running marker: <folder>/running[.<tag>].json (pid, host, start time, case, hash), written
//     when a run starts and removed when it ends (finished, stopped or failed); a marker left by
//     a killed run is stale and is taken over by the next run. One per shard (tag "shard-1-of-3").
#include <filesystem>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"

namespace pdamp::io {

std::string results_hash(const config::CaseConfig& c);

// What a folder holds from earlier runs.
struct FolderState {
  bool has_results = false;  // a manifest, a journal or one of pdamp's tables
  std::string hash;          // results hash from manifest.json ("" when none)
  std::string case_file;     // from manifest.json
  std::string status;        // "running", "finished", "stopped" (from manifest.json)
};
FolderState inspect_folder(const std::filesystem::path& folder);

// Moves pdamp's files of an earlier run (tables, manifest, journal, plots, histories, vtk/)
// into <folder>/previous.<n> (the first free n) and returns that folder.
std::filesystem::path move_aside(const std::filesystem::path& folder);

// The marker of a run in progress (see above). The constructor refuses (pdamp::Error) when a
// live process on this host holds the same marker; the destructor removes it.
class RunningMarker {
 public:
  RunningMarker(const std::filesystem::path& folder, const std::string& tag, const config::CaseConfig& c);
  ~RunningMarker();
  RunningMarker(const RunningMarker&) = delete;
  RunningMarker& operator=(const RunningMarker&) = delete;
  // A note when a stale marker (a killed run's) was taken over, else "".
  const std::string& note() const { return note_; }

 private:
  std::filesystem::path path_;
  std::string note_;
};

// The runs writing into `folder` now: live processes on this host holding a marker (not this one).
std::vector<std::string> live_runs(const std::filesystem::path& folder);

// The markers of runs now writing into `folder` (file names), stale ones included.
std::vector<std::string> running_markers(const std::filesystem::path& folder);

}  // namespace pdamp::io

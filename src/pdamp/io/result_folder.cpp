#include "pdamp/io/result_folder.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <regex>
#include <sstream>

#include "pdamp/core/error.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/json.hpp"
#include "pdamp/io/run_manifest.hpp"

namespace pdamp::io {

namespace {

// pdamp's own files in a result folder (what move_aside moves).
bool is_pdamp_file(const std::string& name) {
  static const char* const exact[] = {"frf.csv",     "energy.csv",          "cases.csv",  "runs.csv",
                                      "baseline.csv", "summary.json",       "manifest.json", "resolved.toml",
                                      "damper.csv",  "damper_summary.csv", "points",     "vtk", "input"};
  for (const char* e : exact)
    if (name == e) return true;
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  auto ends = [&](const char* p) {
    const std::string s(p);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  return (starts("manifest.") && ends(".json")) || (starts("history_") && ends(".csv")) || ends(".png") || ends(".svg") || (starts("plot_") && ends(".py"));
}

bool is_result_file(const std::string& name) {
  return name == "manifest.json" || name == "points" || name == "frf.csv" || name == "damper.csv" ||
         name == "summary.json";
}

std::string json_string(const std::string& text, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(text, m, re) ? m[1].str() : std::string();
}

std::string host_name() {
  char h[256] = {};
  if (gethostname(h, sizeof h - 1) != 0) return "unknown";
  return h;
}

}  // namespace

std::string results_hash(const config::CaseConfig& c) {
  // Drop the keys that only say where and how fast: [run] output, jobs and the checkpoint
  // intervals, [output] plot.
  std::istringstream in(c.resolved_toml);
  std::string line, section, kept;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') section = line;
    const std::string key = line.substr(0, line.find(" = "));
    const bool drop = (section == "[run]" && (key == "output" || key == "jobs" || key == "checkpoint_cycles" ||
                                                  key == "checkpoint_minutes")) ||
                      (section == "[output]" && key == "plot") || (!line.empty() && line[0] == '#');
    if (!drop) kept += line + "\n";
  }
  return fnv1a_hex(kept);
}

FolderState inspect_folder(const std::filesystem::path& folder) {
  FolderState s;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return s;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (is_result_file(e.path().filename().string())) s.has_results = true;
  // manifest.json, else a shard's manifest.<tag>.json.
  auto manifest = folder / "manifest.json";
  if (!std::filesystem::exists(manifest, ec))
    for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("manifest.", 0) == 0 && e.path().extension() == ".json") {
        manifest = e.path();
        s.has_results = true;
        break;
      }
    }
  if (std::filesystem::exists(manifest, ec)) {
    const std::string text = read_text_file(manifest);
    s.hash = json_string(text, "results_hash");
    s.case_file = json_string(text, "case");
    s.status = json_string(text, "status");
  }
  return s;
}

std::filesystem::path move_aside(const std::filesystem::path& folder) {
  std::filesystem::path dest;
  for (int n = 1;; ++n) {
    dest = folder / fmt::format("previous.{}", n);
    if (!std::filesystem::exists(dest)) break;
  }
  std::filesystem::create_directories(dest);
  std::vector<std::filesystem::path> moving;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (is_pdamp_file(e.path().filename().string())) moving.push_back(e.path());
  for (const auto& p : moving) std::filesystem::rename(p, dest / p.filename());
  return dest;
}

std::vector<std::string> running_markers(const std::filesystem::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("running", 0) == 0 && e.path().extension() == ".json") out.push_back(n);
  }
  return out;
}

namespace {
// The marker's pid when a live process on this host holds it, else 0.
long live_pid(const std::filesystem::path& marker, std::string& text) {
  text = read_text_file(marker);
  const std::regex re("\"pid\"\\s*:\\s*([0-9]+)");
  std::smatch m;
  const long pid = std::regex_search(text, m, re) ? std::stol(m[1].str()) : 0;
  const bool alive = json_string(text, "host") == host_name() && pid > 0 &&
                     (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
  return alive ? pid : 0;
}
}  // namespace

std::vector<std::string> live_runs(const std::filesystem::path& folder) {
  std::vector<std::string> out;
  for (const auto& n : running_markers(folder)) {
    std::string text;
    const long pid = live_pid(folder / n, text);
    if (pid != 0 && pid != static_cast<long>(getpid()))
      out.push_back(fmt::format("{} (pid {}, started {})", n, pid, json_string(text, "started_utc")));
  }
  return out;
}

RunningMarker::RunningMarker(const std::filesystem::path& folder, const std::string& tag,
                             const config::CaseConfig& c)
    : path_(folder / (tag.empty() ? std::string("running.json") : fmt::format("running.{}.json", tag))) {
  const std::string host = host_name();
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) {
    std::string text;
    const long live = live_pid(path_, text);
    const std::regex re("\"pid\"\\s*:\\s*([0-9]+)");
    std::smatch m;
    const long pid = std::regex_search(text, m, re) ? std::stol(m[1].str()) : 0;
    const std::string other_host = json_string(text, "host");
    if (live != 0 && live != static_cast<long>(getpid()))
      throw Error(fmt::format("{}: a run (pid {} on {}, started {}) is writing into this folder; wait for it or "
                              "stop it, or choose another --output",
                              path_.string(), pid, other_host, json_string(text, "started_utc")));
    note_ = fmt::format("{}: taking over the marker of an earlier run that did not finish (pid {} on {}, started {})",
                        path_.filename().string(), pid, other_host, json_string(text, "started_utc"));
  }
  char stamp[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  JsonWriter j;
  j.begin_object();
  j.value("program", "pdamp");
  j.value("pid", static_cast<long long>(getpid()));
  j.value("host", host);
  j.value("started_utc", stamp);
  j.value("case", c.source_file);
  j.value("results_hash", results_hash(c));
  j.end_object();
  write_file_atomic(path_, j.str());
}

RunningMarker::~RunningMarker() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace pdamp::io

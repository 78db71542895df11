#include "pdamp/io/run_manifest.hpp"

#include <fmt/format.h>

#include <ctime>

#include "pdamp/io/json.hpp"
#include "pdamp/io/result_folder.hpp"
#include "pdamp/version.hpp"

namespace pdamp::io {

std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string run_manifest(const config::CaseConfig& c, const ManifestInfo& m) {
  char stamp[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  JsonWriter j;
  j.begin_object();
  j.value("program", "pdamp");
  j.value("version", kVersion);
  j.value("git_commit", kGitCommit);
  j.value("case", c.source_file);
  j.value("config_hash_fnv1a", fnv1a_hex(c.resolved_toml));
  j.value("results_hash", results_hash(c));
  j.value("seed", static_cast<long long>(c.run.seed));
  j.value("status", m.status);
  j.value("points", m.points_total);
  j.value("points_done", m.points_done);
  if (!m.shard.empty()) j.value("shard", m.shard);
  j.value("mpi_ranks", m.ranks);
  j.value(m.status == "running" ? "started_utc" : "written_utc", stamp);
  j.value("wall_time_s", m.wall_seconds);
  j.value("steps", static_cast<long long>(m.steps));
  j.value("particle_steps", m.particle_steps);
  j.value("threads", m.threads);
  j.value("particle_steps_per_s", m.wall_seconds > 0 ? m.particle_steps / m.wall_seconds : 0.0);
  j.end_object();
  return j.str();
}

}  // namespace pdamp::io

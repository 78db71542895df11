#pragma once
// The run manifest: what produced a result folder (version, source revision, configuration
// hash, results hash, status, points, timings, threads), written as manifest.json next to the
// results: when a run starts (status "running"), and when it ends ("finished", or "stopped"
// with the points still to do).
#include <cstdint>
#include <string>
#include <string_view>

#include "pdamp/config/case_config.hpp"

namespace pdamp::io {

// 64-bit FNV-1a hash, as 16 hex digits (of the resolved configuration).
std::string fnv1a_hex(std::string_view text);

struct ManifestInfo {
  std::string status = "finished";  // running, finished, stopped
  std::size_t points_total = 0, points_done = 0;
  std::string shard;                // "2/3" for a shard, "" for the whole study
  int ranks = 1;                    // MPI ranks
  double wall_seconds = 0.0;
  std::uint64_t steps = 0;
  double particle_steps = 0.0;      // the sum over every bed step of its particle count (the work done)
  int threads = 1;
};

std::string run_manifest(const config::CaseConfig& c, const ManifestInfo& m);

}  // namespace pdamp::io

#pragma once
// The one writer of a study's result files (the single process, or rank 0 of an MPI job): every
// file atomically (atomic_file.hpp), once the study's points are all in.
//   frequency response: frf.csv, energy.csv, cases.csv, runs.csv, baseline.csv, summary.json
//   isolated damper:    damper.csv, damper_summary.csv, summary.json
// and, for both, resolved.toml, manifest.json and the plots (output.plot, unless `plot` is off).
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/io/run_manifest.hpp"
#include "pdamp/study/damper_study.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp::io {

void write_frf_results(const config::CaseConfig& c, const study::FrfStudyResult& r, ManifestInfo m, bool plot,
                       bool quiet);
void write_damper_results(const config::CaseConfig& c, const study::DamperStudyResult& r, ManifestInfo m,
                          bool plot, bool quiet);

// resolved.toml and manifest.json (status "running") of a run that starts; `manifest_name` is
// manifest.json, or manifest.<tag>.json for a shard.
void write_run_start(const config::CaseConfig& c, const ManifestInfo& m, const std::string& manifest_name);

}  // namespace pdamp::io

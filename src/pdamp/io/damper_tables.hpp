#pragma once
// The tables of an isolated-damper study (damper.csv, damper_summary.csv) and its summary.json,
// as text (damper_tables.cpp says what each holds).
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/damper_study.hpp"

namespace pdamp::io {

std::string damper_csv(const std::vector<study::DamperPointResult>& points);
std::string damper_summary_csv(const std::vector<study::DamperPointSummary>& summary);
std::string damper_summary_json(const config::CaseConfig& c, const study::DamperStudyResult& r);

}  // namespace pdamp::io

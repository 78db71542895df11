#pragma once
// The tables of a frequency-response study (frf.csv, cases.csv, runs.csv, energy.csv) and its
// summary.json, as text (frf_tables.cpp says what each holds).
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/study/frf_study.hpp"

namespace pdamp::io {

std::string frf_csv(const study::FrfStudyResult& r, const config::CaseConfig& c);
std::string cases_csv(const study::FrfStudyResult& r, const config::CaseConfig& c);  // per case: mean, sd, K
std::string runs_csv(const study::FrfStudyResult& r, const config::CaseConfig& c);   // per run (case x fill seed)
std::string energy_csv(const study::FrfStudyResult& r, const config::CaseConfig& c);
std::string baseline_csv(const study::FrfStudyResult& r, const config::CaseConfig& c);  // the empty structure's FRF, fine grid
std::string frf_summary_json(const study::FrfStudyResult& r, const config::CaseConfig& c);

}  // namespace pdamp::io

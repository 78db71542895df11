// The figures of a frequency-response case over its fills (see frf_study.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "pdamp/study/frf_study.hpp"

namespace pdamp::study {

double power_at_resonance(const CaseResult& cr) {
  if (cr.points.empty()) return 0.0;
  const PointEnergy& e = cr.points[cr.resonance_point].energy;
  return e.particle_dissipation() / std::max(e.block_time, 1e-300);
}

namespace {

// The interval of the mean over the runs (see frf_study.hpp): their half-widths and the spread
// of their values combined.
Interval mean_interval(const std::vector<const CaseResult*>& runs, Interval CaseResult::*interval,
                       const SampleStatistic& values) {
  if (runs.size() == 1) return runs.front()->*interval;
  const auto k = static_cast<double>(runs.size());
  double h2 = 0.0;
  for (const CaseResult* r : runs) {
    const Interval& i = r->*interval;
    const double h = 0.5 * (i.high - i.low);
    h2 += h * h;
  }
  double half2 = h2 / (k * k);
  if (runs.size() > 1) {
    const double spread = student_t_975(static_cast<int>(runs.size()) - 1) * values.sd / std::sqrt(k);
    half2 += spread * spread;
  }
  const double half = std::sqrt(half2);
  if (!std::isfinite(half) || !std::isfinite(values.mean)) return {};
  return {values.mean - half, values.mean + half};
}

}  // namespace

std::vector<CaseSummary> summarise_cases(const std::vector<CaseResult>& runs, std::size_t seeds) {
  std::vector<CaseSummary> out;
  if (seeds == 0) return out;
  for (std::size_t first = 0; first + seeds <= runs.size(); first += seeds) {
    CaseSummary s;
    s.info = runs[first].info;
    s.seeds = seeds;
    auto stat = [&](auto field) {
      std::vector<double> v;
      for (std::size_t k = first; k < first + seeds; ++k) v.push_back(field(runs[k]));
      return sample_statistic(v);
    };
    using R = const CaseResult&;
    s.particles = stat([](R r) { return static_cast<double>(r.particles); });
    s.particle_mass = stat([](R r) { return r.particle_mass; });
    s.dt = stat([](R r) { return r.time_step.dt; });
    s.resonance_frequency = stat([](R r) { return r.peak.frequency; });
    s.peak_displacement = stat([](R r) { return r.peak.amplitude; });
    s.reference_peak = stat([](R r) { return r.reference_peak; });
    s.exact_reference_peak = stat([](R r) { return r.exact_reference_peak; });
    s.reduction_db = stat([](R r) { return r.reduction_db; });
    s.reduction_exact_db = stat([](R r) { return r.reduction_exact_db; });
    s.reduction_percent = stat([](R r) { return r.reduction_percent; });
    s.damping_ratio = stat([](R r) { return r.peak.damping_ratio; });
    s.power_at_resonance = stat([](R r) { return power_at_resonance(r); });
    std::vector<const CaseResult*> members;
    for (std::size_t k = first; k < first + seeds; ++k) {
      s.all_settled = s.all_settled && runs[k].all_settled;
      s.peak_resolved = s.peak_resolved && runs[k].peak_resolved;
      members.push_back(&runs[k]);
    }
    s.frequency_interval = mean_interval(members, &CaseResult::frequency_interval, s.resonance_frequency);
    s.peak_interval = mean_interval(members, &CaseResult::peak_interval, s.peak_displacement);
    s.reduction_db_interval = mean_interval(members, &CaseResult::reduction_db_interval, s.reduction_db);
    s.reduction_exact_db_interval = mean_interval(members, &CaseResult::reduction_exact_db_interval, s.reduction_exact_db);
    s.damping_ratio_interval = mean_interval(members, &CaseResult::damping_ratio_interval, s.damping_ratio);
    out.push_back(s);
  }
  return out;
}

}  // namespace pdamp::study

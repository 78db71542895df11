#include "pdamp/study/sweep_warnings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pdamp/study/frf_metrics.hpp"

namespace pdamp::study {

namespace {
constexpr double kSmallDeflection = 0.05;  // of the structure's largest extent
}

std::vector<std::string> sweep_warnings(const config::CaseConfig& c, const coupling::CoupledStructure& s,
                                        double amplitude) {
  std::vector<std::string> out;
  if (c.sweep.frequencies.empty() || s.response_rows.empty()) return out;
  const auto [lo_it, hi_it] = std::minmax_element(c.sweep.frequencies.begin(), c.sweep.frequencies.end());
  const double f_min = *lo_it, f_max = *hi_it;
  std::vector<double> modes;
  double nearest = -1.0, nearest_gap = 0.0;
  for (int k = 0; k < s.num_modes(); ++k) {
    const double f = s.modes.omega[k] / (2 * std::numbers::pi);
    if (f <= 0) continue;
    modes.push_back(f);
    const double gap = std::abs(f - std::clamp(f, f_min, f_max));
    if (nearest < 0 || gap < nearest_gap) nearest = f, nearest_gap = gap;
  }
  const bool mode_inside = std::any_of(modes.begin(), modes.end(), [&](double f) { return f >= f_min && f <= f_max; });
  if (!mode_inside && nearest > 0)
    out.push_back(fmt::format("warning: sweep.frequencies ({:.5g} - {:.5g} Hz) hold no natural frequency of the "
                              "structure; the nearest is {:.5g} Hz",
                              f_min, f_max, nearest));
  double extent = 0.0;
  if (s.model.num_nodes() > 0) {
    fem::Vector3 lo = s.model.nodes[0], hi = s.model.nodes[0];
    for (const auto& x : s.model.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    extent = (hi - lo).maxCoeff();
  }
  for (std::size_t r = 0; r < s.response_rows.size(); ++r) {
    const PeakMetrics p = exact_peak_metrics(
        [&](double f) { return std::abs(coupling::linear_response(s, f).at(r)); }, f_min, f_max, modes);
    if (r == 0 && f_max > f_min && !p.interior)
      out.push_back(fmt::format("warning: the empty structure's response at {} peaks at the end of the sweep "
                                "({:.5g} Hz): its resonance is outside sweep.frequencies",
                                c.responses.at(r).name, p.frequency));
    const double x = p.amplitude * amplitude;
    if (extent > 0 && x > kSmallDeflection * extent)
      out.push_back(fmt::format("warning: the predicted linear amplitude at {} is {:.3g} m at {:.5g} Hz, {:.0f} % of "
                                "the structure's size {:.3g} m: far beyond small deflection (more than {:.0f} %); "
                                "lower excitation.amplitude",
                                c.responses.at(r).name, x, p.frequency, 100 * x / extent, extent,
                                100 * kSmallDeflection));
  }
  return out;
}

}  // namespace pdamp::study

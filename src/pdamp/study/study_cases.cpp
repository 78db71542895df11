#include "pdamp/study/study_cases.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdamp::study {

std::vector<std::string> study_parameter_names(const config::CaseConfig& c) {
  std::vector<std::string> names;
  for (const auto& p : c.study.parameters) names.push_back(p.name);
  if (c.excitation.amplitudes.size() > 1) names.push_back("amplitude");
  return names;
}

void apply_parameter(config::CaseConfig& c, const std::string& name, double v) {
  if (name == "amplitude") {
    c.excitation.amplitudes = {v};
    return;
  }
  for (auto& d : c.dampers) {
    if (name == "fill_ratio") {
      d.particles.fill_ratio = v;
      d.particles.count.reset();
    } else if (name == "count") {
      d.particles.count = static_cast<std::int64_t>(std::llround(v));
      d.particles.fill_ratio.reset();
    } else if (name == "density") {
      d.particles.density = v;
    } else if (name == "diameter") {
      d.particles.diameter = v;
    } else if (name == "youngs_modulus") {
      d.particles.youngs_modulus = v;
    } else if (name == "friction") {
      d.contact.friction = v;
      d.wall_contact.friction = v;
    } else if (name == "restitution") {
      d.contact.restitution = v;
      d.wall_contact.restitution = v;
    } else if (name == "cavity_scale") {
      d.cavity.size *= v;
      d.cavity.diameter *= v;
      d.cavity.length *= v;
    } else {
      throw std::invalid_argument("unknown study parameter " + name);
    }
  }
}

std::vector<StudyCase> expand_study(const config::CaseConfig& c) {
  std::vector<std::pair<std::string, std::vector<double>>> axes;
  for (const auto& p : c.study.parameters) axes.emplace_back(p.name, p.values);
  if (c.excitation.amplitudes.size() > 1) axes.emplace_back("amplitude", c.excitation.amplitudes);
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.second.size();
  // Each case holds the base configuration without the study's lists and the resolved text (both
  // as long as the lists): memory linear in the number of cases, not quadratic.
  config::CaseConfig base = c;
  base.study.parameters.clear();
  base.resolved_toml.clear();
  if (base.excitation.amplitudes.size() > 1) base.excitation.amplitudes = {base.excitation.amplitudes.front()};
  std::vector<StudyCase> cases;
  cases.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    StudyCase sc;
    sc.index = k;
    sc.config = base;
    // Mixed-radix digits of k, the last axis fastest.
    std::size_t rest = k;
    std::vector<std::size_t> digit(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      digit[a] = rest % axes[a].second.size();
      rest /= axes[a].second.size();
    }
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const double v = axes[a].second[digit[a]];
      sc.values.emplace_back(axes[a].first, v);
      apply_parameter(sc.config, axes[a].first, v);
    }
    sc.amplitude = sc.config.excitation.amplitudes.at(0);
    cases.push_back(std::move(sc));
  }
  return cases;
}

std::vector<std::uint64_t> fill_seeds(const config::RunConfig& run) {
  if (!run.seeds.empty()) return run.seeds;  // study.seed
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < std::max(run.fill_seeds, 1); ++k) seeds.push_back(run.seed + static_cast<std::uint64_t>(k));
  return seeds;
}

std::string parameter_unit(const std::string& name, bool base_excitation) {
  if (name == "density") return "kg_per_m3";
  if (name == "diameter") return "m";
  if (name == "youngs_modulus") return "Pa";
  if (name == "amplitude") return base_excitation ? "m_per_s2" : "N";
  return "";  // dimensionless: no suffix
}

}  // namespace pdamp::study

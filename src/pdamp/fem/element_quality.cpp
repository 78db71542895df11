#include "pdamp/fem/element_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/constraints.hpp"

namespace pdamp::fem {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

double angle_between(const Vector3& a, const Vector3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
}

// Acute angle between two lines (directions a, b), degrees in [0, 90].
double line_angle(const Vector3& a, const Vector3& b) {
  const double t = angle_between(a, b);
  return t > 90 ? 180 - t : t;
}

template <std::size_t N>
void edges(const std::array<Vector3, N>& x, ElementQuality& q, double& lmin) {
  double lmax = 0;
  lmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < N; ++i) {
    const double l = (x[(i + 1) % N] - x[i]).norm();
    lmax = std::max(lmax, l);
    lmin = std::min(lmin, l);
  }
  q.length = lmax;
  q.aspect_ratio = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
}

}  // namespace

ElementQuality assess_quad(const std::array<Vector3, 4>& x) {
  ElementQuality q;
  q.type = ElementQuality::Type::Quad;
  double lmin = 0;
  edges(x, q, lmin);
  const Vector3 nsum = (x[2] - x[0]).cross(x[3] - x[1]);
  const double size = q.length;
  if (!(lmin > 1e-12 * size) || !(size > 0) || !(nsum.norm() > 1e-12 * size * size)) {
    q.degenerate = true;
    q.problem = lmin > 1e-12 * size ? "zero area" : "coincident nodes";
    q.scaled_jacobian = 0;
    return q;
  }
  const Vector3 n = nsum.normalized();
  q.scaled_jacobian = 1.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vector3 a = x[(i + 1) % 4] - x[i], b = x[(i + 3) % 4] - x[i];
    q.scaled_jacobian = std::min(q.scaled_jacobian, a.cross(b).dot(n) / (a.norm() * b.norm()));
  }
  const auto tri_normal = [&](int i, int j, int k) {
    return (x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(i)]).cross(x[static_cast<std::size_t>(k)] - x[static_cast<std::size_t>(i)]);
  };
  q.warp_deg = std::max(angle_between(tri_normal(0, 1, 2), tri_normal(0, 2, 3)),
                        angle_between(tri_normal(1, 2, 3), tri_normal(1, 3, 0)));
  const Vector3 m1 = 0.5 * (x[1] + x[2]) - 0.5 * (x[3] + x[0]);
  const Vector3 m2 = 0.5 * (x[2] + x[3]) - 0.5 * (x[0] + x[1]);
  q.skew_deg = 90.0 - line_angle(m1, m2);
  if (!(q.scaled_jacobian > 1e-8)) {
    q.degenerate = true;
    q.problem = fmt::format("non-positive Jacobian (scaled Jacobian {:.3g}: collinear, non-convex or folded corner)",
                            q.scaled_jacobian);
  }
  return q;
}

ElementQuality assess_triangle(const std::array<Vector3, 3>& x) {
  ElementQuality q;
  q.type = ElementQuality::Type::Triangle;
  double lmin = 0;
  edges(x, q, lmin);
  const double size = q.length;
  if (!(lmin > 1e-12 * size) || !(size > 0)) {
    q.degenerate = true;
    q.problem = "coincident nodes";
    q.min_angle_deg = 0;
    return q;
  }
  q.min_angle_deg = 180;
  q.skew_deg = 0;
  double min_sine = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vector3 a = x[(i + 1) % 3] - x[i], b = x[(i + 2) % 3] - x[i];
    q.min_angle_deg = std::min(q.min_angle_deg, angle_between(a, b));
    min_sine = std::min(min_sine, a.cross(b).norm() / (a.norm() * b.norm()));
    const Vector3 median = 0.5 * (x[(i + 1) % 3] + x[(i + 2) % 3]) - x[i];
    const Vector3 midline = 0.5 * (x[(i + 1) % 3] - x[(i + 2) % 3]);
    q.skew_deg = std::max(q.skew_deg, 90.0 - line_angle(median, midline));
  }
  if (!(min_sine > 1e-8)) {
    q.degenerate = true;
    q.problem = "collinear nodes (zero area)";
  }
  return q;
}

std::string element_name(const Model& model, const ElementQuality& e) {
  std::vector<int> nodes;
  const char* what = "";
  switch (e.type) {
    case ElementQuality::Type::Quad:
      what = "quadrilateral shell";
      nodes.assign(model.shells[static_cast<std::size_t>(e.index)].nodes.begin(), model.shells[static_cast<std::size_t>(e.index)].nodes.end());
      break;
    case ElementQuality::Type::Triangle:
      what = "triangular shell";
      nodes.assign(model.triangles[static_cast<std::size_t>(e.index)].nodes.begin(),
                   model.triangles[static_cast<std::size_t>(e.index)].nodes.end());
      break;
    case ElementQuality::Type::Beam:
      what = "beam";
      nodes.assign(model.beams[static_cast<std::size_t>(e.index)].nodes.begin(), model.beams[static_cast<std::size_t>(e.index)].nodes.end());
      break;
  }
  std::string list;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string n = node_name(model, nodes[i]);
    list += (i ? ", " : "") + n.substr(5);  // drop "node "
  }
  return fmt::format("{} {} (nodes {})", what, e.index, list);
}

QualityReport assess_quality(const Model& model, const QualityThresholds& t) {
  QualityReport r;
  r.thresholds = t;
  const auto node = [&](int n) -> const Vector3& {
    if (n < 0 || n >= model.num_nodes())
      throw InputError(fmt::format("model: an element refers to node {} (the model has {})", n, model.num_nodes()));
    return model.nodes[static_cast<std::size_t>(n)];
  };
  double size = 0;
  if (!model.nodes.empty()) {
    Vector3 lo = model.nodes.front(), hi = lo;
    for (const Vector3& p : model.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    size = (hi - lo).norm();
  }
  for (std::size_t e = 0; e < model.shells.size(); ++e) {
    const auto& n = model.shells[e].nodes;
    ElementQuality q = assess_quad({node(n[0]), node(n[1]), node(n[2]), node(n[3])});
    q.index = static_cast<int>(e);
    r.elements.push_back(q);
    ++r.quads;
  }
  for (std::size_t e = 0; e < model.triangles.size(); ++e) {
    const auto& n = model.triangles[e].nodes;
    ElementQuality q = assess_triangle({node(n[0]), node(n[1]), node(n[2])});
    q.index = static_cast<int>(e);
    r.elements.push_back(q);
    ++r.triangles;
  }
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    ElementQuality q;
    q.type = ElementQuality::Type::Beam;
    q.index = static_cast<int>(e);
    q.length = (node(model.beams[e].nodes[1]) - node(model.beams[e].nodes[0])).norm();
    if (!(q.length > 1e-12 * size)) {
      q.degenerate = true;
      q.problem = fmt::format("zero length ({:.3g} m)", q.length);
    }
    r.elements.push_back(q);
    ++r.beams;
  }
  for (std::size_t i = 0; i < r.elements.size(); ++i) {
    const ElementQuality& q = r.elements[i];
    const int at = static_cast<int>(i);
    if (q.degenerate) {
      ++r.degenerate;
      continue;
    }
    if (q.type == ElementQuality::Type::Beam) continue;
    if (q.aspect_ratio > r.worst_aspect || r.at_aspect < 0) r.worst_aspect = q.aspect_ratio, r.at_aspect = at;
    if (q.skew_deg > r.worst_skew || r.at_skew < 0) r.worst_skew = q.skew_deg, r.at_skew = at;
    r.over_aspect += q.aspect_ratio > t.aspect_ratio;
    r.over_skew += q.skew_deg > t.skew_deg;
    if (q.type == ElementQuality::Type::Quad) {
      if (q.warp_deg > r.worst_warp || r.at_warp < 0) r.worst_warp = q.warp_deg, r.at_warp = at;
      if (q.scaled_jacobian < r.worst_jacobian || r.at_jacobian < 0) r.worst_jacobian = q.scaled_jacobian, r.at_jacobian = at;
      r.over_warp += q.warp_deg > t.warp_deg;
      r.under_jacobian += q.scaled_jacobian < t.scaled_jacobian;
    } else {
      if (q.min_angle_deg < r.worst_min_angle || r.at_min_angle < 0) r.worst_min_angle = q.min_angle_deg, r.at_min_angle = at;
      r.under_min_angle += q.min_angle_deg < t.min_angle_deg;
    }
  }
  return r;
}

std::string describe(const Model& model, const QualityReport& r) {
  std::string out = fmt::format("elements: {} quadrilateral shells, {} triangular shells, {} beams\n", r.quads, r.triangles, r.beams);
  const auto worst = [&](const char* what, double v, int at, const char* fmt_unit, int count, const char* cmp, double limit) {
    if (at < 0) return;
    out += fmt::format("  {:<16} worst {:.3g}{} ({}); {} {} {:g}{}\n", what, v, fmt_unit,
                       element_name(model, r.elements[static_cast<std::size_t>(at)]), count, cmp, limit, fmt_unit);
  };
  worst("aspect ratio", r.worst_aspect, r.at_aspect, "", r.over_aspect, "above", r.thresholds.aspect_ratio);
  worst("warp", r.worst_warp, r.at_warp, " deg", r.over_warp, "above", r.thresholds.warp_deg);
  worst("skew", r.worst_skew, r.at_skew, " deg", r.over_skew, "above", r.thresholds.skew_deg);
  worst("scaled Jacobian", r.worst_jacobian, r.at_jacobian, "", r.under_jacobian, "below", r.thresholds.scaled_jacobian);
  worst("minimum angle", r.worst_min_angle, r.at_min_angle, " deg", r.under_min_angle, "below", r.thresholds.min_angle_deg);
  if (r.degenerate > 0) out += fmt::format("  {} degenerate elements\n", r.degenerate);
  return out;
}

void refuse_degenerate_elements(const Model& model) {
  const QualityReport r = assess_quality(model);
  if (r.degenerate == 0) return;
  for (const ElementQuality& q : r.elements)
    if (q.degenerate)
      throw InputError(fmt::format("model: {} is degenerate: {}{}", element_name(model, q), q.problem,
                                   r.degenerate > 1 ? fmt::format(" ({} degenerate elements in all)", r.degenerate) : ""));
}

}  // namespace pdamp::fem

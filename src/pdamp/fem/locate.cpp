#include "pdamp/fem/locate.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/shell_mitc4.hpp"

namespace pdamp::fem {

namespace {

constexpr double kXiN[4] = {-1, 1, 1, -1};
constexpr double kEtaN[4] = {-1, -1, 1, 1};

// Natural coordinates of the in-plane point q of a flat quad (local coordinates), Newton on the
// bilinear map from the centre; result unclamped.
Eigen::Vector2d invert_bilinear(const ShellFrame& f, const Eigen::Vector2d& q) {
  Eigen::Vector2d s(0, 0);
  for (int it = 0; it < 30; ++it) {
    Eigen::Vector2d x(0, 0);
    Eigen::Matrix2d j = Eigen::Matrix2d::Zero();  // columns d x / d xi, d x / d eta
    for (int i = 0; i < 4; ++i) {
      const double n = 0.25 * (1 + kXiN[i] * s[0]) * (1 + kEtaN[i] * s[1]);
      x += n * f.local[static_cast<std::size_t>(i)];
      j.col(0) += 0.25 * kXiN[i] * (1 + kEtaN[i] * s[1]) * f.local[static_cast<std::size_t>(i)];
      j.col(1) += 0.25 * kEtaN[i] * (1 + kXiN[i] * s[0]) * f.local[static_cast<std::size_t>(i)];
    }
    const Eigen::Vector2d ds = j.fullPivLu().solve(q - x);
    s += ds;
    s = s.cwiseMax(-10.0).cwiseMin(10.0);
    if (ds.norm() < 1e-14) break;
  }
  return s;
}

}  // namespace

// Ericson, Real-Time Collision Detection, 5.1.5: the Voronoi region of p among the triangle's
// vertices, edges and face decides which feature is nearest.
Vector3 triangle_nearest_weights(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& p) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

NearestNode nearest_node(const Model& model, const Vector3& p) {
  if (model.nodes.empty()) throw InputError("structure has no node");
  NearestNode best{0, std::numeric_limits<double>::infinity()};
  for (int n = 0; n < model.num_nodes(); ++n) {
    const double d = (model.nodes[static_cast<std::size_t>(n)] - p).norm();
    if (d < best.distance) best = {n, d};
  }
  return best;
}

std::vector<int> nodes_within(const Model& model, const Vector3& p, double radius) {
  std::vector<int> out;
  for (int n = 0; n < model.num_nodes(); ++n)
    if ((model.nodes[static_cast<std::size_t>(n)] - p).norm() <= radius) out.push_back(n);
  return out;
}

Location locate(const Model& model, const Vector3& p) {
  Location best;
  best.nearest = nearest_node(model, p);
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < model.shells.size(); ++e) {
    const ShellElement& el = model.shells[e];
    std::array<Vector3, 4> x;
    for (int i = 0; i < 4; ++i) x[static_cast<std::size_t>(i)] = model.nodes[static_cast<std::size_t>(el.nodes[static_cast<std::size_t>(i)])];
    const ShellFrame f = shell_frame(x);
    const Vector3 d = p - f.centroid;
    const Eigen::Vector2d q(d.dot(f.rotation.row(0)), d.dot(f.rotation.row(1)));
    Eigen::Vector2d s = invert_bilinear(f, q).cwiseMax(-1.0).cwiseMin(1.0);
    const Eigen::Vector4d n = quad_shape(s[0], s[1]);
    Vector3 foot = Vector3::Zero();
    for (int i = 0; i < 4; ++i) foot += n[i] * x[static_cast<std::size_t>(i)];
    // Flat element: the foot lies in the mean plane.
    foot -= (foot - f.centroid).dot(f.rotation.row(2).transpose()) * f.rotation.row(2).transpose();
    const double dist = (p - foot).norm();
    if (dist < best.distance) {
      best.kind = Location::Kind::Shell;
      best.element = static_cast<int>(e);
      best.nodes.assign(el.nodes.begin(), el.nodes.end());
      best.weights = {n[0], n[1], n[2], n[3]};
      best.foot = foot;
      best.distance = dist;
      best.thickness_allowance = 0.5 * model.shell_sections[static_cast<std::size_t>(el.section)].thickness;
    }
  }
  for (std::size_t e = 0; e < model.triangles.size(); ++e) {
    const TriShellElement& el = model.triangles[e];
    const Vector3& a = model.nodes[static_cast<std::size_t>(el.nodes[0])];
    const Vector3& b = model.nodes[static_cast<std::size_t>(el.nodes[1])];
    const Vector3& c = model.nodes[static_cast<std::size_t>(el.nodes[2])];
    const Vector3 w = triangle_nearest_weights(a, b, c, p);
    const Vector3 foot = w[0] * a + w[1] * b + w[2] * c;
    const double dist = (p - foot).norm();
    if (dist < best.distance) {
      best.kind = Location::Kind::Triangle;
      best.element = static_cast<int>(e);
      best.nodes.assign(el.nodes.begin(), el.nodes.end());
      best.weights = {w[0], w[1], w[2]};
      best.foot = foot;
      best.distance = dist;
      best.thickness_allowance = 0.5 * model.shell_sections[static_cast<std::size_t>(el.section)].thickness;
    }
  }
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    const BeamElement& el = model.beams[e];
    const Vector3& a = model.nodes[static_cast<std::size_t>(el.nodes[0])];
    const Vector3& b = model.nodes[static_cast<std::size_t>(el.nodes[1])];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const Vector3 foot = a + t * (b - a);
    const double dist = (p - foot).norm();
    if (dist < best.distance) {
      const BeamSection& s = model.beam_sections[static_cast<std::size_t>(el.section)];
      best.kind = Location::Kind::Beam;
      best.element = static_cast<int>(e);
      best.nodes = {el.nodes[0], el.nodes[1]};
      best.weights = {1 - t, t};
      best.foot = foot;
      best.distance = dist;
      // Half depth of the equivalent rectangle; a rod (no bending inertia): the radius of its area.
      best.thickness_allowance = s.rod ? std::sqrt(s.area / std::numbers::pi)
                                       : 0.5 * std::sqrt(12 * std::max(s.iy, s.iz) / s.area);
    }
  }
  if (best.element < 0) {
    best.kind = Location::Kind::Node;
    best.nodes = {best.nearest.node};
    best.weights = {1.0};
    best.foot = model.nodes[static_cast<std::size_t>(best.nearest.node)];
    best.distance = best.nearest.distance;
    best.thickness_allowance = 0.0;
  }
  return best;
}

}  // namespace pdamp::fem

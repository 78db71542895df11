#include "pdamp/fem/material_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "pdamp/fem/shell_mitc4.hpp"

namespace pdamp::fem {

namespace {

using Vec2 = Eigen::Vector2d;
using Piece = MaterialProbe::Piece;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

// Distance from q to the (convex, counter-clockwise) polygon, 0 inside, and its nearest point.
std::pair<double, Vec2> polygon_distance(const std::vector<Vec2>& poly, const Vec2& q) {
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = q;
  const double scale = std::abs(signed_area(poly));
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Vec2 ab = b - a;
    if (cross2(ab, q - a) < -1e-12 * scale) inside = false;
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Vec2 f = a + t * ab;
    const double d = (q - f).norm();
    if (d < best) {
      best = d;
      nearest = f;
    }
  }
  if (inside) return {0.0, q};
  return {best, nearest};
}

double segment_distance(const Vector3& a, const Vector3& b, const Vector3& p, Vector3* foot) {
  const Vector3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  *foot = a + t * ab;
  return (p - *foot).norm();
}

double piece_radius(const Piece& pc) {
  if (pc.kind == Piece::Kind::Beam) return pc.half.norm();
  double r = 0;
  for (const Vec2& q : pc.polygon) r = std::max(r, q.norm());
  return std::hypot(r, pc.half.z());
}

Piece shell_piece(const std::vector<Vector3>& x, double thickness) {
  Piece pc;
  if (x.size() == 4) {
    const ShellFrame f = shell_frame({x[0], x[1], x[2], x[3]});
    pc.kind = Piece::Kind::Quad;
    pc.origin = f.centroid;
    pc.axes = f.rotation;
    for (const auto& q : f.local) pc.polygon.push_back(q);
  } else {
    pc.kind = Piece::Kind::Triangle;
    pc.origin = (x[0] + x[1] + x[2]) / 3.0;
    const Vector3 e1 = (x[1] - x[0]).normalized();
    const Vector3 e3 = (x[1] - x[0]).cross(x[2] - x[0]).normalized();
    pc.axes.row(0) = e1.transpose();
    pc.axes.row(1) = e3.cross(e1).transpose();
    pc.axes.row(2) = e3.transpose();
    for (const Vector3& xi : x) {
      const Vector3 l = pc.axes * (xi - pc.origin);
      pc.polygon.emplace_back(l.x(), l.y());
    }
  }
  if (signed_area(pc.polygon) < 0) std::reverse(pc.polygon.begin(), pc.polygon.end());
  pc.half = {0, 0, 0.5 * thickness};
  pc.volume = std::abs(signed_area(pc.polygon)) * thickness;
  return pc;
}

Piece beam_piece(const Vector3& a, const Vector3& b, const BeamSection& s) {
  Piece pc;
  pc.kind = Piece::Kind::Beam;
  pc.origin = 0.5 * (a + b);
  const double length = (b - a).norm();
  const Vector3 ex = (b - a) / length;
  const Vector3 ez = (s.orientation - s.orientation.dot(ex) * ex).normalized();
  pc.axes.row(0) = ex.transpose();
  pc.axes.row(1) = ez.cross(ex).transpose();
  pc.axes.row(2) = ez.transpose();
  pc.half = {0.5 * length, 0.5 * std::sqrt(12 * s.iz / s.area), 0.5 * std::sqrt(12 * s.iy / s.area)};
  pc.volume = length * s.area;
  return pc;
}

}  // namespace

MaterialProbe::MaterialProbe(const Model& model, const Vector3& centre, double radius) {
  auto node = [&](int n) { return model.nodes[static_cast<std::size_t>(n)]; };
  auto keep = [&](Piece pc, int e) {
    pc.element = e;
    if ((pc.origin - centre).norm() <= radius + piece_radius(pc)) pieces_.push_back(std::move(pc));
  };
  std::map<std::pair<int, int>, int> edge_count;
  auto count_edges = [&](const auto& nodes) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const int a = nodes[i], b = nodes[(i + 1) % nodes.size()];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
  };
  std::vector<int> shell_use(model.nodes.size(), 0), beam_use(model.nodes.size(), 0);
  for (std::size_t e = 0; e < model.shells.size(); ++e) {
    const auto& el = model.shells[e];
    keep(shell_piece({node(el.nodes[0]), node(el.nodes[1]), node(el.nodes[2]), node(el.nodes[3])},
                     model.shell_sections[static_cast<std::size_t>(el.section)].thickness),
         static_cast<int>(e));
    count_edges(el.nodes);
    for (int n : el.nodes) ++shell_use[static_cast<std::size_t>(n)];
  }
  for (std::size_t e = 0; e < model.triangles.size(); ++e) {
    const auto& el = model.triangles[e];
    keep(shell_piece({node(el.nodes[0]), node(el.nodes[1]), node(el.nodes[2])},
                     model.shell_sections[static_cast<std::size_t>(el.section)].thickness),
         static_cast<int>(e));
    count_edges(el.nodes);
    for (int n : el.nodes) ++shell_use[static_cast<std::size_t>(n)];
  }
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    const auto& el = model.beams[e];
    keep(beam_piece(node(el.nodes[0]), node(el.nodes[1]), model.beam_sections[static_cast<std::size_t>(el.section)]),
         static_cast<int>(e));
    for (int n : el.nodes) ++beam_use[static_cast<std::size_t>(n)];
  }
  double reach = radius;
  for (const Piece& pc : pieces_) reach = std::max(reach, (pc.origin - centre).norm() + piece_radius(pc));
  for (const auto& [edge, count] : edge_count) {
    if (count != 1) continue;
    Vector3 foot;
    if (segment_distance(node(edge.first), node(edge.second), centre, &foot) <= reach)
      free_edges_.emplace_back(node(edge.first), node(edge.second));
  }
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    if (beam_use[n] == 1 && shell_use[n] == 0 && (model.nodes[n] - centre).norm() <= reach)
      free_ends_.push_back(model.nodes[n]);
}

std::vector<std::pair<double, double>> MaterialProbe::along(const Vector3& p, const Vector3& d) const {
  std::vector<std::pair<double, double>> out;
  for (const Piece& pc : pieces_) {
    const Vector3 l = pc.axes * (p - pc.origin), dl = pc.axes * d;
    if (pc.kind != Piece::Kind::Beam) {
      if (std::abs(dl.z()) < 1e-9) continue;  // along the plate: its crossing is not a thickness
      const double tm = -l.z() / dl.z();
      const Vec2 q(l.x() + tm * dl.x(), l.y() + tm * dl.y());
      if (polygon_distance(pc.polygon, q).first > 1e-12 * pc.half.z()) continue;
      const double w = pc.half.z() / std::abs(dl.z());
      out.emplace_back(tm - w, tm + w);
      continue;
    }
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int k = 0; k < 3; ++k) {
      const double h = pc.half[k] * (1 + 1e-12);
      if (std::abs(dl[k]) < 1e-15) {
        if (std::abs(l[k]) > h) miss = true;
        continue;
      }
      double a = (-h - l[k]) / dl[k], b = (h - l[k]) / dl[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (!miss && t0 <= t1) out.emplace_back(t0, t1);
  }
  return out;
}

int MaterialProbe::holder(const Vector3& x) const {
  int best = -1;
  double depth = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& pc = pieces_[i];
    const Vector3 l = pc.axes * (x - pc.origin);
    double dp;
    if (pc.kind == Piece::Kind::Beam) {
      const Vector3 s = pc.half - l.cwiseAbs();
      if (s.minCoeff() < 0) continue;
      dp = std::min(s.y(), s.z());
    } else {
      if (polygon_distance(pc.polygon, {l.x(), l.y()}).first > 0) continue;
      dp = pc.half.z() - std::abs(l.z());
      if (dp < 0) continue;
    }
    if (dp > depth) {
      depth = dp;
      best = static_cast<int>(i);
    }
  }
  return best;
}

MaterialProbe::Clearance MaterialProbe::clearance(const Vector3& x) const {
  const int h = holder(x);
  Clearance c;
  if (h >= 0) {
    const Piece& pc = pieces_[static_cast<std::size_t>(h)];
    const Vector3 l = pc.axes * (x - pc.origin);
    if (pc.kind == Piece::Kind::Beam) {
      const int k = pc.half.y() - std::abs(l.y()) < pc.half.z() - std::abs(l.z()) ? 1 : 2;
      c.value = pc.half[k] - std::abs(l[k]);
      Vector3 b = l;
      b[k] = std::copysign(pc.half[k], l[k]);
      c.boundary = pc.origin + pc.axes.transpose() * b;
      const Vector3 ex = pc.axes.row(0).transpose();
      for (const Vector3& end : free_ends_) {
        const double d = std::abs((x - end).dot(ex));
        if (d < c.value) {
          c.value = d;
          c.boundary = x - (x - end).dot(ex) * ex;
        }
      }
    } else {
      const Vector3 e3 = pc.axes.row(2).transpose();
      c.value = pc.half.z() - std::abs(l.z());
      c.boundary = x + std::copysign(c.value, l.z()) * e3;
      const Vector3 mid = x - l.z() * e3;
      for (const auto& [a, b] : free_edges_) {
        Vector3 foot;
        const double d = segment_distance(a, b, mid, &foot);
        if (d < c.value) {
          c.value = d;
          c.boundary = foot + l.z() * e3;
        }
      }
    }
    return c;
  }
  c.value = -std::numeric_limits<double>::infinity();
  for (const Piece& pc : pieces_) {
    const Vector3 l = pc.axes * (x - pc.origin);
    Vector3 nearest;
    if (pc.kind == Piece::Kind::Beam) {
      nearest = l.cwiseMax(-pc.half).cwiseMin(pc.half);
    } else {
      const auto [dt, q] = polygon_distance(pc.polygon, {l.x(), l.y()});
      (void)dt;
      nearest = {q.x(), q.y(), std::clamp(l.z(), -pc.half.z(), pc.half.z())};
    }
    const double d = (l - nearest).norm();
    if (-d > c.value) {
      c.value = -d;
      c.boundary = pc.origin + pc.axes.transpose() * nearest;
    }
  }
  return c;
}

std::pair<double, Vector3> MaterialProbe::overhang(const Vector3& p, const Vector3& d) const {
  double best = std::numeric_limits<double>::infinity();
  Vector3 where = p;
  for (const Piece& pc : pieces_) {
    const Vector3 l = pc.axes * (p - pc.origin), dl = pc.axes * d;
    Vector3 nearest;
    double dist;
    if (pc.kind == Piece::Kind::Beam) {
      // Across d: the local axis most nearly along d is dropped.
      int k = 0;
      dl.cwiseAbs().maxCoeff(&k);
      Vector3 q = l.cwiseMax(-pc.half).cwiseMin(pc.half);
      q[k] = l[k];
      dist = (l - q).norm();
      nearest = q;
      nearest[k] = std::clamp(l[k], -pc.half[k], pc.half[k]);
    } else {
      if (std::abs(dl.z()) < 1e-9) continue;
      const double tm = -l.z() / dl.z();
      const auto [dt, q] = polygon_distance(pc.polygon, {l.x() + tm * dl.x(), l.y() + tm * dl.y()});
      dist = dt;
      nearest = {q.x(), q.y(), 0.0};
    }
    if (dist < best) {
      best = dist;
      where = pc.origin + pc.axes.transpose() * nearest;
    }
  }
  return {best, where};
}

}  // namespace pdamp::fem

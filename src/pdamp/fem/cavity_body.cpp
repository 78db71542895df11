#include "pdamp/fem/cavity_body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp::fem {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double CavityBody::volume() const {
  if (shape == Shape::Box) return 8.0 * half.x() * half.y() * half.z();
  return kPi * half.x() * half.x() * 2.0 * half.z();
}

bool CavityBody::contains(const Vector3& x) const {
  const Vector3 l = to_local(x);
  const double eps = 1e-12 * half.norm();
  if (std::abs(l.z()) > half.z() + eps) return false;
  if (shape == Shape::Box) return std::abs(l.x()) <= half.x() + eps && std::abs(l.y()) <= half.y() + eps;
  return l.x() * l.x() + l.y() * l.y() <= (half.x() + eps) * (half.x() + eps);
}

double CavityBody::support(const Vector3& u) const {
  const Vector3 ul = rotation.transpose() * u;
  if (shape == Shape::Box) return half.x() * std::abs(ul.x()) + half.y() * std::abs(ul.y()) + half.z() * std::abs(ul.z());
  const double ua = std::clamp(std::abs(ul.z()), 0.0, 1.0);
  return half.x() * std::sqrt(1.0 - ua * ua) + half.z() * ua;
}

Vector3 CavityBody::extreme_point(const Vector3& u) const {
  const Vector3 ul = rotation.transpose() * u;
  Vector3 l;
  if (shape == Shape::Box) {
    for (int k = 0; k < 3; ++k) l[k] = ul[k] > 0 ? half[k] : ul[k] < 0 ? -half[k] : 0.0;
  } else {
    const double r = std::hypot(ul.x(), ul.y());
    l = {r > 0 ? half.x() * ul.x() / r : 0.0, r > 0 ? half.x() * ul.y() / r : 0.0,
         ul.z() > 0 ? half.z() : ul.z() < 0 ? -half.z() : 0.0};
  }
  return center + rotation * l;
}

std::optional<std::pair<double, double>> CavityBody::chord(const Vector3& p, const Vector3& d) const {
  const Vector3 pl = to_local(p), dl = rotation.transpose() * d;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  bool miss = false;
  // Slab |x_k| <= h_k along axis k: t in [(-h - p)/d, (h - p)/d] (ordered), or all/none when d_k = 0.
  auto slab = [&](int k) {
    const double h = half[k] * (1 + 1e-12);
    if (std::abs(dl[k]) < 1e-15) {
      if (std::abs(pl[k]) > h) miss = true;
      return;
    }
    double a = (-h - pl[k]) / dl[k], b = (h - pl[k]) / dl[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  };
  slab(2);
  if (shape == Shape::Box) {
    slab(0);
    slab(1);
  } else {
    // (p_x + t d_x)^2 + (p_y + t d_y)^2 <= R^2
    const double r = half.x() * (1 + 1e-12);
    const double a = dl.x() * dl.x() + dl.y() * dl.y();
    const double b = pl.x() * dl.x() + pl.y() * dl.y();
    const double c = pl.x() * pl.x() + pl.y() * pl.y() - r * r;
    if (a < 1e-30) {
      if (c > 0) return std::nullopt;
    } else {
      const double disc = b * b - a * c;
      if (disc < 0) return std::nullopt;
      const double s = std::sqrt(disc);
      t0 = std::max(t0, (-b - s) / a);
      t1 = std::min(t1, (-b + s) / a);
    }
  }
  if (miss || !(t0 <= t1)) return std::nullopt;
  return std::make_pair(t0, t1);
}

std::vector<Vector3> CavityBody::surface_points(int n) const {
  std::vector<Vector3> out;
  auto add = [&](const Vector3& l) { out.push_back(center + rotation * l); };
  // Node grids from -1 to 1 (edges and corners included: a corner is often where a wall is least).
  auto s = [n](int i) { return n > 1 ? -1.0 + 2.0 * i / (n - 1) : 0.0; };
  if (shape == Shape::Box) {
    for (int axis = 0; axis < 3; ++axis) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int side = -1; side <= 1; side += 2)
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            Vector3 l;
            l[axis] = side * half[axis];
            l[a] = s(i) * half[a];
            l[b] = s(j) * half[b];
            add(l);
          }
    }
    return out;
  }
  const int around = 4 * std::max(n, 2);
  for (int k = 0; k < around; ++k) {
    const double phi = 2 * kPi * k / around, cx = std::cos(phi), sy = std::sin(phi);
    for (int i = 0; i < n; ++i) add({half.x() * cx, half.x() * sy, s(i) * half.z()});
    for (int ring = 1; ring < n; ++ring) {
      const double r = half.x() * ring / std::max(n - 1, 1);
      add({r * cx, r * sy, -half.z()});
      add({r * cx, r * sy, half.z()});
    }
  }
  add({0, 0, -half.z()});
  add({0, 0, half.z()});
  return out;
}

std::vector<Vector3> CavityBody::volume_points(int m) const {
  std::vector<Vector3> out;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const Vector3 l((-1 + (i + 0.5) * 2.0 / m) * half.x(), (-1 + (j + 0.5) * 2.0 / m) * half.y(),
                        (-1 + (k + 0.5) * 2.0 / m) * half.z());
        if (shape == Shape::Cylinder && l.x() * l.x() + l.y() * l.y() > half.x() * half.x()) continue;
        out.push_back(center + rotation * l);
      }
  return out;
}

}  // namespace pdamp::fem

#include "pdamp/dem/cavity_overlap.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp::dem {

namespace {

constexpr double kShrink = 1.0 - 1e-9;  // touching cavities do not overlap

// The point of the (slightly shrunk) cavity farthest along the global direction d.
Vec3 support_point(const DamperSetup& s, const Vec3& d) {
  const Mat3& r = s.rest_rotation;
  const Vec3 l = r.transposed() * d;
  const Vec3 h = s.geometry.half_extent() * kShrink;
  Vec3 p;
  if (s.geometry.shape() == CavityShape::Box) {
    p = {l.x >= 0 ? h.x : -h.x, l.y >= 0 ? h.y : -h.y, l.z >= 0 ? h.z : -h.z};
  } else {
    const double rho = std::hypot(l.x, l.y);
    p = rho > 0 ? Vec3{h.x * l.x / rho, h.x * l.y / rho, 0.0} : Vec3{};
    p.z = l.z >= 0 ? h.z : -h.z;
  }
  return s.rest_center + r * p;
}

struct Simplex {
  Vec3 p[4];
  int n = 0;
};

// The GJK simplex step: reduces the simplex to the feature nearest the origin and sets the next
// search direction; true when the simplex (a tetrahedron) encloses the origin.
bool next_simplex(Simplex& s, Vec3& d) {
  const Vec3 a = s.p[s.n - 1], ao = -a;
  auto line = [&](const Vec3 b) {
    const Vec3 ab = b - a;
    if (dot(ab, ao) > 0) {
      s.p[0] = b, s.p[1] = a, s.n = 2;
      d = cross(cross(ab, ao), ab);
    } else {
      s.p[0] = a, s.n = 1;
      d = ao;
    }
  };
  auto triangle = [&](const Vec3 b, const Vec3 c) {  // a newest; by value: they may alias s.p
    const Vec3 ab = b - a, ac = c - a, abc = cross(ab, ac);
    if (dot(cross(abc, ac), ao) > 0) {
      if (dot(ac, ao) > 0) {
        s.p[0] = c, s.p[1] = a, s.n = 2;
        d = cross(cross(ac, ao), ac);
      } else {
        line(b);
      }
    } else if (dot(cross(ab, abc), ao) > 0) {
      line(b);
    } else if (dot(abc, ao) > 0) {
      s.p[0] = c, s.p[1] = b, s.p[2] = a, s.n = 3;
      d = abc;
    } else {
      s.p[0] = b, s.p[1] = c, s.p[2] = a, s.n = 3;
      d = -abc;
    }
  };
  switch (s.n) {
    case 2: line(s.p[0]); return false;
    case 3: triangle(s.p[1], s.p[0]); return false;
    default: {
      // The three faces through a, each normal turned away from the fourth vertex: the origin
      // beyond one of them continues from that face; beyond none, it is enclosed.
      const Vec3 b = s.p[2], c = s.p[1], e = s.p[0];
      const Vec3 faces[3][3] = {{b, c, e}, {c, e, b}, {e, b, c}};  // two face vertices, the fourth
      for (const auto& f : faces) {
        Vec3 n = cross(f[0] - a, f[1] - a);
        if (dot(n, f[2] - a) > 0) n = -n;
        if (dot(n, ao) > 0) {
          triangle(f[0], f[1]);
          return false;
        }
      }
      return true;
    }
  }
}

}  // namespace

bool cavities_overlap(const DamperSetup& a, const DamperSetup& b) {
  auto support = [&](const Vec3& d) { return support_point(a, d) - support_point(b, -d); };
  Vec3 d = b.rest_center - a.rest_center;
  if (norm2(d) == 0) d = {1, 0, 0};
  Simplex s;
  s.p[0] = support(d);
  s.n = 1;
  d = -s.p[0];
  const double scale = norm(a.geometry.half_extent()) + norm(b.geometry.half_extent());
  for (int iter = 0; iter < 128; ++iter) {
    if (norm(d) <= 1e-14 * scale) return true;  // the origin lies on the simplex
    const Vec3 p = support(d);
    if (dot(p, d) < 0) return false;  // d separates the cavities
    s.p[s.n++] = p;
    if (next_simplex(s, d)) return true;
  }
  return false;  // not decided: only near-touching curved walls get here
}

void require_separate_cavities(const std::vector<DamperSetup>& setups, const std::vector<config::DamperConfig>& dampers) {
  for (std::size_t j = 1; j < setups.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (cavities_overlap(setups[i], setups[j]))
        throw InputError(fmt::format("{}: the cavity of {} overlaps that of {} (centres ({:.4g}, {:.4g}, {:.4g}) and "
                                     "({:.4g}, {:.4g}, {:.4g}) m); allowed: cavities that share no volume",
                                     j < dampers.size() ? dampers[j].cavity.origin : setups[j].name, setups[j].name,
                                     setups[i].name, setups[j].rest_center.x, setups[j].rest_center.y,
                                     setups[j].rest_center.z, setups[i].rest_center.x, setups[i].rest_center.y,
                                     setups[i].rest_center.z));
}

}  // namespace pdamp::dem

#include "pdamp/fem/mesh/nastran_coords.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pdamp/core/error.hpp"

namespace pdamp::fem::mesh::nastran {

namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Local Cartesian coordinates from a system's coordinates (lengths already scaled).
Vector3 local_point(char type, const Vector3& q) {
  if (type == 'C') {
    const double t = radians(q[1]);
    return {q[0] * std::cos(t), q[0] * std::sin(t), q[2]};
  }
  if (type == 'S') {
    const double t = radians(q[1]), p = radians(q[2]);
    return {q[0] * std::sin(t) * std::cos(p), q[0] * std::sin(t) * std::sin(p), q[0] * std::cos(t)};
  }
  return q;
}

Vector3 scaled(char type, const Vector3& raw, double s) {
  if (type == 'C') return {raw[0] * s, raw[1], raw[2] * s};
  if (type == 'S') return {raw[0] * s, raw[1], raw[2]};
  return raw * s;
}

}  // namespace

CoordSystems::CoordSystems(const std::vector<CordRec>& cards, const std::vector<std::string>& files, double length_scale)
    : scale_(length_scale) {
  systems_.resize(cards.size());
  for (std::size_t i = 0; i < cards.size(); ++i) index_[cards[i].id] = i;
  std::vector<int> state(cards.size(), 0);
  for (std::size_t i = 0; i < cards.size(); ++i) resolve(i, state, cards, files);
}

void CoordSystems::resolve(std::size_t i, std::vector<int>& state, const std::vector<CordRec>& cards,
                           const std::vector<std::string>& files) {
  if (state[i] == 2) return;
  const CordRec& c = cards[i];
  const std::string& file = files[static_cast<std::size_t>(c.at.file)];
  if (state[i] == 1)
    fail_field(file, c.rid.line, c.at.card, c.rid.k, "RID",
               fmt::format("coordinate system {} is defined through itself (a cycle of RID references)", c.id));
  state[i] = 1;
  if (c.rid.id != 0) {
    const auto it = index_.find(c.rid.id);
    if (it == index_.end())
      fail_field(file, c.rid.line, c.at.card, c.rid.k, "RID",
                 fmt::format("coordinate system {} is not defined (allowed: 0 or a CORD2R/CORD2C/CORD2S id)", c.rid.id));
    resolve(it->second, state, cards, files);
  }
  const Vector3 a = to_basic(c.rid.id, c.a), b = to_basic(c.rid.id, c.b), p = to_basic(c.rid.id, c.c);
  const double size = std::max({(b - a).norm(), (p - a).norm(), 1e-300});
  const Vector3 ez = b - a;
  const Vector3 ey = ez.cross(p - a);
  if (!(ez.norm() > 1e-12 * size) || !(ey.norm() > 1e-10 * size * size))
    fail_card(file, c.at.line, c.at.card,
              fmt::format("coordinate system {}: the points A, B, C define no frame (A = B, or C on the line A-B)", c.id));
  System& s = systems_[i];
  s.type = c.type;
  s.origin = a;
  s.axes.row(2) = ez.normalized().transpose();
  s.axes.row(1) = ey.normalized().transpose();
  s.axes.row(0) = s.axes.row(1).cross(s.axes.row(2)).normalized();
  state[i] = 2;
}

const CoordSystems::System& CoordSystems::get(long long cid) const {
  static const System basic;
  if (cid == 0) return basic;
  return systems_[index_.at(cid)];
}

char CoordSystems::type(long long cid) const { return get(cid).type; }

Vector3 CoordSystems::to_basic(long long cid, const Vector3& raw) const {
  const System& s = get(cid);
  return s.origin + s.axes.transpose() * local_point(s.type, scaled(s.type, raw, scale_));
}

std::optional<Eigen::Matrix3d> CoordSystems::axes_at(long long cid, const Vector3& p) const {
  const System& s = get(cid);
  if (s.type == 'R') return s.axes;
  const Vector3 q = s.axes * (p - s.origin);  // local Cartesian
  const double rho = std::hypot(q.x(), q.y());
  const double size = std::max(q.norm(), 1e-300);
  if (!(rho > 1e-12 * size) || q.norm() == 0.0) return std::nullopt;
  const double ct = q.x() / rho, st = q.y() / rho;
  Eigen::Matrix3d local;
  if (s.type == 'C') {
    local << ct, st, 0, -st, ct, 0, 0, 0, 1;
  } else {
    const double r = q.norm(), cth = q.z() / r, sth = rho / r;
    local << sth * ct, sth * st, cth,  // e_r
        cth * ct, cth * st, -sth,      // e_theta
        -st, ct, 0;                    // e_phi
  }
  return Eigen::Matrix3d(local * s.axes);
}

}  // namespace pdamp::fem::mesh::nastran

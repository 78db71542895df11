#pragma once
// A cavity's solid, seen by the structure's placement checks: a box or a capped cylinder with
// its centre c and rotation R (columns: its local axes in the global frame), in the structure's
// own (Eigen) terms so that fem does not depend on dem.
//
// Local coordinates x_l = R^T (x - c):
//   box       |x_l| <= h_x, |y_l| <= h_y, |z_l| <= h_z
//   cylinder  x_l^2 + y_l^2 <= R_c^2, |z_l| <= L/2          (half = (R_c, R_c, L/2))
// Chord of the line x(t) = p + t d (d a unit vector): the interval [t_in, t_out] of t inside the
// solid (slab method for the box; the quadratic |x_l,xy(t)|^2 = R_c^2 intersected with the end
// slabs for the cylinder). Support along a unit direction u: max over the solid of u . (x - c)
// (box: sum_k h_k |u . R e_k|; cylinder: R_c sqrt(1 - (u . a)^2) + L/2 |u . a|, a the axis).
// Units: m.
#include <optional>
#include <utility>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct CavityBody {
  enum class Shape { Box, Cylinder } shape = Shape::Box;
  Vector3 center = Vector3::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: local x, y, z in the global frame
  Vector3 half = Vector3::Zero();                          // box: h_x, h_y, h_z; cylinder: R_c, R_c, L/2

  double volume() const;
  Vector3 to_local(const Vector3& x) const { return rotation.transpose() * (x - center); }
  bool contains(const Vector3& x) const;
  double support(const Vector3& unit_direction) const;
  // A point of the solid farthest along the unit direction u (u . (x - c) = support(u)).
  Vector3 extreme_point(const Vector3& unit_direction) const;
  // [t_in, t_out] of the line p + t d inside the solid (d unit), or nothing when it misses.
  std::optional<std::pair<double, double>> chord(const Vector3& p, const Vector3& d) const;
  // Points on the solid's surface, about `per_edge` along each edge (box faces: per_edge^2 per
  // face; cylinder: 4 per_edge around, per_edge along, and rings on the caps), global frame.
  std::vector<Vector3> surface_points(int per_edge) const;
  // Centres of the cells of a regular m^3 grid over the local bounding box that lie inside (each
  // stands for 8 h_x h_y h_z / m^3 of volume), global frame.
  std::vector<Vector3> volume_points(int m) const;
  const char* noun() const { return shape == Shape::Box ? "box" : "cylinder"; }
};

}  // namespace pdamp::fem

#pragma once
// Nastran coordinate systems CORD2R (rectangular), CORD2C (cylindrical) and CORD2S (spherical),
// each defined by three points in its reference system RID (0 = basic), chained to any depth.
//
// Definition: A origin, B on the local z axis, C in the local x-z plane:
//   e_z = (B - A) / |B - A|,  e_y = e_z x (C - A) / |...|,  e_x = e_y x e_z.
// Coordinates of a point in a system (file values; theta, phi in degrees):
//   R (x, y, z)            -> local (x, y, z)
//   C (r, theta, z)        -> local (r cos theta, r sin theta, z)
//   S (r, theta, phi)      -> local (r sin theta cos phi, r sin theta sin phi, r cos theta)
//   basic = A + [e_x e_y e_z] local.
// Lengths (x, y, z, r) are multiplied by the unit scale on the way, angles are not.
// Displacement frame at a point (a GRID's CD): R the axes e_x, e_y, e_z; C the local radial,
// tangential and axial directions at the point (e_r, e_theta, e_z); S (e_r, e_theta, e_phi).
// These are undefined on the axis of a cylindrical system (and on the polar axis of a spherical
// one), where axes_at() says so.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "pdamp/fem/mesh/nastran_cards.hpp"

namespace pdamp::fem::mesh::nastran {

class CoordSystems {
 public:
  // Records must have distinct ids (the deck checks). Resolves the chain; throws InputError at the
  // card for a missing reference system, a cycle or three points that define no frame.
  CoordSystems(const std::vector<CordRec>& cards, const std::vector<std::string>& files, double length_scale);

  bool has(long long cid) const { return cid == 0 || index_.count(cid) != 0; }
  // Basic coordinates (SI) of a point given by its coordinates `raw` (file values) in system cid.
  Vector3 to_basic(long long cid, const Vector3& raw) const;
  // Rows = the frame's axes in basic components, at basic point p; nullopt where undefined.
  std::optional<Eigen::Matrix3d> axes_at(long long cid, const Vector3& p) const;
  char type(long long cid) const;

 private:
  struct System {
    char type = 'R';
    Vector3 origin = Vector3::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows e_x, e_y, e_z
  };
  void resolve(std::size_t i, std::vector<int>& state, const std::vector<CordRec>& cards,
               const std::vector<std::string>& files);
  const System& get(long long cid) const;
  std::unordered_map<long long, std::size_t> index_;
  std::vector<System> systems_;
  double scale_;
};

}  // namespace pdamp::fem::mesh::nastran

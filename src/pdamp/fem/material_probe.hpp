#pragma once
// The structure's material near a region, as solid pieces, for placing cavities on it.
//
// Pieces (one per element whose bounding sphere reaches the region):
//   shell (four- or three-node): the slab |e3 . (x - o)| <= h/2 over the element's polygon in its
//     flat mean plane (centroid o, unit normal e3, corners in the plane's axes e1, e2);
//   beam: the box |x_l| <= L/2, |y_l| <= b_y/2, |z_l| <= b_z/2 in the element's local axes (x along
//     the beam, z the section's orientation), with the section's equivalent rectangle
//     b_y = sqrt(12 I_z / A), b_z = sqrt(12 I_y / A): the rectangle of the same area and second
//     moments (exact for a rectangular section; for a round bar of diameter d a 0.87 d square, so a
//     check on it errs on the safe side).
// The material is the union of the pieces. Its boundary near a point x held by a piece: that
// piece's faces (shell: top and bottom, at h/2 - |e3 . (x - o)|; beam: the four sides), the free
// edges of the shell mesh (edges of one element only; the side face is the edge swept along the
// normal) and the free ends of beams (nodes of one beam element and no shell). Edges shared by
// two elements are inside the material, not boundary.
// Clearance c(x): the distance from x to that boundary, > 0 inside; outside every piece c(x) is
// minus the distance to the nearest piece.
// Along a line p + t d (d unit): the intervals of t inside each piece it crosses (shell: the slab
// around the crossing of the mid-plane, when that crossing lies on the element, of half width
// h / (2 |d . e3|); beam: slabs).
// Units: m. Brute force over the pieces: meant for set-up.
#include <utility>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

class MaterialProbe {
 public:
  struct Piece {
    enum class Kind { Quad, Triangle, Beam } kind = Kind::Quad;
    int element = -1;  // index into Model::shells, Model::triangles or Model::beams
    Vector3 origin = Vector3::Zero();                    // centroid (shell), mid-point (beam)
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows: e1, e2, e3 in the global frame
    std::vector<Eigen::Vector2d> polygon;                // shell corners in (e1, e2), counter-clockwise
    Vector3 half = Vector3::Zero();                      // shell (0, 0, h/2); beam (L/2, b_y/2, b_z/2)
    double volume = 0.0;                                 // m^3
  };
  struct Clearance {
    double value = 0.0;                // m, > 0 inside the material
    Vector3 boundary = Vector3::Zero();  // the nearest boundary point (inside) / material point (outside)
  };

  // The pieces of every element that comes within `radius` of `centre`.
  MaterialProbe(const Model& model, const Vector3& centre, double radius);

  bool empty() const { return pieces_.empty(); }
  const std::vector<Piece>& pieces() const { return pieces_; }

  std::vector<std::pair<double, double>> along(const Vector3& p, const Vector3& d) const;
  Clearance clearance(const Vector3& x) const;
  // For a line p + t d that misses the material: how far it passes beside the nearest piece,
  // measured across d (how far a footprint point hangs beyond the structure's edge), and the
  // piece's nearest point.
  std::pair<double, Vector3> overhang(const Vector3& p, const Vector3& d) const;
  // The piece holding x, the one where x lies deepest; -1 when x is outside every piece.
  int holder(const Vector3& x) const;

 private:
  std::vector<Piece> pieces_;
  std::vector<std::pair<Vector3, Vector3>> free_edges_;  // shell edges of one element only
  std::vector<Vector3> free_ends_;                       // beam nodes of one element only
};

}  // namespace pdamp::fem

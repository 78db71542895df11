#pragma once
// Where a cavity sits on the structure, measured on any fem::Model (four- and three-node shells,
// beams; built-in or read from a mesh), and what a bored cavity takes out of it.
//
// Surface mount (a box or canister fixed on the outside). n is the structure's normal at the
// point nearest the cavity centre (shell: the element normal; beam: the axis of the section's
// equivalent rectangle whose face the centre lies beyond), pointing towards the cavity. Lines x = g + t n through a grid of
// points g over the cavity's shadow (its projection along n: the footprint) give
//   footprint area  A = sum of the cells whose line crosses the cavity
//   over nothing    the cells whose line crosses no material; the overhang is the largest
//                   distance, across n, from such a line to the structure (beyond its edge)
//   gap             least, over the footprint, of t_in - t_top: from the top of the material
//                   under the cavity to where the line enters the cavity (< 0: they overlap)
//   penetration     deepest overlap of a line's cavity chord with any material interval
// A box sitting flat on a flat surface has gap = penetration = 0: its centre is half its height
// plus half the thickness from the mid-surface.
//
// Bore (a hole in the material): the clearance (material_probe.hpp) at points over the whole
// cavity wall; its least value is the thinnest wall left around the hole (< 0: the hole breaks
// out of the material by that much).
//
// Material of a bore: the cavity volume V is split over the elements it cuts by the share of
// a grid of points inside it that each element holds, V_e = V n_e / N; the element keeps the
// solid fraction s_e = 1 - V_e / V_elem of its density (the removed mass is rho_e V_e in total,
// where it is to the element's resolution) and, optionally, of its Young's modulus. Scaling
// element mass matrices by s_e in (0, 1] keeps the assembled mass matrix positive definite (a sum
// of positive semi-definite element matrices with positive weights, over the same coverage of the
// DOFs); a negative point mass -rho V at the bore would not: it subtracts rho V from the DOFs of
// one node, which carry only a share of the surrounding elements' mass, so a bore larger than
// that share (a few mm in a thin plate) makes the mass matrix indefinite and the eigenproblem
// meaningless. The centre of mass of the removed material moves to the element's own (an error of
// at most half an element); scaling the modulus by s_e is a first estimate of the local loss of
// stiffness (exact for membrane stiffness of a uniform cut, conservative for bending of a bore on
// the mid-plane).
// Units: m, kg.
#include <string>

#include "pdamp/fem/cavity_body.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct SurfaceMount {
  Vector3 foot = Vector3::Zero();      // structure point nearest the cavity centre
  Vector3 normal = Vector3::UnitZ();   // from the structure towards the cavity
  double centre_distance = 0.0;        // |centre - foot|, m
  double half_thickness = 0.0;         // of the material at the foot, along the normal, m
  double footprint_area = 0.0;         // m^2
  double area_over_nothing = 0.0;      // m^2
  double overhang = 0.0;               // m
  Vector3 overhang_point = Vector3::Zero();  // the footprint point farthest beyond the edge
  Vector3 edge_point = Vector3::Zero();      // the structure's point nearest to it
  double gap = 0.0;                    // m, see above
  double penetration = 0.0;            // m
  Vector3 penetration_point = Vector3::Zero();
  bool centre_in_material = false;
};
// Whether x lies in the material (in some element's solid, material_probe.hpp; for a beam its
// section's equivalent rectangle, not locate()'s allowance of half the larger dimension).
bool in_material(const Model& model, const Vector3& x);

// Throws InputError for a model without elements.
SurfaceMount measure_surface_mount(const Model& model, const CavityBody& body, int grid = 40);

struct BoreFit {
  double clearance = 0.0;  // m, the thinnest wall (< 0: breaks out by that much)
  Vector3 where = Vector3::Zero();     // point of the cavity wall where it is thinnest
  Vector3 boundary = Vector3::Zero();  // nearest point of the material's boundary to it
};
BoreFit measure_bore_fit(const Model& model, const CavityBody& body, int per_edge = 13);

struct BoreRemoval {
  double volume = 0.0;  // m^3 taken out
  double mass = 0.0;    // kg taken out
  int elements = 0;     // elements cut
  double least_solid_fraction = 1.0;
  bool stiffness = false;  // moduli scaled too
  std::string describe() const;
};
// Gives every cut element its own section and material with density (and, when `stiffness`,
// Young's modulus) scaled by its solid fraction.
BoreRemoval remove_bore_material(Model& model, const CavityBody& body, bool stiffness, int grid = 24);

}  // namespace pdamp::fem

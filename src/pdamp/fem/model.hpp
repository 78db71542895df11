#pragma once
// The finite-element model: nodes, materials, sections, elements, node sets, constraints, springs
// to ground and point masses. A plain value type; builders (builders.hpp) fill it, assembly
// (assembly.hpp) turns it into sparse matrices.
//
// Degrees of freedom: every node carries six, in the global frame, in this order:
//   0 ux, 1 uy, 2 uz  (translations, m)      3 rx, 4 ry, 5 rz  (small rotations, rad)
// Global DOF number = 6 * node + component. Rotations are rotation-vector components (right hand),
// so the displacement of a point rigidly attached at offset d from a node is u + r x d.
// Units: SI throughout (m, kg, s, N, Pa). Forces and moments are work-conjugate to these DOFs.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace pdamp::fem {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

inline constexpr int kDofPerNode = 6;

// Isotropic linear elastic material.
struct Material {
  double youngs_modulus = 2.1e11;  // E, Pa
  double poisson_ratio = 0.3;      // nu
  double density = 7850.0;         // rho, kg/m^3
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

// A flat four-node shell (MITC4 bending/shear + membrane + drilling penalty), see shell_mitc4.hpp.
struct ShellSection {
  double thickness = 0.0;  // h, m
  int material = 0;
};

enum class BeamTheory { EulerBernoulli, Timoshenko };

// A straight two-node beam, see beam3d.hpp. Local axes: x along the beam (node 0 -> node 1),
// z = the component of `orientation` normal to x, y = z cross x.
// A rod (`rod = true`, Nastran CROD/CONROD) carries axial force and torsion only: no bending or
// transverse shear stiffness, iy and iz unused (may be 0), any orientation.
struct BeamSection {
  double area = 0.0;        // A, m^2
  double iy = 0.0;          // second moment about local y (bending in the x-z plane), m^4
  double iz = 0.0;          // second moment about local z (bending in the x-y plane), m^4
  double torsion = 0.0;     // St Venant torsion constant J, m^4
  double shear_factor_y = 5.0 / 6.0;  // kappa for shear along local y (Timoshenko only)
  double shear_factor_z = 5.0 / 6.0;  // kappa for shear along local z
  Vector3 orientation{0, 0, 1};       // any vector not parallel to the beam
  BeamTheory theory = BeamTheory::EulerBernoulli;
  bool rod = false;                   // axial + torsion only
  int material = 0;
};

struct ShellElement {
  std::array<int, 4> nodes{};  // counter-clockwise seen from the side the normal points to
  int section = 0;
};

// A flat three-node shell (bending, membrane and drilling), see shell_tri3.hpp. Nodes
// counter-clockwise seen from the side the normal points to.
struct TriShellElement {
  std::array<int, 3> nodes{};
  int section = 0;
};

struct BeamElement {
  std::array<int, 2> nodes{};
  int section = 0;
};

// A scalar spring between two global DOFs (6 * node + component), or from one DOF to the ground
// when dof_b < 0 (Nastran CELAS1/CELAS2). Stiffness in N/m or N m/rad.
struct DofSpring {
  int dof_a = -1;
  int dof_b = -1;
  double stiffness = 0.0;
};

// DOF components as a bit mask: bit c (0..5) set = component c (ux, uy, uz, rx, ry, rz) takes
// part. Nastran's component strings "123456" map to bits 0..5.
using ComponentMask = unsigned;
inline constexpr ComponentMask kAllComponents = 0x3Fu;

// A rigid element (Nastran RBE2): the chosen components of every dependent node follow the rigid
// motion of the independent node, u_d = u_i + r_i x (x_d - x_i), r_d = r_i.
struct RigidLink {
  int independent = -1;
  std::vector<int> dependent;
  ComponentMask components = kAllComponents;
};

// An interpolation element (Nastran RBE3): the reference node's chosen components follow the
// weighted least-squares rigid fit of the motions of the independent nodes (it adds no stiffness).
struct InterpolationLink {
  int reference = -1;
  ComponentMask reference_components = 0x7u;
  std::vector<int> nodes;
  std::vector<double> weights;
  std::vector<ComponentMask> node_components;  // per node, usually 123
};

// A linear spring from a node to the (fixed) ground, diagonal in the global frame.
struct GroundSpring {
  int node = 0;
  Vector6 stiffness = Vector6::Zero();  // N/m (translations), N m/rad (rotations)
};

// A rigid inertia attached to one or more nodes. Its six motions (translation of its centre and
// rotation) are w = T u_nodes with T (6 x 6k); its kinetic energy 1/2 w'^T J w' gives the mass
// matrix T^T J T. See attachments.hpp for how T is built (rigid link to the nearest node, or
// shape-function weights of the element containing the point).
struct PointMass {
  std::vector<int> nodes;
  Eigen::MatrixXd transform;            // 6 x (6 * nodes.size())
  Matrix6 inertia = Matrix6::Zero();    // diag(m, m, m, Jx, Jy, Jz) about its centre, global axes
  Vector3 position = Vector3::Zero();   // where it is, m
};

// Axes the builders know, used to name the modes (bending, torsion, in-plane, ...).
struct ModelFrame {
  bool defined = false;
  Vector3 origin = Vector3::Zero();  // a point on the mid-line of the structure
  Vector3 axis = Vector3::UnitX();   // long direction (beam axis, plate length)
  Vector3 normal = Vector3::UnitZ(); // plate normal / beam's reference transverse direction
  enum class Kind { Generic, Plate, Beam, Sdof } kind = Kind::Generic;
};

struct Model {
  std::vector<Vector3> nodes;  // m
  std::vector<Material> materials;
  std::vector<ShellSection> shell_sections;
  std::vector<BeamSection> beam_sections;
  std::vector<ShellElement> shells;
  std::vector<TriShellElement> triangles;
  std::vector<BeamElement> beams;
  std::map<std::string, std::vector<int>> node_sets;
  std::vector<bool> fixed;  // per global DOF (6 * nodes.size()); true = held at zero
  std::vector<GroundSpring> springs;
  std::vector<DofSpring> dof_springs;
  std::vector<RigidLink> rigid_links;
  std::vector<InterpolationLink> interpolation_links;
  // The labels nodes carry in the file they were read from (empty for built-in models), so that
  // reports and errors name a node as the user knows it.
  std::vector<long long> node_labels;
  std::vector<PointMass> point_masses;
  // Lumped SDOF-style terms added straight to the diagonals (the sdof builder uses these).
  std::vector<std::pair<int, double>> dof_mass;       // (global DOF, kg or kg m^2)
  std::vector<std::pair<int, double>> dof_stiffness;  // (global DOF, N/m or N m/rad)
  ModelFrame frame;

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_dofs() const { return kDofPerNode * num_nodes(); }

  int add_node(const Vector3& x);
  int add_material(const Material& m);
  // Fixes all six DOFs of every node of the set (a clamp). Throws InputError if the set is
  // unknown or empty.
  void clamp(const std::string& node_set);
  void fix_dof(int node, int component);
  // Checks indices and positive properties, and refuses degenerate elements
  // (element_quality.hpp); throws InputError naming the first problem.
  void validate() const;
};

}  // namespace pdamp::fem

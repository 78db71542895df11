#include "pdamp/fem/assembly.hpp"

#include <fmt/format.h>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/beam3d.hpp"
#include "pdamp/fem/constraints.hpp"
#include "pdamp/fem/mass_lumping.hpp"
#include "pdamp/fem/shell_mitc4.hpp"
#include "pdamp/fem/shell_tri3.hpp"

namespace pdamp::fem {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

template <int N>
void scatter(Triplets& t, const Eigen::Matrix<double, 6 * N, 6 * N>& k, const std::array<int, N>& nodes) {
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          const double v = k(6 * a + i, 6 * b + j);
          if (v != 0.0) t.emplace_back(6 * nodes[static_cast<std::size_t>(a)] + i, 6 * nodes[static_cast<std::size_t>(b)] + j, v);
        }
}

template <int N>
void scatter_diagonal(Triplets& t, const Eigen::VectorXd& d, const std::array<int, N>& nodes) {
  for (int a = 0; a < N; ++a)
    for (int i = 0; i < 6; ++i) t.emplace_back(6 * nodes[static_cast<std::size_t>(a)] + i, 6 * nodes[static_cast<std::size_t>(a)] + i, d[6 * a + i]);
}

std::array<Vector3, 4> shell_coords(const Model& m, const ShellElement& e) {
  return {m.nodes[static_cast<std::size_t>(e.nodes[0])], m.nodes[static_cast<std::size_t>(e.nodes[1])],
          m.nodes[static_cast<std::size_t>(e.nodes[2])], m.nodes[static_cast<std::size_t>(e.nodes[3])]};
}

std::array<Vector3, 3> tri_coords(const Model& m, const TriShellElement& e) {
  return {m.nodes[static_cast<std::size_t>(e.nodes[0])], m.nodes[static_cast<std::size_t>(e.nodes[1])],
          m.nodes[static_cast<std::size_t>(e.nodes[2])]};
}

SparseMatrix build(int n, const Triplets& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

SparseMatrix restrict_matrix(const SparseMatrix& full, const DofMap& map) {
  Triplets t;
  t.reserve(static_cast<std::size_t>(full.nonZeros()));
  for (int col = 0; col < full.outerSize(); ++col) {
    const int fc = map.free_index[static_cast<std::size_t>(col)];
    if (fc < 0) continue;
    for (SparseMatrix::InnerIterator it(full, col); it; ++it) {
      const int fr = map.free_index[static_cast<std::size_t>(it.row())];
      if (fr >= 0) t.emplace_back(fr, fc, it.value());
    }
  }
  return build(map.num_free(), t);
}

}  // namespace

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& free) const {
  if (has_links()) return transform * free;
  Eigen::VectorXd full = Eigen::VectorXd::Zero(num_global());
  for (int i = 0; i < num_free(); ++i) full[global_index[static_cast<std::size_t>(i)]] = free[i];
  return full;
}

Eigen::VectorXd DofMap::restrict(const Eigen::VectorXd& full) const {
  Eigen::VectorXd free(num_free());
  for (int i = 0; i < num_free(); ++i) free[i] = full[global_index[static_cast<std::size_t>(i)]];
  return free;
}

Eigen::VectorXd DofMap::reduce_load(const Eigen::VectorXd& full) const {
  if (has_links()) return transform.transpose() * full;
  return restrict(full);
}

SparseMatrix assemble_full_stiffness(const Model& model) {
  model.validate();
  Triplets t;
  t.reserve(model.shells.size() * 576 + model.triangles.size() * 324 + model.beams.size() * 144 + 64);
  for (const ShellElement& e : model.shells) {
    const ShellSection& s = model.shell_sections[static_cast<std::size_t>(e.section)];
    scatter<4>(t, shell_stiffness(shell_coords(model, e), s.thickness, model.materials[static_cast<std::size_t>(s.material)]), e.nodes);
  }
  for (const TriShellElement& e : model.triangles) {
    const ShellSection& s = model.shell_sections[static_cast<std::size_t>(e.section)];
    scatter<3>(t, tri_shell_stiffness(tri_coords(model, e), s.thickness, model.materials[static_cast<std::size_t>(s.material)]), e.nodes);
  }
  for (const BeamElement& e : model.beams) {
    const BeamSection& s = model.beam_sections[static_cast<std::size_t>(e.section)];
    scatter<2>(t, beam_stiffness(model.nodes[static_cast<std::size_t>(e.nodes[0])], model.nodes[static_cast<std::size_t>(e.nodes[1])], s,
                                 model.materials[static_cast<std::size_t>(s.material)]),
               e.nodes);
  }
  for (const GroundSpring& s : model.springs)
    for (int c = 0; c < 6; ++c)
      if (s.stiffness[c] != 0.0) t.emplace_back(6 * s.node + c, 6 * s.node + c, s.stiffness[c]);
  for (const auto& [d, k] : model.dof_stiffness) t.emplace_back(d, d, k);
  // Scalar springs: k (u_a - u_b)^2 / 2, or k u_a^2 / 2 to the ground.
  for (const DofSpring& s : model.dof_springs) {
    t.emplace_back(s.dof_a, s.dof_a, s.stiffness);
    if (s.dof_b >= 0) {
      t.emplace_back(s.dof_b, s.dof_b, s.stiffness);
      t.emplace_back(s.dof_a, s.dof_b, -s.stiffness);
      t.emplace_back(s.dof_b, s.dof_a, -s.stiffness);
    }
  }
  return build(model.num_dofs(), t);
}

SparseMatrix assemble_full_mass(const Model& model, MassKind kind) {
  model.validate();
  Triplets t;
  t.reserve(model.shells.size() * 576 + model.triangles.size() * 324 + model.beams.size() * 144 + 64);
  for (const ShellElement& e : model.shells) {
    const ShellSection& s = model.shell_sections[static_cast<std::size_t>(e.section)];
    const Matrix24 m = shell_consistent_mass(shell_coords(model, e), s.thickness, model.materials[static_cast<std::size_t>(s.material)]);
    if (kind == MassKind::Consistent) scatter<4>(t, m, e.nodes);
    else scatter_diagonal<4>(t, hrz_lumped_diagonal(m), e.nodes);
  }
  for (const TriShellElement& e : model.triangles) {
    const ShellSection& s = model.shell_sections[static_cast<std::size_t>(e.section)];
    const Matrix18 m = tri_shell_consistent_mass(tri_coords(model, e), s.thickness, model.materials[static_cast<std::size_t>(s.material)]);
    if (kind == MassKind::Consistent) scatter<3>(t, m, e.nodes);
    else scatter_diagonal<3>(t, hrz_lumped_diagonal(m), e.nodes);
  }
  for (const BeamElement& e : model.beams) {
    const BeamSection& s = model.beam_sections[static_cast<std::size_t>(e.section)];
    const Matrix12 m = beam_consistent_mass(model.nodes[static_cast<std::size_t>(e.nodes[0])], model.nodes[static_cast<std::size_t>(e.nodes[1])], s,
                                            model.materials[static_cast<std::size_t>(s.material)]);
    if (kind == MassKind::Consistent) scatter<2>(t, m, e.nodes);
    else scatter_diagonal<2>(t, hrz_lumped_diagonal(m), e.nodes);
  }
  for (const PointMass& p : model.point_masses) {
    const Eigen::MatrixXd m = p.transform.transpose() * p.inertia * p.transform;
    for (std::size_t a = 0; a < p.nodes.size(); ++a)
      for (std::size_t b = 0; b < p.nodes.size(); ++b)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) {
            const double v = m(static_cast<Eigen::Index>(6 * a) + i, static_cast<Eigen::Index>(6 * b) + j);
            if (v != 0.0) t.emplace_back(6 * p.nodes[a] + i, 6 * p.nodes[b] + j, v);
          }
  }
  for (const auto& [d, m] : model.dof_mass) t.emplace_back(d, d, m);
  return build(model.num_dofs(), t);
}

namespace {

// With links: eliminate the dependent DOFs through T, then drop the retained DOFs that nothing
// touches (zero diagonal of both reduced matrices; both are positive semi-definite, so the whole
// row and column is zero and dropping it is exact).
AssembledSystem assemble_with_links(const Model& model, const SparseMatrix& k, const SparseMatrix& m) {
  const std::vector<DependentDof> links = link_constraints(model);
  const int n = model.num_dofs();
  const auto is_fixed = [&](int i) { return i < static_cast<int>(model.fixed.size()) && model.fixed[static_cast<std::size_t>(i)]; };
  std::vector<char> dependent(static_cast<std::size_t>(n), 0);
  for (const DependentDof& d : links) dependent[static_cast<std::size_t>(d.dof)] = 1;
  const auto make_transform = [&](const std::vector<int>& column_of, int columns) {
    Triplets t;
    for (int i = 0; i < n; ++i)
      if (column_of[static_cast<std::size_t>(i)] >= 0) t.emplace_back(i, column_of[static_cast<std::size_t>(i)], 1.0);
    for (const DependentDof& d : links)
      for (const auto& [j, c] : d.terms)
        if (column_of[static_cast<std::size_t>(j)] >= 0) t.emplace_back(d.dof, column_of[static_cast<std::size_t>(j)], c);
    SparseMatrix tm(n, columns);
    tm.setFromTriplets(t.begin(), t.end());
    tm.makeCompressed();
    return tm;
  };
  std::vector<int> candidate(static_cast<std::size_t>(n), -1);
  int nc = 0;
  for (int i = 0; i < n; ++i)
    if (!is_fixed(i) && !dependent[static_cast<std::size_t>(i)]) candidate[static_cast<std::size_t>(i)] = nc++;
  const SparseMatrix t0 = make_transform(candidate, nc);
  const Eigen::VectorXd kd = SparseMatrix(t0.transpose() * k * t0).diagonal();
  const Eigen::VectorXd md = SparseMatrix(t0.transpose() * m * t0).diagonal();
  AssembledSystem out;
  out.dofs.free_index.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int c = candidate[static_cast<std::size_t>(i)];
    if (c < 0 || (kd[c] == 0.0 && md[c] == 0.0)) continue;
    out.dofs.free_index[static_cast<std::size_t>(i)] = out.dofs.num_free();
    out.dofs.global_index.push_back(i);
  }
  if (out.dofs.num_free() == 0) throw InputError("structure: every degree of freedom is fixed; nothing can move");
  out.dofs.transform = make_transform(out.dofs.free_index, out.dofs.num_free());
  const SparseMatrix& tm = out.dofs.transform;
  out.stiffness = SparseMatrix(tm.transpose() * k * tm);
  out.mass = SparseMatrix(tm.transpose() * m * tm);
  // T^T A T is symmetric in exact arithmetic; make it so in floating point as well.
  out.stiffness = SparseMatrix(0.5 * (out.stiffness + SparseMatrix(out.stiffness.transpose())));
  out.mass = SparseMatrix(0.5 * (out.mass + SparseMatrix(out.mass.transpose())));
  out.stiffness.makeCompressed();
  out.mass.makeCompressed();
  return out;
}

}  // namespace

AssembledSystem assemble(const Model& model, MassKind kind) {
  const SparseMatrix k = assemble_full_stiffness(model);
  const SparseMatrix m = assemble_full_mass(model, kind);
  if (!model.rigid_links.empty() || !model.interpolation_links.empty()) return assemble_with_links(model, k, m);
  AssembledSystem out;
  const int n = model.num_dofs();
  out.dofs.free_index.assign(static_cast<std::size_t>(n), -1);
  const Eigen::VectorXd kd = k.diagonal(), md = m.diagonal();
  for (int i = 0; i < n; ++i) {
    const bool fixed = i < static_cast<int>(model.fixed.size()) && model.fixed[static_cast<std::size_t>(i)];
    const bool untouched = kd[i] == 0.0 && md[i] == 0.0;
    if (fixed || untouched) continue;
    out.dofs.free_index[static_cast<std::size_t>(i)] = out.dofs.num_free();
    out.dofs.global_index.push_back(i);
  }
  if (out.dofs.num_free() == 0) throw InputError("structure: every degree of freedom is fixed; nothing can move");
  out.stiffness = restrict_matrix(k, out.dofs);
  out.mass = restrict_matrix(m, out.dofs);
  return out;
}

Eigen::MatrixXd rigid_body_vectors(const Model& model, const Vector3& reference) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(model.num_dofs(), 6);
  for (int n = 0; n < model.num_nodes(); ++n) {
    const Vector3 d = model.nodes[static_cast<std::size_t>(n)] - reference;
    for (int c = 0; c < 3; ++c) {
      r(6 * n + c, c) = 1.0;
      Vector3 axis = Vector3::Zero();
      axis[c] = 1.0;
      const Vector3 u = axis.cross(d);
      r.block<3, 1>(6 * n, 3 + c) = u;
      r(6 * n + 3 + c, 3 + c) = 1.0;
    }
  }
  return r;
}

double total_mass(const Model& model, MassKind kind) {
  const SparseMatrix m = assemble_full_mass(model, kind);
  const Eigen::MatrixXd r = rigid_body_vectors(model, Vector3::Zero());
  const Eigen::VectorXd rx = r.col(0);
  return rx.dot(m * rx);
}

}  // namespace pdamp::fem

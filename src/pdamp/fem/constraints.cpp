#include "pdamp/fem/constraints.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "pdamp/core/error.hpp"

namespace pdamp::fem {

namespace {

constexpr const char* kComponent[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

using Terms = std::vector<std::pair<int, double>>;

// Rows of the rigid map of a point at offset d: translation = u + r x d, rotation = r, as
// coefficients on the 6 DOFs of the driving node.
Eigen::Matrix<double, 6, 6> rigid_map(const Vector3& d) {
  Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Identity();
  // r x d = -[d]x r
  g(0, 4) = d.z();
  g(0, 5) = -d.y();
  g(1, 3) = -d.z();
  g(1, 5) = d.x();
  g(2, 3) = d.y();
  g(2, 4) = -d.x();
  return g;
}

struct Builder {
  const Model& model;
  std::map<int, Terms> rows;
  std::map<int, std::string> owner;

  void add(int dof, Terms terms, const std::string& who) {
    const auto [it, fresh] = owner.emplace(dof, who);
    if (!fresh)
      throw InputError(fmt::format("model: {} component {} is dependent in both {} and {}; a DOF can be eliminated only once",
                                   node_name(model, dof / 6), kComponent[dof % 6], it->second, who));
    rows.emplace(dof, std::move(terms));
  }
};

}  // namespace

std::string node_name(const Model& model, int node) {
  if (node >= 0 && static_cast<std::size_t>(node) < model.node_labels.size())
    return fmt::format("node {}", model.node_labels[static_cast<std::size_t>(node)]);
  return fmt::format("node {}", node);
}

std::vector<DependentDof> link_constraints(const Model& model) {
  Builder b{model, {}, {}};
  const auto check = [&](int n, const std::string& who) {
    if (n < 0 || n >= model.num_nodes())
      throw InputError(fmt::format("model: {} refers to node {} (the model has {})", who, n, model.num_nodes()));
  };
  for (std::size_t l = 0; l < model.rigid_links.size(); ++l) {
    const RigidLink& r = model.rigid_links[l];
    const std::string who = fmt::format("rigid link {}", l);
    check(r.independent, who);
    if (r.dependent.empty()) throw InputError(fmt::format("model: {} has no dependent node", who));
    if ((r.components & kAllComponents) == 0) throw InputError(fmt::format("model: {} has no component", who));
    for (int d : r.dependent) {
      check(d, who);
      if (d == r.independent)
        throw InputError(fmt::format("model: {} lists its independent {} as dependent", who, node_name(model, d)));
      const Eigen::Matrix<double, 6, 6> g =
          rigid_map(model.nodes[static_cast<std::size_t>(d)] - model.nodes[static_cast<std::size_t>(r.independent)]);
      for (int c = 0; c < 6; ++c) {
        if (!(r.components >> c & 1u)) continue;
        Terms t;
        for (int j = 0; j < 6; ++j)
          if (g(c, j) != 0.0) t.emplace_back(6 * r.independent + j, g(c, j));
        b.add(6 * d + c, std::move(t), who);
      }
    }
  }
  for (std::size_t l = 0; l < model.interpolation_links.size(); ++l) {
    const InterpolationLink& r = model.interpolation_links[l];
    const std::string who = fmt::format("interpolation link {}", l);
    check(r.reference, who);
    if (r.nodes.empty()) throw InputError(fmt::format("model: {} has no independent node", who));
    if (r.weights.size() != r.nodes.size() || r.node_components.size() != r.nodes.size())
      throw InputError(fmt::format("model: {} needs one weight and one component set per independent node", who));
    const Vector3 xr = model.nodes[static_cast<std::size_t>(r.reference < 0 ? 0 : r.reference)];
    double lc = 0;
    for (int n : r.nodes) {
      check(n, who);
      if (n == r.reference)
        throw InputError(fmt::format("model: {} lists its reference {} as independent", who, node_name(model, n)));
      lc += (model.nodes[static_cast<std::size_t>(n)] - xr).norm();
    }
    lc /= static_cast<double>(r.nodes.size());
    if (!(lc > 0)) lc = 1.0;  // every independent node at the reference point: rotations weigh w
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(6, 6 * static_cast<Eigen::Index>(r.nodes.size()));
    for (std::size_t k = 0; k < r.nodes.size(); ++k) {
      if (!(r.weights[k] >= 0) || !std::isfinite(r.weights[k]))
        throw InputError(fmt::format("model: {} has weight {} on {}; allowed: >= 0", who, r.weights[k], node_name(model, r.nodes[k])));
      const Eigen::Matrix<double, 6, 6> g = rigid_map(model.nodes[static_cast<std::size_t>(r.nodes[k])] - xr);
      Eigen::Matrix<double, 6, 6> wk = Eigen::Matrix<double, 6, 6>::Zero();
      for (int c = 0; c < 6; ++c)
        if (r.node_components[k] >> c & 1u) wk(c, c) = r.weights[k] * (c < 3 ? 1.0 : lc * lc);
      a += g.transpose() * wk * g;
      rhs.block(0, 6 * static_cast<Eigen::Index>(k), 6, 6) = g.transpose() * wk;
    }
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(a);
    const double scale = a.diagonal().cwiseAbs().maxCoeff();
    lu.setThreshold(1e-10);
    if (!(scale > 0) || lu.rank() < 6)
      throw InputError(fmt::format("model: {} (reference {}): its independent nodes and components do not determine "
                                   "the reference's rigid motion (need three non-collinear nodes with translations, "
                                   "or rotations); rank {} of 6",
                                   who, node_name(model, r.reference), scale > 0 ? lu.rank() : 0));
    const Eigen::MatrixXd q = lu.solve(rhs);  // 6 x 6k
    for (int c = 0; c < 6; ++c) {
      if (!(r.reference_components >> c & 1u)) continue;
      // Round-off of the solve (entries below 1e-14 of the row's largest) is dropped.
      const double row_max = q.row(c).cwiseAbs().maxCoeff();
      Terms t;
      for (std::size_t k = 0; k < r.nodes.size(); ++k)
        for (int j = 0; j < 6; ++j) {
          const double v = q(c, 6 * static_cast<Eigen::Index>(k) + j);
          if (std::abs(v) > 1e-14 * row_max) t.emplace_back(6 * r.nodes[k] + j, v);
        }
      b.add(6 * r.reference + c, std::move(t), who);
    }
  }

  // Resolve chains by substitution (depth-first, cycle detection), merging equal DOFs.
  std::map<int, int> state;  // 1 = being resolved, 2 = done
  std::map<int, Terms> resolved;
  const auto resolve = [&](auto& self, int dof) -> const Terms& {
    const auto done = resolved.find(dof);
    if (done != resolved.end()) return done->second;
    if (state[dof] == 1)
      throw InputError(fmt::format("model: rigid/interpolation links form a cycle through {} component {} ({})",
                                   node_name(model, dof / 6), kComponent[dof % 6], b.owner.at(dof)));
    state[dof] = 1;
    std::map<int, double> acc;
    for (const auto& [j, c] : b.rows.at(dof)) {
      if (b.rows.count(j)) {
        for (const auto& [jj, cc] : self(self, j)) acc[jj] += c * cc;
      } else {
        acc[j] += c;
      }
    }
    Terms out(acc.begin(), acc.end());
    state[dof] = 2;
    return resolved.emplace(dof, std::move(out)).first->second;
  };
  std::vector<DependentDof> out;
  for (const auto& [dof, terms] : b.rows) {
    if (dof < static_cast<int>(model.fixed.size()) && model.fixed[static_cast<std::size_t>(dof)])
      throw InputError(fmt::format("model: {} component {} is both fixed and dependent in {}; fix the independent node instead",
                                   node_name(model, dof / 6), kComponent[dof % 6], b.owner.at(dof)));
    out.push_back({dof, resolve(resolve, dof)});
  }
  return out;
}

}  // namespace pdamp::fem

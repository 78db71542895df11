#include "pdamp/coupling/coupled_structure.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>

#include "pdamp/core/error.hpp"
#include "pdamp/coupling/cavity_placement.hpp"
#include "pdamp/fem/attachments.hpp"
#include "pdamp/fem/locate.hpp"
#include "pdamp/fem/modal_receptance.hpp"
#include "pdamp/fem/modal_solver.hpp"

namespace pdamp::coupling {

namespace {

fem::Vector3 v3(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 from(const fem::Vector3& v) { return {v.x(), v.y(), v.z()}; }

// A point that must lie in the material (attachment, force, response point).
fem::Location locate_in_material(const fem::Model& m, const Vec3& p, const std::string& origin, const char* what) {
  const fem::Location loc = fem::locate(m, v3(p));
  if (!loc.inside())
    throw InputError(fmt::format("{}: the {} ({:.6g}, {:.6g}, {:.6g}) m is off the structure: {:.4g} m from its "
                                 "nearest point ({:.6g}, {:.6g}, {:.6g}) m, allowed <= {:.4g} m (half the local thickness)",
                                 origin, what, p.x, p.y, p.z, loc.distance, loc.foot.x(), loc.foot.y(), loc.foot.z(),
                                 loc.thickness_allowance));
  return loc;
}

}  // namespace

CoupledStructure build_coupled_structure(const config::CaseConfig& c, const std::vector<dem::DamperSetup>& dampers) {
  CoupledStructure out;
  fem::BuiltStructure built = fem::build_structure(c.structure);
  out.notes = built.notes;
  fem::Model& model = built.model;

  // Cavities: placed on or bored into the structure (a bore takes its material out of the model
  // before the modes are solved); their empty mass is a point mass at the centre.
  std::vector<fem::Location> attach(dampers.size());
  for (std::size_t k = 0; k < dampers.size(); ++k) {
    const auto& d = dampers[k];
    const auto& a = c.dampers[k].attachment;
    for (auto& line : place_cavity(model, c.dampers[k].cavity, d)) out.notes.push_back(std::move(line));
    const fem::Location centre = fem::locate(model, v3(d.rest_center));
    const double reach = norm(d.geometry.half_extent());
    const Vec3 point = a.point ? *a.point : from(centre.foot);
    attach[k] = locate_in_material(model, point, a.origin, "attachment point");
    if (a.mass > 0.0 || norm(a.rotary_inertia) > 0.0) {
      const auto rep = fem::add_point_mass(model, v3(d.rest_center), a.mass, v3(a.rotary_inertia),
                                           fem::MassAttachment::NearestNode, centre.distance + 1e-9 + 1e-6 * reach);
      out.notes.push_back(fmt::format("{}: empty cavity mass {:.4g} kg {}", d.name, a.mass, rep.describe()));
    }
  }
  out.modes = fem::solve_modes(model, built.options);
  const fem::ModalModel& modes = out.modes;

  for (std::size_t k = 0; k < dampers.size(); ++k) {
    const auto& d = dampers[k];
    const auto& a = c.dampers[k].attachment;
    AttachedCavity cav;
    std::vector<int> nodes;
    if (a.region_radius > 0.0) {
      nodes = fem::nodes_within(model, attach[k].foot, a.region_radius);
      if (nodes.empty())
        throw InputError(fmt::format("{}: no node within region_radius = {:.4g} m of the attachment point", a.origin,
                                     a.region_radius));
      cav.description = fmt::format("mean motion of {} nodes within {:.4g} m", nodes.size(), a.region_radius);
    } else {
      nodes = {attach[k].nearest.node};
      cav.description = fmt::format("node {} ({:.3g} mm from the attachment point)", nodes[0],
                                    1e3 * attach[k].nearest.distance);
    }
    fem::Vector3 centroid = fem::Vector3::Zero();
    for (int n : nodes) centroid += model.nodes[static_cast<std::size_t>(n)];
    centroid /= static_cast<double>(nodes.size());
    const fem::ModalRows wa = modes.average_rows(nodes);
    Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
    t.block<3, 3>(0, 3) = -fem::skew(v3(d.rest_center) - centroid);
    cav.rows = t * wa;
    cav.reach = norm(d.geometry.half_extent());
    out.notes.push_back(fmt::format("{}: cavity carried by {}", d.name, cav.description));
    out.cavities.push_back(cav);
  }

  // Excitation.
  const auto& ex = c.excitation;
  out.excitation_direction = ex.direction;
  out.base_excitation = ex.kind == config::ExcitationConfig::Kind::Base;
  if (out.base_excitation) {
    out.unit_load = -(modes.participation.topRows(3).transpose() * v3(ex.direction));
  } else {
    const fem::Location p = locate_in_material(model, ex.point, ex.origin, "force point");
    fem::Vector6 dir = fem::Vector6::Zero();
    dir.head<3>() = v3(ex.direction);
    out.unit_load = modes.location_rows(p).transpose() * dir;
  }
  // Response points.
  for (const auto& r : c.responses) {
    const fem::Location p = locate_in_material(model, r.point, r.origin, "response point");
    fem::Vector6 dir = fem::Vector6::Zero();
    dir.head<3>() = v3(r.direction);
    out.response_rows.push_back(dir.transpose() * modes.location_rows(p));
    out.response_directions.push_back(r.direction);
  }
  out.model = std::move(model);
  return out;
}

void linear_steady_state(const CoupledStructure& s, double frequency, double amplitude, Eigen::VectorXd& q,
                         Eigen::VectorXd& qdot) {
  const int n = s.num_modes();
  const double w = 2.0 * 3.14159265358979323846 * frequency;
  q.setZero(n);
  qdot.setZero(n);
  for (int k = 0; k < n; ++k) {
    const double wk = s.modes.omega[k], z = s.modes.zeta[k];
    if (wk == 0.0) continue;
    const std::complex<double> g = fem::modal_receptance(wk, z, w);
    const double q0 = s.unit_load[k] * amplitude;
    q[k] = q0 * g.imag();         // Im(G e^{i w t}) at t = 0
    qdot[k] = q0 * w * g.real();  // d/dt Im(G e^{i w t}) at t = 0
  }
}

std::vector<std::complex<double>> linear_response(const CoupledStructure& s, double frequency) {
  const double w = 2.0 * 3.14159265358979323846 * frequency;
  std::vector<std::complex<double>> out;
  for (std::size_t r = 0; r < s.response_rows.size(); ++r) {
    std::complex<double> x = 0.0;
    for (int k = 0; k < s.num_modes(); ++k) {
      const double wk = s.modes.omega[k], z = s.modes.zeta[k];
      if (wk == 0.0) {
        if (s.unit_load[k] != 0.0 && s.response_rows[r][k] != 0.0)
          throw InputError("the structure has rigid-body modes (it is not held): no bounded frequency response; "
                           "clamp it or add springs to ground");
        continue;
      }
      x += s.response_rows[r][k] * s.unit_load[k] * fem::modal_receptance(wk, z, w);
    }
    // Base excitation: add the base's own displacement, -a/w^2 along e, seen along e_r.
    if (s.base_excitation) x += -dot(s.response_directions[r], s.excitation_direction) / (w * w);
    out.push_back(x);
  }
  return out;
}

}  // namespace pdamp::coupling

namespace pdamp::coupling {
double linear_cavity_speed(const CoupledStructure& s, std::size_t c, double frequency) {
  const double w = 2.0 * 3.14159265358979323846 * frequency;
  std::complex<double> v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < s.num_modes(); ++k) {
    const double wk = s.modes.omega[k], z = s.modes.zeta[k];
    if (wk == 0.0) continue;
    const std::complex<double> qk =
        s.unit_load[k] * fem::modal_receptance(wk, z, w) * std::complex<double>(0.0, w);
    for (int a = 0; a < 6; ++a) v[a] += s.cavities[c].rows(a, k) * qk;
  }
  if (s.base_excitation)
    for (int a = 0; a < 3; ++a) v[a] += s.excitation_direction[a] * std::complex<double>(0.0, -1.0 / w);
  const double translation = std::sqrt(std::norm(v[0]) + std::norm(v[1]) + std::norm(v[2]));
  const double rotation = std::sqrt(std::norm(v[3]) + std::norm(v[4]) + std::norm(v[5]));
  return translation + rotation * s.cavities[c].reach;
}
}  // namespace pdamp::coupling

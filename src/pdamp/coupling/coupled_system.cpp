#include "pdamp/coupling/coupled_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace pdamp::coupling {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

CoupledSystem::CoupledSystem(const CoupledStructure& structure, std::vector<dem::ParticleBed> beds,
                             std::vector<dem::DamperSetup> setups)
    : structure_(structure), beds_(std::move(beds)), setups_(std::move(setups)) {
  const int n = structure_.num_modes();
  q_.setZero(n);
  qdot_.setZero(n);
  qddot_.setZero(n);
  particle_load_.setZero(n);
  q_start_.setZero(n);
  qdot_start_.setZero(n);
  q_sub_.setZero(n);
  qdot_sub_.setZero(n);
  load_sum_.setZero(n);
  external_load_.setZero(n);
}

void CoupledSystem::add_reference_dashpot(const ReferenceDashpot& d) {
  if (d.cavity >= structure_.cavities.size() || !(d.coefficient >= 0.0))
    throw std::invalid_argument("reference dashpot: cavity index out of range or negative coefficient");
  dashpots_.push_back(d);
  dashpot_force_.push_back({});
}

Vec3 CoupledSystem::cavity_force(std::size_t c) const {
  Vec3 f = c < beds_.size() ? beds_[c].wall_load().force : Vec3{};
  for (std::size_t i = 0; i < dashpots_.size(); ++i)
    if (dashpots_[i].cavity == c) f += dashpot_force_[i];
  return f;
}

void CoupledSystem::update_dashpots(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  for (std::size_t i = 0; i < dashpots_.size(); ++i) {
    const Vec3 v = pose_at(dashpots_[i].cavity, q, qdot, t).velocity;
    dashpot_force_[i] = v * (-dashpots_[i].coefficient);
  }
}

bool CoupledSystem::has_particles() const {
  for (const auto& b : beds_)
    if (b.particles().size() > 0) return true;
  return false;
}

void CoupledSystem::set_drive(double frequency, double amplitude, double dt, int substeps) {
  frequency_ = frequency;
  amplitude_ = amplitude;
  omega_drive_ = kTwoPi * frequency;
  dt_ = dt;
  substeps_ = std::max(1, substeps);
  time_ = 0.0;  // a new point starts its own clock: the drive is amplitude sin(w t)
  flow_ = fem::ModalIntegrator(structure_.modes, dt);
  // Continuation: the particles keep their state; the beds adopt the new step.
  for (std::size_t c = 0; c < beds_.size(); ++c) beds_[c].prepare(cavity_pose(c), dem_dt());
  update_dashpots(time_, q_, qdot_);
  update_particle_load();
  update_acceleration();
}

void CoupledSystem::start_from_linear_steady_state() {
  // The cavity poses change from rest to the steady state's: carry each settled bed along.
  std::vector<dem::RigidPose> before(beds_.size());
  for (std::size_t c = 0; c < beds_.size(); ++c) before[c] = cavity_pose(c);
  linear_steady_state(structure_, frequency_, amplitude_, q_, qdot_);
  for (std::size_t c = 0; c < beds_.size(); ++c) {
    const dem::RigidPose after = cavity_pose(c);
    dem::Particles& p = beds_[c].particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.position[i] = after.to_global(before[c].to_local(p.position[i]));
      p.velocity[i] = after.point_velocity(p.position[i]);
      p.angular_velocity[i] = after.angular_velocity;
    }
    beds_[c].prepare(after, dem_dt());
  }
  update_dashpots(time_, q_, qdot_);
  update_particle_load();
  update_acceleration();
}

double CoupledSystem::drive(double t) const { return amplitude_ * std::sin(omega_drive_ * t); }

dem::RigidPose CoupledSystem::pose_at(std::size_t c, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                      double t) const {
  const fem::ModalRows& rows = structure_.cavities[c].rows;
  const Eigen::Matrix<double, 6, 1> w = rows * q;
  const Eigen::Matrix<double, 6, 1> v = rows * qdot;
  dem::RigidPose p;
  Vec3 base, base_velocity, base_acceleration;
  if (structure_.base_excitation && omega_drive_ > 0) {
    // Supports accelerating as a sin(w t) along e: displacement -a/w^2 sin, velocity -a/w cos.
    const Vec3& e = structure_.excitation_direction;
    base = e * (-amplitude_ / (omega_drive_ * omega_drive_) * std::sin(omega_drive_ * t));
    base_velocity = e * (-amplitude_ / omega_drive_ * std::cos(omega_drive_ * t));
    base_acceleration = e * drive(t);
  }
  p.center = setups_[c].rest_center + Vec3{w[0], w[1], w[2]} + base;
  p.rotation = rotation_from_vector({w[3], w[4], w[5]}) * setups_[c].rest_rotation;
  p.velocity = Vec3{v[0], v[1], v[2]} + base_velocity;
  p.angular_velocity = {v[3], v[4], v[5]};
  const Eigen::Matrix<double, 6, 1> a = rows * qddot_;
  p.acceleration = Vec3{a[0], a[1], a[2]} + base_acceleration;
  return p;
}

void CoupledSystem::update_particle_load() {
  particle_load_.setZero();
  for (std::size_t c = 0; c < beds_.size(); ++c) {
    const dem::WallLoad& l = beds_[c].wall_load();
    Eigen::Matrix<double, 6, 1> f;
    f << l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z;
    particle_load_.noalias() += structure_.cavities[c].rows.transpose() * f;
  }
  for (std::size_t i = 0; i < dashpots_.size(); ++i) {
    Eigen::Matrix<double, 6, 1> f;
    const Vec3& d = dashpot_force_[i];
    f << d.x, d.y, d.z, 0.0, 0.0, 0.0;
    particle_load_.noalias() += structure_.cavities[dashpots_[i].cavity].rows.transpose() * f;
  }
}

void CoupledSystem::update_acceleration() {
  const auto& m = structure_.modes;
  const double fext = drive(time_);
  for (int k = 0; k < q_.size(); ++k)
    qddot_[k] = structure_.unit_load[k] * fext + particle_load_[k] - 2.0 * m.zeta[k] * m.omega[k] * qdot_[k] -
                m.omega[k] * m.omega[k] * q_[k];
}

double CoupledSystem::structure_energy() const {
  double e = 0.0;
  for (int k = 0; k < q_.size(); ++k) {
    const double w = structure_.modes.omega[k];
    e += 0.5 * (qdot_[k] * qdot_[k] + w * w * q_[k] * q_[k]);
  }
  return e;
}

// One coupled step, in the order of the header.
void CoupledSystem::step() {
  const double h = 0.5 * dt_;
  double kinetic = 0.5 * qdot_.squaredNorm();
  qdot_ += particle_load_ * h;                                        // 1. half kick
  ledger_.exchange_work += 0.5 * qdot_.squaredNorm() - kinetic;

  q_start_ = q_;                                                      // 2. exact flow
  qdot_start_ = qdot_;
  const double e0 = structure_energy();
  external_load_.noalias() = structure_.unit_load * drive(time_ + h);
  flow_.advance(q_, qdot_, external_load_);
  const double work = external_load_.dot(q_ - q_start_);
  ledger_.input_work += work;
  ledger_.damping += work - (structure_energy() - e0);

  if (has_contents()) {                                               // 3.-4. walls move, DEM steps
    load_sum_.setZero();
    const double t0 = time_;
    for (int j = 1; j <= substeps_; ++j) {
      const double s = static_cast<double>(j) / substeps_;
      q_sub_ = q_start_ + s * (q_ - q_start_);
      qdot_sub_ = qdot_start_ + s * (qdot_ - qdot_start_ + particle_load_ * h);  // predicted at s = 1
      const double t = t0 + s * dt_;
      for (std::size_t c = 0; c < beds_.size(); ++c) {
        if (beds_[c].particles().size() == 0) continue;
        beds_[c].step(dem_dt(), pose_at(c, q_sub_, qdot_sub_, t));
        if (structure_.base_excitation)  // the walls' base velocity -a/w cos(w t) e works on the particles
          ledger_.base_work += dot(-beds_[c].wall_load().force, structure_.excitation_direction) *
                               (-amplitude_ / omega_drive_ * std::cos(omega_drive_ * t)) * dem_dt();
      }
      update_dashpots(t, q_sub_, qdot_sub_);
      for (std::size_t i = 0; i < dashpots_.size(); ++i)
        ledger_.dashpot -= dot(dashpot_force_[i], pose_at(dashpots_[i].cavity, q_sub_, qdot_sub_, t).velocity) * dem_dt();
      update_particle_load();                                         // 5. particles' load
      load_sum_ += particle_load_;
    }
    particle_load_ = load_sum_ / static_cast<double>(substeps_);
  }
  time_ += dt_;

  kinetic = 0.5 * qdot_.squaredNorm();                                // 6. half kick
  qdot_ += particle_load_ * h;
  ledger_.exchange_work += 0.5 * qdot_.squaredNorm() - kinetic;
  update_acceleration();
}

double CoupledSystem::response_displacement(std::size_t r) const {
  double x = structure_.response_rows[r].dot(q_);
  if (structure_.base_excitation && omega_drive_ > 0)
    x += dot(structure_.response_directions[r], structure_.excitation_direction) *
         (-amplitude_ / (omega_drive_ * omega_drive_) * std::sin(omega_drive_ * time_));
  return x;
}

double CoupledSystem::response_velocity(std::size_t r) const {
  double v = structure_.response_rows[r].dot(qdot_);
  if (structure_.base_excitation && omega_drive_ > 0)
    v += dot(structure_.response_directions[r], structure_.excitation_direction) *
         (-amplitude_ / omega_drive_ * std::cos(omega_drive_ * time_));
  return v;
}

double CoupledSystem::response_acceleration(std::size_t r) const {
  double a = structure_.response_rows[r].dot(qddot_);
  if (structure_.base_excitation)
    a += dot(structure_.response_directions[r], structure_.excitation_direction) * drive(time_);
  return a;
}

}  // namespace pdamp::coupling

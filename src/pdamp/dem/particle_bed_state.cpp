// A particle bed's state as bytes and back (particle_bed.hpp, export_state): plain state export
// for checkpoints, no file I/O. Between two steps the bed is fully described by the cavity pose,
// the particle fields (x, v, w, the forces F_n and torques of the last evaluation, which the next
// kick and the predictor read, and r, m, I), the neighbour list (reference positions, rows and
// pair histories xi_t with their validity marks), the wall histories and touching marks, whether
// the forces are valid for the predictor, the ledger (dissipation by mechanism and kind, wall
// work), the stored elastic energy, the wall load, the step count and the last contact scan's
// density switch (which only selects between two scans of identical result, but is carried so the
// continued run takes the same code path).
#include "pdamp/dem/particle_bed.hpp"

namespace pdamp::dem {

namespace {

void write_pose(StateWriter& w, const RigidPose& p) {
  w.vec3(p.center);
  for (const auto& row : p.rotation.m)
    for (double x : row) w.f64(x);
  w.vec3(p.velocity);
  w.vec3(p.angular_velocity);
  w.vec3(p.acceleration);
}

RigidPose read_pose(StateReader& r) {
  RigidPose p;
  p.center = r.vec3();
  for (auto& row : p.rotation.m)
    for (double& x : row) x = r.f64();
  p.velocity = r.vec3();
  p.angular_velocity = r.vec3();
  p.acceleration = r.vec3();
  return p;
}

void write_dissipation(StateWriter& w, const Dissipation& d) {
  w.f64(d.normal_damping);
  w.f64(d.tangential_damping);
  w.f64(d.friction_slip);
  w.f64(d.rolling);
}

Dissipation read_dissipation(StateReader& r) {
  Dissipation d;
  d.normal_damping = r.f64();
  d.tangential_damping = r.f64();
  d.friction_slip = r.f64();
  d.rolling = r.f64();
  return d;
}

}  // namespace

void ParticleBed::export_state(StateWriter& w) const {
  w.tag("particle bed");
  w.u64(particles_.size());
  w.u64(static_cast<std::uint64_t>(geometry_.face_count()));
  write_pose(w, pose_);
  const Particles& p = particles_;
  w.vec3s(p.position);
  w.vec3s(p.velocity);
  w.vec3s(p.angular_velocity);
  w.vec3s(p.force);
  w.vec3s(p.torque);
  w.f64s(p.radius);
  w.f64s(p.mass);
  w.f64s(p.inertia);
  neighbours_.export_state(w);
  w.flag(forces_valid_);
  w.u64(wall_history_.size());
  for (const ContactHistory& h : wall_history_) w.vec3(h.tangential_displacement);
  w.bytes(wall_touching_);
  w.f64(elastic_energy_);
  w.vec3(wall_load_.force);
  w.vec3(wall_load_.moment);
  write_dissipation(w, ledger_.particle_particle);
  write_dissipation(w, ledger_.particle_wall);
  w.f64(ledger_.wall_work);
  w.u64(steps_);
  w.u64(contact_count_);
  w.f64(max_overlap_ratio_);
  w.flag(dense_pairs_);
}

void ParticleBed::import_state(StateReader& r) {
  r.tag("particle bed");
  const std::size_t n = particles_.size();
  r.count(n, "particle bed (particles)");
  r.count(static_cast<std::uint64_t>(geometry_.face_count()), "particle bed (cavity faces)");
  pose_ = read_pose(r);
  Particles p;
  p.position = r.vec3s();
  p.velocity = r.vec3s();
  p.angular_velocity = r.vec3s();
  p.force = r.vec3s();
  p.torque = r.vec3s();
  p.radius = r.f64s();
  p.mass = r.f64s();
  p.inertia = r.f64s();
  for (std::size_t s : {p.velocity.size(), p.angular_velocity.size(), p.force.size(), p.torque.size(),
                        p.radius.size(), p.mass.size(), p.inertia.size(), p.position.size()})
    if (s != n) throw Error("state: particle bed arrays of unequal length");
  NeighbourList list;
  list.import_state(r);
  if (list.rows() != 0 && list.rows() != n) throw Error("state: neighbour list of another particle count");
  const bool forces_valid = r.flag();
  const std::size_t faces = static_cast<std::size_t>(geometry_.face_count());
  r.count(n * faces, "particle bed (wall histories)");
  std::vector<ContactHistory> wall_history(n * faces);
  for (ContactHistory& h : wall_history) h.tangential_displacement = r.vec3();
  std::vector<std::uint8_t> touching = r.bytes();
  if (touching.size() != n) throw Error("state: particle bed wall marks of another particle count");
  elastic_energy_ = r.f64();
  wall_load_.force = r.vec3();
  wall_load_.moment = r.vec3();
  ledger_.particle_particle = read_dissipation(r);
  ledger_.particle_wall = read_dissipation(r);
  ledger_.wall_work = r.f64();
  steps_ = r.u64();
  contact_count_ = static_cast<std::size_t>(r.u64());
  max_overlap_ratio_ = r.f64();
  dense_pairs_ = r.flag();
  particles_ = std::move(p);
  neighbours_ = std::move(list);
  forces_valid_ = forces_valid;
  wall_history_ = std::move(wall_history);
  wall_touching_ = std::move(touching);
  derive_particle_constants();
  near_wall_.assign(n, 1);  // rewritten by the next step's tests before it is read
  predicted_velocity_.resize(n);
  predicted_angular_velocity_.resize(n);
}

}  // namespace pdamp::dem

// The coupled system's state as bytes and back (coupled_system.hpp, export_state): plain state
// export for checkpoints, no file I/O. At the end of a step (t_n) the system is fully described
// by q_n, q'_n, q''_n, the particles' load Q_p of the step (the next step's first half kick),
// t_n, the structure's ledger, the dashpot forces and the beds. The scratch vectors of step()
// (q and q' at the start of the step, the sub-step interpolants, the load sum, the external load)
// are written before they are read in every step, so they are not part of the state.
#include "pdamp/coupling/coupled_system.hpp"

namespace pdamp::coupling {

namespace {

void write_vector(StateWriter& w, const Eigen::VectorXd& v) { w.f64s(v.data(), static_cast<std::size_t>(v.size())); }

void read_vector(StateReader& r, Eigen::VectorXd& v, const char* what) {
  r.f64s(v.data(), static_cast<std::size_t>(v.size()), what);
}

}  // namespace

void CoupledSystem::export_state(StateWriter& w) const {
  w.tag("coupled system");
  w.f64(time_);
  write_vector(w, q_);
  write_vector(w, qdot_);
  write_vector(w, qddot_);
  write_vector(w, particle_load_);
  w.f64(ledger_.input_work);
  w.f64(ledger_.base_work);
  w.f64(ledger_.damping);
  w.f64(ledger_.exchange_work);
  w.f64(ledger_.dashpot);
  w.u64(dashpot_force_.size());
  for (const Vec3& f : dashpot_force_) w.vec3(f);
  w.u64(beds_.size());
  for (const auto& b : beds_) b.export_state(w);
}

void CoupledSystem::import_state(StateReader& r) {
  r.tag("coupled system");
  time_ = r.f64();
  read_vector(r, q_, "modal displacements");
  read_vector(r, qdot_, "modal velocities");
  read_vector(r, qddot_, "modal accelerations");
  read_vector(r, particle_load_, "modal particle load");
  ledger_.input_work = r.f64();
  ledger_.base_work = r.f64();
  ledger_.damping = r.f64();
  ledger_.exchange_work = r.f64();
  ledger_.dashpot = r.f64();
  r.count(dashpot_force_.size(), "reference dashpots");
  for (Vec3& f : dashpot_force_) f = r.vec3();
  r.count(beds_.size(), "particle beds");
  for (auto& b : beds_) b.import_state(r);
}

}  // namespace pdamp::coupling

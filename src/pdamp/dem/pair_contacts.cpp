// Sphere-sphere contacts in batches: the law in SIMD lanes, then the scatter in gather order.
// Equations: pair_contacts.hpp and contact_law.hpp.
#include "pdamp/dem/pair_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "pdamp/dem/lane_sum.hpp"

namespace pdamp::dem {

template <bool kUniform>
void PairContactBatch::law_pass(const ContactPairParams& law, const UniformPairs& uniform, double dt) {
  const std::size_t n = size_;
  double* const base = storage_.data();
  const auto in = [base](Field f) -> const double* { return base + f * kCapacity; };
  const auto out = [base](Field f) -> double* { return base + f * kCapacity; };
  const double *__restrict dx = in(kDx), *__restrict dy = in(kDy), *__restrict dz = in(kDz);
  const double *__restrict ri = in(kRi), *__restrict rj = in(kRj), *__restrict mi = in(kMi), *__restrict mj = in(kMj);
  const double *__restrict vx = in(kVx), *__restrict vy = in(kVy), *__restrict vz = in(kVz);
  const double *__restrict wix = in(kWix), *__restrict wiy = in(kWiy), *__restrict wiz = in(kWiz);
  const double *__restrict wjx = in(kWjx), *__restrict wjy = in(kWjy), *__restrict wjz = in(kWjz);
  double *__restrict hx = out(kHx), *__restrict hy = out(kHy), *__restrict hz = out(kHz);
  double *__restrict fx = out(kFx), *__restrict fy = out(kFy), *__restrict fz = out(kFz);
  double *__restrict tix = out(kTix), *__restrict tiy = out(kTiy), *__restrict tiz = out(kTiz);
  double *__restrict tjx = out(kTjx), *__restrict tjy = out(kTjy), *__restrict tjz = out(kTjz);

  double *__restrict pn = out(kNormalPower), *__restrict pt = out(kTangentialPower), *__restrict pr = out(kRollingPower);
  double *__restrict ps = out(kSlip), *__restrict pe = out(kElastic), *__restrict po = out(kOverlapRatio);

  // Pass 2: the law, lane by lane (no sums across lanes: the ledger is summed in pass 3, in order).
  const ContactPairParams params = law;  // a copy: the stores below cannot change it
  const bool rolling = params.rolling_friction > 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    const Vec3 d{dx[c], dy[c], dz[c]};
    const double dist = std::sqrt(norm2(d));
    const Vec3 normal = d * (1.0 / dist);
    const double rad_i = kUniform ? uniform.smaller_radius : ri[c], rad_j = kUniform ? uniform.smaller_radius : rj[c];
    const double delta = rad_i + rad_j - dist;
    const double arm_i = rad_i - 0.5 * delta, arm_j = rad_j - 0.5 * delta;
    // kUniform: wi* holds w_i + w_j and wj* w_i - w_j (the latter only stored with rolling).
    const Vec3 w_a{wix[c], wiy[c], wiz[c]}, w_b{wjx[c], wjy[c], wjz[c]};
    const Vec3 spin_arm = kUniform ? w_a * arm_i : w_a * arm_i + w_b * arm_j;
    const Vec3 v_rel = Vec3{vx[c], vy[c], vz[c]} + cross(spin_arm, normal);
    const Vec3 w_rel = kUniform ? (rolling ? w_b : Vec3{}) : w_a - w_b;
    // Equal spheres share R* and m* (no divisions); else they are formed per pair.
    const double r_star = kUniform ? uniform.radius : ri[c] * rj[c] / (ri[c] + rj[c]);
    const double m_star = kUniform ? uniform.mass : mi[c] * mj[c] / (mi[c] + mj[c]);
    const ContactResponse r =
        hertz_mindlin(params, delta, normal, v_rel, w_rel, r_star, m_star, Vec3{hx[c], hy[c], hz[c]}, dt);
    const Vec3 ft = r.tangential_elastic + r.tangential_damping;
    const Vec3 f = ft - r.normal * normal;
    const Vec3 nxt = cross(normal, ft);
    const Vec3 t_i = nxt * arm_i + r.rolling_torque, t_j = nxt * arm_j - r.rolling_torque;
    fx[c] = f.x, fy[c] = f.y, fz[c] = f.z;
    tix[c] = t_i.x, tiy[c] = t_i.y, tiz[c] = t_i.z;
    tjx[c] = t_j.x, tjy[c] = t_j.y, tjz[c] = t_j.z;
    hx[c] = r.history.x, hy[c] = r.history.y, hz[c] = r.history.z;
    pn[c] = (r.normal - r.elastic_normal) * dot(v_rel, normal);
    pt[c] = -dot(r.tangential_damping, v_rel);
    pr[c] = -dot(r.rolling_torque, w_rel);
    ps[c] = r.slip_dissipation;
    pe[c] = r.elastic_energy;
    // Equal spheres: delta itself, divided by r once for the batch's largest (division by a
    // positive constant is monotonic, so the largest quotient is the quotient of the largest).
    po[c] = kUniform ? delta : delta / std::min(ri[c], rj[c]);
  }

}

void PairContactBatch::flush(const ContactPairParams& law, const UniformPairs* uniform, double dt, Vec3* force,
                             Vec3* torque, ContactHistory* histories, ContactSums& sums) {
  if (uniform != nullptr)
    law_pass<true>(law, *uniform, dt);
  else
    law_pass<false>(law, UniformPairs{}, dt);
  const std::size_t n = size_;
  const double* const base = storage_.data();
  const auto in = [base](Field f) { return base + f * kCapacity; };
  const double *__restrict hx = in(kHx), *__restrict hy = in(kHy), *__restrict hz = in(kHz);
  const double *__restrict fx = in(kFx), *__restrict fy = in(kFy), *__restrict fz = in(kFz);
  const double *__restrict tix = in(kTix), *__restrict tiy = in(kTiy), *__restrict tiz = in(kTiz);
  const double *__restrict tjx = in(kTjx), *__restrict tjy = in(kTjy), *__restrict tjz = in(kTjz);

  // Ledger sums (lane_sum.hpp: vectorised, the same bits for the same batch).
  constexpr int kSums = 5;
  constexpr Field kSummed[kSums] = {kNormalPower, kTangentialPower, kRollingPower, kSlip, kElastic};
  double total[kSums];
  for (int q = 0; q < kSums; ++q) total[q] = lane_sum(in(kSummed[q]), n);
  const double* __restrict ratio = in(kOverlapRatio);  // delta for equal spheres (law_pass)
  double largest = 0.0;
  for (std::size_t c = 0; c < n; ++c) largest = std::max(largest, ratio[c]);
  const double max_ratio = std::max(sums.max_overlap_ratio, uniform ? largest / uniform->smaller_radius : largest);

  // Pass 3: scatter, in gather order.
  for (std::size_t c = 0; c < n; ++c) {
    const std::uint32_t i = pair_i_[c], j = pair_j_[c];
    const Vec3 f{fx[c], fy[c], fz[c]};
    force[i] += f;
    force[j] -= f;
    torque[i] += Vec3{tix[c], tiy[c], tiz[c]};
    torque[j] += Vec3{tjx[c], tjy[c], tjz[c]};
    histories[slot_[c]].tangential_displacement = {hx[c], hy[c], hz[c]};
  }
  // Dissipated powers times dt, once per batch.
  sums.dissipation.normal_damping += total[0] * dt;
  sums.dissipation.tangential_damping += total[1] * dt;
  sums.dissipation.rolling += total[2] * dt;
  sums.dissipation.friction_slip += total[3];
  sums.elastic_energy += total[4];
  sums.max_overlap_ratio = max_ratio;
  sums.count += n;
  size_ = 0;
}

}  // namespace pdamp::dem

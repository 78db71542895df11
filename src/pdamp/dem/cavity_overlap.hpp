#pragma once
// Whether two cavities at rest share interior volume (two [[damper]] blocks in one place).
//
// The cavities are convex, so they intersect exactly when the origin lies in their Minkowski
// difference D = A - B = {a - b}; GJK (Gilbert, Johnson, Keerthi 1988) decides that from the
// support maps alone, s_D(d) = s_A(d) - s_B(-d), with
//   box      s(d) = c + R (sign(l_x) h_x, sign(l_y) h_y, sign(l_z) h_z),   l = R^T d
//   cylinder s(d) = c + R (R_c l_xy / |l_xy|, sign(l_z) L/2),
// c the centre, R the rest rotation (local axes as columns). A direction d with s_D(d) . d < 0
// separates the two (a certificate that they are disjoint); a simplex of support points that
// encloses the origin proves that they intersect. Cavities that only touch (a shared wall, as two
// bores side by side in one block) are not overlapping: both are shrunk by a relative 1e-9 first.
// Units: m.
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/bed_setup.hpp"

namespace pdamp::dem {

bool cavities_overlap(const DamperSetup& a, const DamperSetup& b);

// Throws InputError naming the later of the first two dampers whose cavities overlap ("file:line:
// damper[j].cavity.center: the cavity of damper[j] overlaps that of damper[i] ...").
void require_separate_cavities(const std::vector<DamperSetup>& setups, const std::vector<config::DamperConfig>& dampers);

}  // namespace pdamp::dem

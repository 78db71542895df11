#pragma once
// Placing a damper's cavity on a finite-element structure (fem/placement.hpp for the geometry):
// decides how it is mounted (cavity.mount; `auto`: bored when the centre lies in the material,
// on the surface otherwise), refuses a placement that does not hold with one InputError line
// saying by how much it misses, and for a bore takes its material's mass (and, with
// cavity.remove_stiffness, stiffness) out of the model. Run once per structure by
// build_coupled_structure, which both `pdamp check` and `pdamp run` go through.
//
// Surface mount, refused when (tol = cavity.mount_tolerance):
//   the footprint's overhang beyond the structure's edge > tol, or
//   the cavity enters the material by more than tol, or
//   its least gap to the outer surface under it > tol (it floats).
// Bore, refused when the thinnest wall left around it < cavity.wall_thickness.
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/dem/bed_setup.hpp"
#include "pdamp/fem/model.hpp"

namespace pdamp::coupling {

// Returns the lines `pdamp check` prints about the placement (mount, nearest-surface distance,
// wall left, material removed). A model without elements (sdof) is left as it is, with a note.
std::vector<std::string> place_cavity(fem::Model& model, const config::CavityConfig& cavity,
                                      const dem::DamperSetup& damper);

}  // namespace pdamp::coupling

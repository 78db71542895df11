#pragma once
// Nastran bulk data, last stage: the deck's records -> fem::Model in SI units.
//
// Nodes: GRIDs sorted by id get the internal numbers 0..n-1 (Model::node_labels holds the ids);
// positions from their CP frame (CORD2R/C/S, chained), scaled to metres.
// Displacement frames (GRID CD != 0): pdamp's DOFs are global, so a component named in a CD frame
// (SPC, SPC1, GRID PS, CELAS, RBE2 CM, RBE3 REFC/Ci) is mapped to the global component along the
// same axis. All three translations (123) or all three rotations (456) are the same set in any
// frame; a single component is accepted when its local axis is a global axis (either sign), and
// refused otherwise ("... is along (0.707, 0.707, 0), not a global axis"). A CBAR/CBEAM
// orientation vector given in GA's CD frame (OFFT G..) is rotated to basic. Element stiffness and
// mass do not depend on CD.
// Elements: CQUAD4 -> Model::shells, CTRIA3 -> Model::triangles (PSHELL: MID1 material, T or the
// element's equal corner thicknesses); CBAR/CBEAM -> Model::beams (PBAR/PBARL/PBEAM; Nastran's
// element y axis = the orientation vector's part normal to the axis, plane 1; I1 about the
// element z axis -> BeamSection::iz, I2 -> iy, K1/K2 -> shear factors along y/z, Timoshenko when
// given, Euler-Bernoulli when not); CROD/CONROD -> rods (BeamSection::rod); CELAS1/2 ->
// Model::dof_springs; CONM2 -> Model::point_masses (rigid offset, inertia tensor
// [I11 -I21 -I31; -I21 I22 -I32; -I31 -I32 I33] about the mass centre in CID axes, rotated to
// basic); RBE2 -> Model::rigid_links (one per distinct global component set of its dependent
// nodes); RBE3 -> Model::interpolation_links.
// Constraints: every SPC/SPC1 set id s is the node set "spc<s>" (SPCADD sets too, as unions). The
// DOFs fixed are those of the set the case control selects (SPC = s, which may be an SPCADD), or,
// in bulk data without case control, of every SPC/SPC1 set (a warning says so when there are
// several). GRID PS components are always fixed. SPC1 THRU ranges skip ids with no GRID (as
// Nastran does, with a warning). "all" holds every node.
// Checks: references to missing nodes, properties, materials and frames; zero-length and
// zero-area elements; materials without density; a CONM2 on a node that no element, spring or
// link holds (its mass would float free: an error); other such nodes are listed in a warning
// (orientation nodes G0 excepted) and take no part in the dynamics.
// Units (UnitScale): lengths, areas (L^2), second moments (L^4), E and G (stress), density, mass,
// inertia (mass L^2), spring rates (force/L for translations, force L for rotations).
#include "pdamp/fem/mesh/imported_mesh.hpp"
#include "pdamp/fem/mesh/nastran_deck.hpp"

namespace pdamp::fem::mesh::nastran {

ImportedMesh build_model(const Deck& deck, UnitSystem units);

}  // namespace pdamp::fem::mesh::nastran

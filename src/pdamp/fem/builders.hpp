#pragma once
// Model builders: a rectangular flat plate of MITC4 shells (or three-node shells), a straight
// beam, and a one-node SDOF.
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

enum class PlateEdge { XMin, XMax, YMin, YMax };

// Plate in the x-y plane: [x0, x0 + length] x [y0, y0 + width] at z = z0 (origin = (x0, y0, z0)),
// normal +z, nx x ny elements. Node sets: "x_min", "x_max", "y_min", "y_max" (edges), "all".
// Node (i, j) (i along x, j along y) has number j (nx + 1) + i.
struct PlateSpec {
  double length = 0.2;     // along x, m
  double width = 0.06;     // along y, m
  double thickness = 0.003;  // m
  int elements_x = 20;
  int elements_y = 6;
  Material material;
  Vector3 origin = Vector3::Zero();
  std::vector<PlateEdge> clamped;  // edges with all six DOFs fixed
  // Three-node shells (shell_tri3.hpp) on the same nodes: each grid cell split in two along the
  // diagonal that alternates from cell to cell, (i + j) even: (i, j)-(i+1, j+1), odd:
  // (i+1, j)-(i, j+1) (the "union jack" pattern). Unlike one diagonal direction throughout, the
  // pattern is mirror-symmetric about both centre lines, so symmetric and antisymmetric
  // (bending and torsion) modes stay uncoupled and no direction is stiffer than its mirror; it
  // keeps the node count, unlike the crossed pattern with a centre node per cell.
  bool triangles = false;
};
Model build_rectangular_plate(const PlateSpec& spec);

// Beam from `start` along `direction` (normalised here), n elements of equal length.
// Node sets: "start", "end", "all". `section.orientation` sets the local z axis.
struct BeamSpec {
  Vector3 start = Vector3::Zero();
  Vector3 direction = Vector3::UnitX();
  double length = 1.0;  // m
  int elements = 20;
  BeamSection section;  // section.material is set by the builder
  Material material;
  bool clamp_start = false;
  bool clamp_end = false;
};
Model build_straight_beam(const BeamSpec& spec);

// One node at `position` with mass m on its three translations and stiffness k to ground along
// the global axis `axis` (0 x, 1 y, 2 z); its other five DOFs are fixed: a single-DOF oscillator
// with omega_n = sqrt(k / m).
struct SdofSpec {
  double mass = 1.0;        // kg
  double stiffness = 1.0e4; // N/m
  int axis = 2;
  Vector3 position = Vector3::Zero();
};
Model build_sdof(const SdofSpec& spec);

}  // namespace pdamp::fem

#pragma once
// Element quality of a shell/beam mesh: per-element shape measures, a summary with the worst
// values and counts over the usual pre-processor thresholds, and the refusal of degenerate
// elements (which would give a singular or meaningless stiffness).
//
// Measures (x_i the nodes, edges e_i = x_{i+1} - x_i, cyclic; angles in degrees):
//   aspect ratio      max |e_i| / min |e_i|  (1 for a square or an equilateral triangle)
//   warp (quads)      the larger, over the two diagonals, of the angle between the normals of the
//                     two triangles the diagonal cuts the quad into (0 for a flat quad)
//   skew (quads)      90 - the acute angle between the two lines joining opposite mid-sides
//                     (0 for a rectangle, grows as the quad shears into a rhombus)
//   skew (triangles)  90 - the smallest, over the vertices, angle between the median from the
//                     vertex and the line joining the mid-points of the two sides at that vertex
//                     (0 for an equilateral triangle)
//   scaled Jacobian   (quads) min over the corners of (e_i x (-e_{i-1})) . n / (|e_i| |e_{i-1}|),
//                     n the unit mean normal (x2 - x0) x (x3 - x1) / |...|: the sine of the corner
//                     angle, signed; 1 for a rectangle, <= 0 for a non-convex or folded quad
//   minimum angle     (triangles) smallest interior angle
//   length            (beams)
// Degenerate, refused with one InputError line naming the element and its nodes (the labels of
// the file where Model::node_labels is set): a shell of zero area or with coincident nodes, a
// triangle with collinear nodes (sine of its smallest angle below 1e-8), a quad with a
// non-positive scaled Jacobian (a corner of 180 degrees or more: collinear or folded), a beam of
// zero length (below 1e-12 of the model's size).
// The warp itself is handled by the MITC4 warping correction (shell_mitc4.hpp); large warp
// (above ~10 degrees per element) makes the faceted geometry, not the element, the error.
#include <string>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct ElementQuality {
  enum class Type { Quad, Triangle, Beam } type = Type::Quad;
  int index = -1;               // into Model::shells, Model::triangles or Model::beams
  double aspect_ratio = 1.0;
  double warp_deg = 0.0;        // quads
  double skew_deg = 0.0;        // shells
  double scaled_jacobian = 1.0; // quads
  double min_angle_deg = 60.0;  // triangles
  double length = 0.0;          // beams, m; shells: the longest edge
  bool degenerate = false;
  std::string problem;          // why it is degenerate
};

// Counts over these are reported (defaults of common pre-processor checks).
struct QualityThresholds {
  double aspect_ratio = 5.0;
  double warp_deg = 7.0;
  double skew_deg = 30.0;
  double scaled_jacobian = 0.5;  // below
  double min_angle_deg = 20.0;   // below
};

struct QualityReport {
  QualityThresholds thresholds;
  std::vector<ElementQuality> elements;  // quads, then triangles, then beams
  int quads = 0, triangles = 0, beams = 0;
  // Worst values (and the element index in `elements` holding them; -1 if none of that type).
  double worst_aspect = 1.0, worst_warp = 0.0, worst_skew = 0.0, worst_jacobian = 1.0, worst_min_angle = 60.0;
  int at_aspect = -1, at_warp = -1, at_skew = -1, at_jacobian = -1, at_min_angle = -1;
  int over_aspect = 0, over_warp = 0, over_skew = 0, under_jacobian = 0, under_min_angle = 0, degenerate = 0;
};

ElementQuality assess_quad(const std::array<Vector3, 4>& x);
ElementQuality assess_triangle(const std::array<Vector3, 3>& x);

QualityReport assess_quality(const Model& model, const QualityThresholds& thresholds = {});

// A few lines for `pdamp check`: counts per type, the worst values with the element named, and
// the counts over the thresholds.
std::string describe(const Model& model, const QualityReport& report);

// "quadrilateral shell 12 (nodes 101, 102, 103, 104)" with the file's node labels when set.
std::string element_name(const Model& model, const ElementQuality& e);

// Throws InputError naming the first degenerate element (the check Model::validate() makes).
void refuse_degenerate_elements(const Model& model);

}  // namespace pdamp::fem

#pragma once
// Finding points on the structure: the nearest node, and the element point nearest to a given
// point with its interpolation weights, so that attachment and response points can be given by
// coordinates.
//
// Shell elements: the point is projected on the element's plane and the bilinear map is inverted
// (Newton); outside the element the natural coordinates are clamped to the boundary. Three-node
// shells: the closest point of the triangle (barycentric weights). Beam elements: projection on
// the segment. `distance` is |p - foot|, the gap from the point to the
// mid-surface (shell) or axis (beam). `thickness_allowance` is the half thickness of the shell, or
// the half depth of the beam section, at the foot: a point with distance <= allowance lies in the
// material. Brute force over the elements (O(elements) per query): meant for set-up, not for the
// time-step loop.
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::fem {

struct NearestNode {
  int node = -1;
  double distance = 0.0;  // m
};

struct Location {
  enum class Kind { Node, Shell, Triangle, Beam } kind = Kind::Node;
  int element = -1;  // index into Model::shells, Model::triangles or Model::beams; -1 for Kind::Node
  std::vector<int> nodes;       // nodes whose motion interpolates the foot point
  std::vector<double> weights;  // interpolation weights, summing to one
  Vector3 foot = Vector3::Zero();  // nearest point of the mid-surface / axis / node, m
  double distance = 0.0;           // |point - foot|, m
  double thickness_allowance = 0.0;  // m, see above
  NearestNode nearest;             // nearest node and its distance
  bool inside() const { return distance <= thickness_allowance * (1 + 1e-9) + 1e-12; }
};

NearestNode nearest_node(const Model& model, const Vector3& p);
// The nearest point of the structure (over all elements; the nearest node for a model without
// elements). Throws InputError for a model without nodes.
Location locate(const Model& model, const Vector3& p);
// Every node within `radius` of p (a node region for averaged attachment).
std::vector<int> nodes_within(const Model& model, const Vector3& p, double radius);
// The point of the triangle (a, b, c) nearest to p, as barycentric weights (w_a, w_b, w_c).
Vector3 triangle_nearest_weights(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& p);

}  // namespace pdamp::fem

#pragma once
// A finite-element mesh as a VTK XML unstructured grid (ASCII, ParaView's reader conventions):
// points = the nodes, cells = four-node shells (VTK_QUAD, 9), three-node shells (VTK_TRIANGLE, 5)
// and beams (VTK_LINE, 3), or one vertex (VTK_VERTEX, 1) per node for a model without elements;
// connectivity, offsets (the running end of each cell's node list) and types as Int64/UInt8
// arrays; any number of 3-component point-data vectors.
#include <string>
#include <vector>

#include "pdamp/fem/model.hpp"

namespace pdamp::io {

struct PointVectors {
  std::string name;
  std::vector<fem::Vector3> values;  // one per node
};

std::string mesh_vtu(const fem::Model& model, const std::vector<PointVectors>& point_data);

}  // namespace pdamp::io

#include "pdamp/io/mesh_vtu.hpp"

#include <fmt/format.h>

namespace pdamp::io {

std::string mesh_vtu(const fem::Model& model, const std::vector<PointVectors>& point_data) {
  std::vector<std::pair<std::vector<int>, int>> cells;  // nodes, VTK type
  for (const auto& e : model.shells) cells.push_back({{e.nodes.begin(), e.nodes.end()}, 9});
  for (const auto& e : model.triangles) cells.push_back({{e.nodes.begin(), e.nodes.end()}, 5});
  for (const auto& e : model.beams) cells.push_back({{e.nodes[0], e.nodes[1]}, 3});
  if (cells.empty())
    for (int n = 0; n < model.num_nodes(); ++n) cells.push_back({{n}, 1});
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <UnstructuredGrid>\n";
  out += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", model.num_nodes(), cells.size());
  out += "      <PointData>\n";
  for (const auto& v : point_data) {
    out += fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" format=\"ascii\">\n",
                       v.name);
    for (const auto& x : v.values) out += fmt::format("          {:.9g} {:.9g} {:.9g}\n", x.x(), x.y(), x.z());
    out += "        </DataArray>\n";
  }
  out += "      </PointData>\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& x : model.nodes) out += fmt::format("          {:.9g} {:.9g} {:.9g}\n", x.x(), x.y(), x.z());
  out += "        </DataArray>\n      </Points>\n      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells) out += fmt::format("          {}\n", fmt::join(c.first, " "));
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t off = 0;
  for (const auto& c : cells) out += fmt::format("          {}\n", off += c.first.size());
  out += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& c : cells) out += fmt::format("          {}\n", c.second);
  out += "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace pdamp::io

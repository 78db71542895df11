#include "pdamp/fem/mesh/gmsh_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <map>
#include <unordered_map>
#include <utility>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/msh_cursor.hpp"

namespace pdamp::fem::mesh {

namespace {

const char* dim_name(int dim) {
  switch (dim) {
    case 0: return "point";
    case 1: return "curve";
    case 2: return "surface";
    case 3: return "volume";
    default: return "entity";
  }
}

// Element types the reader knows by name (to refuse them clearly); 1, 2, 3 and 15 are read.
std::string element_type_name(long long type) {
  static const std::map<long long, const char*> names = {
      {1, "2-node line"},           {2, "3-node triangle"},       {3, "4-node quadrangle"},
      {4, "4-node tetrahedron"},    {5, "8-node hexahedron"},     {6, "6-node prism"},
      {7, "5-node pyramid"},        {8, "3-node second-order line"}, {9, "6-node second-order triangle"},
      {10, "9-node second-order quadrangle"}, {11, "10-node second-order tetrahedron"},
      {12, "27-node second-order hexahedron"}, {13, "18-node second-order prism"},
      {14, "14-node second-order pyramid"}, {15, "1-node point"}, {16, "8-node second-order quadrangle"},
      {17, "20-node second-order hexahedron"}, {18, "15-node second-order prism"},
      {19, "13-node second-order pyramid"}, {20, "9-node cubic triangle"}, {21, "10-node cubic triangle"},
      {26, "4-node cubic line"}};
  const auto it = names.find(type);
  return it == names.end() ? fmt::format("type {}", type) : fmt::format("type {} ({})", type, it->second);
}

int nodes_of_type(long long type) {
  switch (type) {
    case 1: return 2;
    case 2: return 3;
    case 3: return 4;
    case 15: return 1;
    default: return 0;
  }
}

using EntityKey = std::pair<int, int>;  // (dim, tag)

class Reader {
 public:
  Reader(std::string_view bytes, std::string name, UnitSystem units)
      : cur_(bytes, name), file_(std::move(name)), units_(units), scale_(unit_scale(units).length) {}

  GmshMesh read() {
    bool format_seen = false;
    while (!cur_.at_end()) {
      cur_.set_section("");
      const std::string_view head = cur_.token("a section header ($Name)");
      if (head.size() < 2 || head[0] != '$' || head.substr(0, 4) == "$End")
        cur_.fail(fmt::format("expected a section header ($Name), found '{}'", head.substr(0, 40)));
      const std::string name(head.substr(1));
      cur_.rest_of_line();
      cur_.set_section(name);
      if (name == "MeshFormat") {
        read_format();
        format_seen = true;
      } else if (!format_seen) {
        cur_.fail("the file must begin with $MeshFormat (is this a Gmsh .msh file?)");
      } else if (name == "PhysicalNames") {
        read_physical_names();
      } else if (name == "Entities") {
        read_entities();
      } else if (name == "PartitionedEntities") {
        cur_.fail("partitioned meshes are not read; save the mesh unpartitioned");
      } else if (name == "Nodes") {
        read_nodes();
      } else if (name == "Elements") {
        read_elements();
      } else {
        if (!cur_.skip_past("$End" + name)) cur_.fail(fmt::format("section ${} has no $End{}", name, name));
        out_.mesh.report.ignored_counts["$" + name] += 1;
        continue;
      }
      const std::string_view end = cur_.token(fmt::format("$End{}", name));
      if (end != "$End" + name)
        cur_.fail(fmt::format("expected $End{}, found '{}' (a count in the section does not match its data)", name,
                              end.substr(0, 40)));
    }
    if (!format_seen) cur_.fail("the file is empty (no $MeshFormat)");
    if (!nodes_seen_) cur_.fail("the file has no $Nodes section");
    if (!elements_seen_) cur_.fail("the file has no $Elements section");
    finish();
    return std::move(out_);
  }

 private:
  void read_format() {
    const std::string_view version = cur_.token("the format version");
    if (version != "4.1")
      cur_.fail(fmt::format("format version {} is not read; only 4.1 (write it with gmsh -format msh41)", version));
    const long long type = cur_.integer("the file type");
    const long long data_size = cur_.integer("the data size");
    if (type != 0 && type != 1) cur_.fail(fmt::format("file type must be 0 (ASCII) or 1 (binary), found {}", type));
    if (type == 1) {
      if (data_size != 4 && data_size != 8) cur_.fail(fmt::format("data size must be 4 or 8, found {}", data_size));
      cur_.rest_of_line();
      size_bytes_ = static_cast<int>(data_size);
      cur_.set_binary(true, size_bytes_);
      const std::int32_t one = cur_.binary_int("the endianness probe (the integer 1)");
      if (one != 1)
        cur_.fail(fmt::format("the endianness probe reads {} instead of 1: big-endian files are not read", one));
      out_.mesh.report.card_counts["binary"] = 1;
    }
  }

  // $PhysicalNames is ASCII in binary files too.
  void read_physical_names() {
    const bool binary = cur_.binary();
    cur_.set_binary(false, 8);
    const std::uint64_t n = cur_.size("the number of physical names");
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto dim = static_cast<int>(cur_.integer("a physical group's dimension"));
      const auto tag = static_cast<int>(cur_.integer("a physical group's tag"));
      if (dim < 0 || dim > 3) cur_.fail(fmt::format("physical group dimension must be 0 to 3, found {}", dim));
      std::string name = cur_.quoted("the physical group's name");
      if (name.empty()) cur_.fail(fmt::format("physical group {} of dimension {} has an empty name", tag, dim));
      physical_names_[{dim, tag}] = std::move(name);
    }
    cur_.set_binary(binary, size_bytes_);
  }

  void read_entities() {
    std::uint64_t counts[4];
    const char* what[4] = {"the number of points", "the number of curves", "the number of surfaces",
                           "the number of volumes"};
    for (int d = 0; d < 4; ++d) counts[d] = cur_.size(what[d]);
    for (int d = 0; d < 4; ++d) {
      for (std::uint64_t i = 0; i < counts[d]; ++i) {
        const auto tag = static_cast<int>(cur_.integer(fmt::format("a {} tag", dim_name(d))));
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k) cur_.real(fmt::format("the bounds of {} {}", dim_name(d), tag));
        const std::uint64_t np = cur_.size(fmt::format("the number of physical tags of {} {}", dim_name(d), tag));
        std::vector<int> tags;
        for (std::uint64_t k = 0; k < np; ++k)
          tags.push_back(static_cast<int>(cur_.integer(fmt::format("a physical tag of {} {}", dim_name(d), tag))));
        if (d > 0) {
          const std::uint64_t nb = cur_.size(fmt::format("the number of bounding entities of {} {}", dim_name(d), tag));
          for (std::uint64_t k = 0; k < nb; ++k) cur_.integer(fmt::format("a bounding entity of {} {}", dim_name(d), tag));
        }
        if (!entities_.emplace(EntityKey{d, tag}, std::move(tags)).second)
          cur_.fail(fmt::format("{} {} is defined twice", dim_name(d), tag));
      }
    }
  }

  void read_nodes() {
    if (nodes_seen_) cur_.fail("a second $Nodes section");
    nodes_seen_ = true;
    const std::uint64_t blocks = cur_.size("the number of node blocks");
    const std::uint64_t total = cur_.size("the number of nodes");
    cur_.size("the smallest node tag");
    cur_.size("the largest node tag");
    Model& m = out_.mesh.model;
    std::vector<std::uint64_t> tags;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const auto dim = static_cast<int>(cur_.integer("a node block's entity dimension"));
      cur_.integer("a node block's entity tag");
      const long long parametric = cur_.integer("a node block's parametric flag");
      const std::uint64_t n = cur_.size("the number of nodes in a block");
      if (dim < 0 || dim > 3) cur_.fail(fmt::format("entity dimension must be 0 to 3, found {}", dim));
      if (parametric != 0 && parametric != 1) cur_.fail(fmt::format("parametric flag must be 0 or 1, found {}", parametric));
      tags.clear();
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::uint64_t t = cur_.size("a node tag");
        if (!node_index_.emplace(t, static_cast<int>(tags.size() + m.nodes.size())).second)
          cur_.fail(fmt::format("node tag {} appears twice", t));
        tags.push_back(t);
      }
      const int extra = parametric ? dim : 0;
      for (std::uint64_t t : tags) {
        Vector3 x;
        for (int k = 0; k < 3; ++k) x[k] = scale_ * cur_.real({"a coordinate of node {}", static_cast<long long>(t)});
        for (int k = 0; k < extra; ++k) cur_.real({"a parametric coordinate of node {}", static_cast<long long>(t)});
        m.nodes.push_back(x);
        m.node_labels.push_back(static_cast<long long>(t));
      }
    }
    if (m.nodes.size() != total)
      cur_.fail(fmt::format("the header announces {} nodes, the blocks hold {}", total, m.nodes.size()));
    m.fixed.assign(static_cast<std::size_t>(m.num_dofs()), false);
    used_.assign(m.nodes.size(), false);
  }

  // The placeholder section of a surface (shells) or curve (beams), made on its first element.
  int section_of(int dim, int tag) {
    auto& index = dim == 2 ? shell_section_index_ : beam_section_index_;
    const auto it = index.find(tag);
    if (it != index.end()) return it->second;
    GmshEntity e{dim, tag, group_names(dim, tag)};
    Model& m = out_.mesh.model;
    int s;
    if (dim == 2) {
      s = static_cast<int>(m.shell_sections.size());
      m.shell_sections.push_back(ShellSection{0.0, -1});
      out_.shell_entities.push_back(std::move(e));
    } else {
      s = static_cast<int>(m.beam_sections.size());
      BeamSection b;
      b.material = -1;
      m.beam_sections.push_back(b);
      out_.beam_entities.push_back(std::move(e));
    }
    index.emplace(tag, s);
    return s;
  }

  std::string group_name(int dim, int physical) const {
    const auto it = physical_names_.find({dim, physical});
    return it != physical_names_.end() ? it->second : fmt::format("physical{}d{}", dim, physical);
  }

  std::vector<std::string> group_names(int dim, int tag) const {
    std::vector<std::string> names;
    const auto it = entities_.find({dim, tag});
    if (it != entities_.end())
      for (int p : it->second) names.push_back(group_name(dim, p));
    return names;
  }

  void read_elements() {
    if (!nodes_seen_) cur_.fail("$Elements comes before $Nodes");
    if (elements_seen_) cur_.fail("a second $Elements section");
    elements_seen_ = true;
    const std::uint64_t blocks = cur_.size("the number of element blocks");
    const std::uint64_t total = cur_.size("the number of elements");
    cur_.size("the smallest element tag");
    cur_.size("the largest element tag");
    Model& m = out_.mesh.model;
    std::uint64_t read = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const auto dim = static_cast<int>(cur_.integer("an element block's entity dimension"));
      const auto tag = static_cast<int>(cur_.integer("an element block's entity tag"));
      const long long type = cur_.integer("an element block's element type");
      const std::uint64_t n = cur_.size("the number of elements in a block");
      const int nn = nodes_of_type(type);
      if (nn == 0) {
        const bool solid = type == 4 || type == 5 || type == 6 || type == 7 || type == 11 || type == 12 ||
                           type == 13 || type == 14 || type == 17 || type == 18 || type == 19;
        cur_.fail(fmt::format("element {} is not supported: {}", element_type_name(type),
                              solid ? "solid elements are not read; mesh the surfaces (gmsh -2) for shells"
                                    : "only first-order points, lines, triangles and quadrangles are read "
                                      "(Mesh.ElementOrder = 1)"));
      }
      const int expected_dim = type == 15 ? 0 : type == 1 ? 1 : 2;
      if (dim != expected_dim)
        cur_.fail(fmt::format("a block of {} elements lies on a {}-dimensional entity", element_type_name(type), dim));
      if (!entities_.empty() && !entities_.count({dim, tag}))
        cur_.fail(fmt::format("element block on {} {}, which $Entities does not define", dim_name(dim), tag));
      const std::vector<std::string> groups = group_names(dim, tag);
      std::vector<std::vector<int>*> sets;
      for (const std::string& g : groups) sets.push_back(&sets_[g]);
      const int section = type == 15 ? -1 : section_of(dim, tag);
      const char* count_key = type == 1 ? "line (2-node)" : type == 2 ? "triangle (3-node)" : type == 3 ? "quadrangle (4-node)" : "point";
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::uint64_t etag = cur_.size("an element tag");
        std::array<int, 4> nodes{};
        for (int k = 0; k < nn; ++k) {
          const std::uint64_t t = cur_.size({"a node of element {}", static_cast<long long>(etag)});
          const auto it = node_index_.find(t);
          if (it == node_index_.end())
            cur_.fail(fmt::format("element {} refers to node {}, which $Nodes does not define", etag, t));
          for (int j = 0; j < k; ++j)
            if (nodes[static_cast<std::size_t>(j)] == it->second)
              cur_.fail(fmt::format("element {} uses node {} twice (a degenerate element)", etag, t));
          nodes[static_cast<std::size_t>(k)] = it->second;
          used_[static_cast<std::size_t>(it->second)] = true;
          for (auto* s : sets) s->push_back(it->second);
        }
        if (type == 1) m.beams.push_back(BeamElement{{nodes[0], nodes[1]}, section});
        if (type == 2) m.triangles.push_back(TriShellElement{{nodes[0], nodes[1], nodes[2]}, section});
        if (type == 3) m.shells.push_back(ShellElement{nodes, section});
      }
      out_.mesh.report.card_counts[count_key] += static_cast<int>(std::min<std::uint64_t>(n, 1u << 30));
      read += n;
    }
    if (read != total) cur_.fail(fmt::format("the header announces {} elements, the blocks hold {}", total, read));
  }

  void finish() {
    Model& m = out_.mesh.model;
    for (auto& [name, nodes] : sets_) {
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      m.node_sets[name] = std::move(nodes);
    }
    if (!m.node_sets.count("all")) {
      std::vector<int> all(m.nodes.size());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
      m.node_sets["all"] = std::move(all);
    }
    ImportReport& r = out_.mesh.report;
    r.file = file_;
    r.format = MeshFormat::Gmsh;
    r.units = units_;
    const auto unused = std::count(used_.begin(), used_.end(), false);
    if (unused > 0)
      r.warnings.push_back(fmt::format("{}: {} of {} nodes belong to no element", file_, unused, m.nodes.size()));
    for (const auto& [section, count] : r.ignored_counts)
      r.warnings.push_back(fmt::format("{}: section {} skipped ({} time(s))", file_, section, count));
  }

  MshCursor cur_;
  std::string file_;
  UnitSystem units_;
  double scale_;
  int size_bytes_ = 8;
  bool nodes_seen_ = false, elements_seen_ = false;
  std::map<EntityKey, std::string> physical_names_;
  std::map<EntityKey, std::vector<int>> entities_;
  std::unordered_map<std::uint64_t, int> node_index_;
  std::map<int, int> shell_section_index_, beam_section_index_;
  std::map<std::string, std::vector<int>> sets_;
  std::vector<bool> used_;
  GmshMesh out_;
};

}  // namespace

std::string GmshEntity::describe() const {
  if (groups.empty()) return fmt::format("{} {} (in no physical group)", dim_name(dim), tag);
  return fmt::format("{} {} (physical group{} {})", dim_name(dim), tag, groups.size() > 1 ? "s" : "",
                     fmt::join(groups, ", "));
}

GmshMesh read_gmsh_buffer(std::string_view bytes, const std::string& name, UnitSystem units) {
  return Reader(bytes, name, units).read();
}

GmshMesh read_gmsh_file(const std::string& path, UnitSystem units) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the Gmsh mesh file", path));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_gmsh_buffer(bytes, path, units);
}

}  // namespace pdamp::fem::mesh

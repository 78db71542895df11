#include "ccx_deck.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace pdamp::testing {

std::string ccx_frequency_deck(const fem::Model& m, int modes) {
  std::vector<int> id(m.nodes.size(), 0);  // ccx node number, 0 = not written
  const auto use = [&](int n) { id[static_cast<std::size_t>(n)] = 1; };
  for (const auto& e : m.shells)
    for (int n : e.nodes) use(n);
  for (const auto& e : m.triangles)
    for (int n : e.nodes) use(n);
  for (const auto& e : m.beams)
    for (int n : e.nodes) use(n);
  int next = 1;
  for (auto& i : id)
    if (i) i = next++;
  const auto nid = [&](int n) { return id[static_cast<std::size_t>(n)]; };

  // ccx reads at most 20 characters per field: 14 significant digits (1e-14 relative) fit.
  std::string d = "** pdamp model written for a CalculiX natural-frequency comparison\n*NODE, NSET=NALL\n";
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (id[n]) d += fmt::format("{}, {:.14g}, {:.14g}, {:.14g}\n", id[n], m.nodes[n].x(), m.nodes[n].y(), m.nodes[n].z());
  int element = 1;
  for (std::size_t s = 0; s < m.shell_sections.size(); ++s) {
    std::string quads, tris;
    for (const auto& e : m.shells)
      if (e.section == static_cast<int>(s))
        quads += fmt::format("{}, {}, {}, {}, {}\n", element++, nid(e.nodes[0]), nid(e.nodes[1]), nid(e.nodes[2]), nid(e.nodes[3]));
    for (const auto& e : m.triangles)
      if (e.section == static_cast<int>(s))
        tris += fmt::format("{}, {}, {}, {}\n", element++, nid(e.nodes[0]), nid(e.nodes[1]), nid(e.nodes[2]));
    if (!quads.empty()) d += fmt::format("*ELEMENT, TYPE=S4, ELSET=SHELL{}\n{}", s, quads);
    if (!tris.empty()) d += fmt::format("*ELEMENT, TYPE=S3, ELSET=SHELL{}\n{}", s, tris);
    if (!quads.empty() || !tris.empty())
      d += fmt::format("*SHELL SECTION, ELSET=SHELL{}, MATERIAL=MAT{}\n{:.14g}\n", s, m.shell_sections[s].material,
                       m.shell_sections[s].thickness);
  }
  for (std::size_t s = 0; s < m.beam_sections.size(); ++s) {
    std::string lines;
    for (const auto& e : m.beams)
      if (e.section == static_cast<int>(s)) lines += fmt::format("{}, {}, {}\n", element++, nid(e.nodes[0]), nid(e.nodes[1]));
    if (lines.empty()) continue;
    const fem::BeamSection& b = m.beam_sections[s];
    const double width = std::sqrt(12 * b.iz / b.area), height = std::sqrt(12 * b.iy / b.area);
    // ccx RECT: first dimension along local 1, the direction given on the next line's normal.
    d += fmt::format("*ELEMENT, TYPE=B31, ELSET=BEAM{}\n{}", s, lines);
    d += fmt::format("*BEAM SECTION, ELSET=BEAM{}, MATERIAL=MAT{}, SECTION=RECT\n{:.14g}, {:.14g}\n{:.14g}, {:.14g}, {:.14g}\n",
                     s, b.material, height, width, b.orientation.x(), b.orientation.y(), b.orientation.z());
  }
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    d += fmt::format("*MATERIAL, NAME=MAT{}\n*ELASTIC\n{:.14g}, {:.14g}\n*DENSITY\n{:.14g}\n", i,
                     m.materials[i].youngs_modulus, m.materials[i].poisson_ratio, m.materials[i].density);
  std::string boundary;
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    for (int c = 0; c < fem::kDofPerNode; ++c)
      if (id[n] && m.fixed[fem::kDofPerNode * n + static_cast<std::size_t>(c)])
        boundary += fmt::format("{}, {}, {}\n", id[n], c + 1, c + 1);
  if (!boundary.empty()) d += "*BOUNDARY\n" + boundary;
  d += fmt::format("*STEP\n*FREQUENCY\n{}\n*END STEP\n", modes);
  return d;
}

std::vector<double> parse_ccx_frequencies(const std::string& dat) {
  std::vector<double> f;
  const auto at = dat.find("E I G E N V A L U E   O U T P U T");
  if (at == std::string::npos) return f;
  std::istringstream in(dat.substr(at));
  std::string line;
  bool started = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int mode = 0;
    double eigen = 0, omega = 0, hz = 0;
    if (ls >> mode >> eigen >> omega >> hz) {
      f.push_back(hz);
      started = true;
    } else if (started) {
      break;
    }
  }
  return f;
}

std::optional<std::vector<double>> run_ccx_frequencies(const fem::Model& model, int modes,
                                                       const std::filesystem::path& work) {
  if (std::system("command -v ccx > /dev/null 2>&1") != 0) return std::nullopt;
  std::filesystem::create_directories(work);
  std::ofstream(work / "model.inp") << ccx_frequency_deck(model, modes);
  const std::string cmd = fmt::format("cd '{}' && OMP_NUM_THREADS=1 ccx -i model > ccx.log 2>&1", work.string());
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ccx failed; see " + (work / "ccx.log").string());
  std::ifstream dat(work / "model.dat");
  const std::string text((std::istreambuf_iterator<char>(dat)), std::istreambuf_iterator<char>());
  std::vector<double> f = parse_ccx_frequencies(text);
  if (static_cast<int>(f.size()) < modes)
    throw std::runtime_error(fmt::format("ccx gave {} frequencies, {} asked; see {}", f.size(), modes, work.string()));
  return f;
}

}  // namespace pdamp::testing

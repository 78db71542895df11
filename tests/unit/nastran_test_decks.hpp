#pragma once
// Test helpers for the Nastran reader: one list of cards written as small-field, large-field or
// free-field bulk data (or each card in the next format in turn), and an exact comparison of two
// models.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pdamp/core/error.hpp"
#include "pdamp/fem/mesh/nastran_reader.hpp"

namespace pdamp::test {

enum class DeckFormat { Small, Large, Free, Mixed };

struct TestCard {
  std::string name;
  std::vector<std::string> fields;  // data fields, 8 per row
};

inline std::string pad(std::string s, std::size_t width) {
  s.resize(std::max(s.size(), width), ' ');
  return s;
}

inline std::string write_card(const TestCard& c, DeckFormat f, int serial) {
  std::string out;
  const std::size_t rows = std::max<std::size_t>(1, (c.fields.size() + 7) / 8);
  const auto field = [&](std::size_t k) { return k < c.fields.size() ? c.fields[k] : std::string(); };
  if (f == DeckFormat::Small) {
    for (std::size_t r = 0; r < rows; ++r) {
      // Explicit marks on odd cards, implicit (blank field 1) continuations on even ones.
      // (A wholly blank row is written with a mark, since a blank line is no line at all.)
      bool empty_row = true;
      for (std::size_t i = 0; i < 8; ++i) empty_row = empty_row && field(8 * r + i).empty();
      const bool marks = serial % 2 == 1;
      std::string line = pad(r == 0 ? c.name : (marks || empty_row ? "+C" + std::to_string(r) : ""), 8);
      for (std::size_t i = 0; i < 8; ++i) line += pad(field(8 * r + i), 8);
      if (marks && r + 1 < rows) line += "+C" + std::to_string(r + 1);
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
    }
  } else if (f == DeckFormat::Large) {
    for (std::size_t r = 0; r < rows; ++r)
      for (int half = 0; half < 2; ++half) {
        std::string line = pad(r == 0 && half == 0 ? c.name + "*" : "*", 8);
        for (std::size_t i = 0; i < 4; ++i) line += pad(field(8 * r + 4 * static_cast<std::size_t>(half) + i), 16);
        const bool more = half == 0 || r + 1 < rows;
        if (more) line += "*";
        out += line + "\n";
      }
  } else {
    for (std::size_t r = 0; r < rows; ++r) {
      std::string line = r == 0 ? c.name : (serial % 2 == 1 ? "+" : "");
      for (std::size_t i = 0; i < 8 && 8 * r + i < c.fields.size(); ++i) line += "," + field(8 * r + i);
      out += line + "\n";
    }
  }
  return out;
}

inline std::string write_deck(const std::vector<TestCard>& cards, DeckFormat f, const std::string& head = "") {
  std::string out = head;
  int serial = 0;
  for (const TestCard& c : cards) {
    DeckFormat g = f;
    if (f == DeckFormat::Mixed) g = static_cast<DeckFormat>(serial % 3);
    out += write_card(c, g, serial++);
  }
  return out + "ENDDATA\n";
}

inline pdamp::fem::mesh::ImportedMesh read_text(const std::string& text, pdamp::fem::mesh::UnitSystem u =
                                                                              pdamp::fem::mesh::UnitSystem::SI) {
  return pdamp::fem::mesh::read_nastran_text(text, "deck.bdf", u);
}

// The InputError message of reading `text`, or "" when it reads.
inline std::string read_error(const std::string& text) {
  try {
    read_text(text);
  } catch (const pdamp::InputError& e) {
    return e.what();
  }
  return "";
}

inline void expect_same_model(const pdamp::fem::Model& a, const pdamp::fem::Model& b) {
  using namespace pdamp::fem;
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.node_labels, b.node_labels);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(a.materials[i].youngs_modulus, b.materials[i].youngs_modulus);
    EXPECT_EQ(a.materials[i].poisson_ratio, b.materials[i].poisson_ratio);
    EXPECT_EQ(a.materials[i].density, b.materials[i].density);
  }
  ASSERT_EQ(a.shell_sections.size(), b.shell_sections.size());
  for (std::size_t i = 0; i < a.shell_sections.size(); ++i) {
    EXPECT_EQ(a.shell_sections[i].thickness, b.shell_sections[i].thickness);
    EXPECT_EQ(a.shell_sections[i].material, b.shell_sections[i].material);
  }
  ASSERT_EQ(a.beam_sections.size(), b.beam_sections.size());
  for (std::size_t i = 0; i < a.beam_sections.size(); ++i) {
    const BeamSection &x = a.beam_sections[i], &y = b.beam_sections[i];
    EXPECT_EQ(x.area, y.area);
    EXPECT_EQ(x.iy, y.iy);
    EXPECT_EQ(x.iz, y.iz);
    EXPECT_EQ(x.torsion, y.torsion);
    EXPECT_EQ(x.shear_factor_y, y.shear_factor_y);
    EXPECT_EQ(x.shear_factor_z, y.shear_factor_z);
    EXPECT_EQ(x.orientation, y.orientation);
    EXPECT_EQ(x.theory, y.theory);
    EXPECT_EQ(x.rod, y.rod);
    EXPECT_EQ(x.material, y.material);
  }
  ASSERT_EQ(a.shells.size(), b.shells.size());
  for (std::size_t i = 0; i < a.shells.size(); ++i) {
    EXPECT_EQ(a.shells[i].nodes, b.shells[i].nodes);
    EXPECT_EQ(a.shells[i].section, b.shells[i].section);
  }
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    EXPECT_EQ(a.triangles[i].nodes, b.triangles[i].nodes);
    EXPECT_EQ(a.triangles[i].section, b.triangles[i].section);
  }
  ASSERT_EQ(a.beams.size(), b.beams.size());
  for (std::size_t i = 0; i < a.beams.size(); ++i) {
    EXPECT_EQ(a.beams[i].nodes, b.beams[i].nodes);
    EXPECT_EQ(a.beams[i].section, b.beams[i].section);
  }
  EXPECT_EQ(a.node_sets, b.node_sets);
  EXPECT_EQ(a.fixed, b.fixed);
  ASSERT_EQ(a.dof_springs.size(), b.dof_springs.size());
  for (std::size_t i = 0; i < a.dof_springs.size(); ++i) {
    EXPECT_EQ(a.dof_springs[i].dof_a, b.dof_springs[i].dof_a);
    EXPECT_EQ(a.dof_springs[i].dof_b, b.dof_springs[i].dof_b);
    EXPECT_EQ(a.dof_springs[i].stiffness, b.dof_springs[i].stiffness);
  }
  ASSERT_EQ(a.rigid_links.size(), b.rigid_links.size());
  for (std::size_t i = 0; i < a.rigid_links.size(); ++i) {
    EXPECT_EQ(a.rigid_links[i].independent, b.rigid_links[i].independent);
    EXPECT_EQ(a.rigid_links[i].dependent, b.rigid_links[i].dependent);
    EXPECT_EQ(a.rigid_links[i].components, b.rigid_links[i].components);
  }
  ASSERT_EQ(a.interpolation_links.size(), b.interpolation_links.size());
  for (std::size_t i = 0; i < a.interpolation_links.size(); ++i) {
    const InterpolationLink &x = a.interpolation_links[i], &y = b.interpolation_links[i];
    EXPECT_EQ(x.reference, y.reference);
    EXPECT_EQ(x.reference_components, y.reference_components);
    EXPECT_EQ(x.nodes, y.nodes);
    EXPECT_EQ(x.weights, y.weights);
    EXPECT_EQ(x.node_components, y.node_components);
  }
  ASSERT_EQ(a.point_masses.size(), b.point_masses.size());
  for (std::size_t i = 0; i < a.point_masses.size(); ++i) {
    EXPECT_EQ(a.point_masses[i].nodes, b.point_masses[i].nodes);
    EXPECT_EQ(a.point_masses[i].transform, b.point_masses[i].transform);
    EXPECT_EQ(a.point_masses[i].inertia, b.point_masses[i].inertia);
    EXPECT_EQ(a.point_masses[i].position, b.point_masses[i].position);
  }
}

}  // namespace pdamp::test

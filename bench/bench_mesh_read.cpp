// Reading a large Nastran deck.
//   BM_ReadNastranFile:  read_nastran_file on a 400 x 250 CQUAD4 plate (100 000 elements,
//                        100 651 GRIDs, small-field format, 14 MB) written to the temporary
//                        directory once, outside the timed loop: file read, card splitting,
//                        records, model (sorting, id maps, sections, checks, validate).
//   BM_ReadNastranText:  the same deck already in memory (read_nastran_text).
// items/s = elements read per second. Peak memory: run the file benchmark alone under
// /usr/bin/time -v (bench/README.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pdamp/fem/mesh/nastran_reader.hpp"

namespace {

constexpr int kNx = 400, kNy = 250;  // 100 000 elements

std::string field(const std::string& s) { return s + std::string(8 - s.size(), ' '); }

// The deck, written line by line (small field, mm-t-s, as a pre-processor writes it).
const std::string& deck_path() {
  static const std::string path = [] {
    const auto p = std::filesystem::temp_directory_path() / "pdamp_bench_plate_100k.bdf";
    std::ofstream out(p);
    out << "$ 400 x 250 CQUAD4 plate, 2000 x 1250 x 3 mm, clamped at x = 0\nBEGIN BULK\n";
    out << "MAT1    1       210000.         0.3     7.85-9\nPSHELL  1       1       3.      1               1\n";
    char buf[16];
    for (int j = 0; j <= kNy; ++j)
      for (int i = 0; i <= kNx; ++i) {
        std::snprintf(buf, sizeof buf, "%d.", 5 * i);
        const std::string x = buf;
        std::snprintf(buf, sizeof buf, "%d.", 5 * j);
        out << "GRID    " << field(std::to_string(j * (kNx + 1) + i + 1)) << "        " << field(x) << field(buf) << "0.\n";
      }
    const auto id = [](int i, int j) { return std::to_string(j * (kNx + 1) + i + 1); };
    int eid = 1;
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i)
        out << "CQUAD4  " << field(std::to_string(eid++)) << "1       " << field(id(i, j)) << field(id(i + 1, j))
            << field(id(i + 1, j + 1)) << id(i, j + 1) << "\n";
    // The clamped edge x = 0: GRIDs j (kNx + 1) + 1, six on the first line, eight per continuation.
    out << "SPC1    1       123456  ";
    for (int j = 0, on_line = 2; j <= kNy; ++j, ++on_line) {
      if (on_line == 8) {
        out << "\n        ";
        on_line = 0;
      }
      out << field(id(0, j));
    }
    out << "\nENDDATA\n";
    return p.string();
  }();
  return path;
}

void BM_ReadNastranFile(benchmark::State& state) {
  const std::string& path = deck_path();
  for (auto _ : state) {
    auto m = pdamp::fem::mesh::read_nastran_file(path, pdamp::fem::mesh::UnitSystem::MmTonneSecond);
    benchmark::DoNotOptimize(m.model.nodes.data());
  }
  state.SetItemsProcessed(state.iterations() * kNx * kNy);
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_ReadNastranFile)->Unit(benchmark::kMillisecond);

void BM_ReadNastranText(benchmark::State& state) {
  std::ifstream in(deck_path());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (auto _ : state) {
    auto m = pdamp::fem::mesh::read_nastran_text(text, "plate.bdf", pdamp::fem::mesh::UnitSystem::MmTonneSecond);
    benchmark::DoNotOptimize(m.model.nodes.data());
  }
  state.SetItemsProcessed(state.iterations() * kNx * kNy);
}
BENCHMARK(BM_ReadNastranText)->Unit(benchmark::kMillisecond);

}  // namespace

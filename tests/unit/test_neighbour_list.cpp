// The Verlet list finds exactly the pairs within cut-off, and keeps contact history across rebuilds.
#include <gtest/gtest.h>

#include <set>

#include "pdamp/core/rng.hpp"
#include "pdamp/dem/neighbour_list.hpp"

namespace pdamp::dem {
namespace {

std::set<std::pair<std::uint32_t, std::uint32_t>> listed(const NeighbourList& nl) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> s;
  for (std::size_t i = 0; i < nl.rows(); ++i)
    for (std::uint32_t k = nl.row_begin(i); k < nl.row_begin(i + 1); ++k) s.insert({static_cast<std::uint32_t>(i), nl.neighbours()[k]});
  return s;
}

TEST(NeighbourList, MatchesBruteForce) {
  Rng rng(9);
  std::vector<Vec3> x(800);
  std::vector<double> r(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = {rng.uniform(0, 0.03), rng.uniform(0, 0.02), rng.uniform(0, 0.01)};
    r[i] = rng.uniform(0.0005, 0.0012);
  }
  NeighbourList nl(0.0002);
  nl.rebuild(x, r);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double cut = r[i] + r[j] + 0.0002;
      if (norm2(x[j] - x[i]) < cut * cut) expected.insert({i, j});
    }
  EXPECT_EQ(listed(nl), expected);
  EXPECT_GT(expected.size(), 500u);
}

TEST(NeighbourList, RebuildsOnlyPastHalfSkinAndKeepsHistory) {
  std::vector<Vec3> x = {{0, 0, 0}, {0.0019, 0, 0}, {0.01, 0, 0}};
  std::vector<double> r = {0.001, 0.001, 0.001};
  NeighbourList nl(0.0004);
  EXPECT_TRUE(nl.update(x, r));
  ASSERT_EQ(nl.pair_count(), 1u);
  nl.histories()[0].tangential_displacement = {0, 1e-7, 0};
  nl.history_marks()[0] = 1;  // the mark travels with its history
  x[2].x -= 0.00019;  // below skin/2: no rebuild
  EXPECT_FALSE(nl.update(x, r));
  x[2].x -= 0.00002;  // past skin/2 in total: rebuild, history of (0,1) kept
  EXPECT_TRUE(nl.update(x, r));
  EXPECT_EQ(nl.build_count(), 2u);
  ASSERT_EQ(nl.pair_count(), 1u);
  EXPECT_EQ(nl.histories()[0].tangential_displacement.y, 1e-7);
  // Particle 2 comes close to particle 1: a new pair with fresh history, (0,1) still kept.
  x[2].x = 0.0035;
  EXPECT_TRUE(nl.update(x, r));
  ASSERT_EQ(nl.pair_count(), 2u);
  EXPECT_EQ(nl.histories()[0].tangential_displacement.y, 1e-7);
  EXPECT_EQ(nl.histories()[1].tangential_displacement.y, 0.0);
  ASSERT_EQ(nl.history_marks().size(), 2u);
  EXPECT_EQ(nl.history_marks()[0], 1);
  EXPECT_EQ(nl.history_marks()[1], 0);
  // An unmarked slot's history is not the pair's: a rebuild carries it as zero.
  nl.histories()[1].tangential_displacement = {0, 2e-7, 0};
  x[2].x = 0.00325;  // past skin/2 again
  EXPECT_TRUE(nl.update(x, r));
  ASSERT_EQ(nl.pair_count(), 2u);
  EXPECT_EQ(nl.histories()[0].tangential_displacement.y, 1e-7);
  EXPECT_EQ(nl.histories()[1].tangential_displacement.y, 0.0);
}

}  // namespace
}  // namespace pdamp::dem

// The record of a finished point: exact round trip of a result through its bytes, records that
// are truncated, of another layout or corrupted refused with the reason, and the shard split of a
// study's tasks (every task in exactly one shard, the same split every time).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>

#include "pdamp/core/error.hpp"
#include "pdamp/io/point_journal.hpp"
#include "pdamp/study/point_codec.hpp"
#include "pdamp/study/point_study.hpp"

namespace pdamp {
namespace {

// A result with every field set to a distinct value, NaN and signed zero included.
study::FrequencyPointResult sample_point() {
  study::FrequencyPointResult r;
  r.frequency = 61.25;
  r.amplitude = 0.05;
  r.responses.resize(2);
  double v = 1.0 / 3.0;
  for (auto& m : r.responses) {
    for (auto* h : {&m.displacement, &m.velocity, &m.acceleration}) {
      h->amplitude = (v *= 1.7);
      h->phase = -(v *= 1.1);
    }
    m.peak_displacement = (v *= 1.3);
    m.rms_displacement = (v *= 0.9);
  }
  r.settled = false;
  r.linear = true;
  r.cycles = 14.0;
  r.dt = 6.8e-6;
  r.steps = 123456789012ull;
  r.energy.input_work = 1e-3;
  r.energy.particle_wall.friction_slip = std::numeric_limits<double>::quiet_NaN();
  r.energy.balance_residual = -0.0;
  r.energy.dashpot = 2.5e-4;
  r.blocks = 7;
  r.displacement_spread = {1e-7, std::numeric_limits<double>::quiet_NaN()};
  r.settle_change = 0.012;
  r.damping.mode = 2;
  r.damping.effective_mass = 0.031;
  return r;
}

TEST(PointCodec, FrequencyPointRoundTripsBitForBit) {
  const study::FrequencyPointResult a = sample_point();
  const std::string bytes = study::encode_point(a);
  const study::FrequencyPointResult b = study::decode_frequency_point(bytes);
  // Encoding the decoded result again gives the same bytes: every field came back bit for bit
  // (NaN and -0 compare by their bits, not by value).
  EXPECT_EQ(study::encode_point(b), bytes);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(b.energy.balance_residual), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_TRUE(std::isnan(b.energy.particle_wall.friction_slip));
  EXPECT_EQ(b.responses.size(), 2u);
  EXPECT_EQ(b.displacement_spread.size(), 2u);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.damping.mode, 2);
  EXPECT_EQ(b.responses[1].acceleration.phase, a.responses[1].acceleration.phase);
  // A payload cut short or with bytes to spare is of another layout: refused.
  EXPECT_THROW(study::decode_frequency_point(bytes.substr(0, bytes.size() - 8)), Error);
  EXPECT_THROW(study::decode_frequency_point(bytes + std::string(8, '\0')), Error);
}

TEST(PointCodec, DrivePointRoundTripsBitForBit) {
  study::DamperPointResult a;
  a.drive = {1e-3, 90.0};
  a.fill_seed = 9000000000000000000ull;
  a.mean_force = {0.1, -0.2, 9.81};
  a.blocks = 5;
  a.settled = true;
  a.relative_change = std::numeric_limits<double>::quiet_NaN();
  a.force_amplitude_standard_error = 0.0123;
  const std::string bytes = study::encode_point(a);
  const study::DamperPointResult b = study::decode_drive_point(bytes);
  EXPECT_EQ(study::encode_point(b), bytes);
  EXPECT_EQ(b.fill_seed, a.fill_seed);
  EXPECT_EQ(b.mean_force.z, 9.81);
  EXPECT_EQ(b.blocks, 5u);
}

TEST(PointJournal, RecordsRoundTripAndBadOnesAreRefusedWithTheReason) {
  const io::PointRecord r{17, "0123456789abcdef", "case 1 seed 2 frequency 404e", study::encode_point(sample_point())};
  const int v = study::kPointCodecVersion;
  const std::string bytes = io::format_point_record(r, v);
  io::PointRecord back;
  std::string why;
  ASSERT_TRUE(io::parse_point_record(bytes, v, back, why)) << why;
  EXPECT_EQ(back.point, 17u);
  EXPECT_EQ(back.hash, r.hash);
  EXPECT_EQ(back.identity, r.identity);
  EXPECT_EQ(back.payload, r.payload);
  // Truncated anywhere: in the payload, in the header.
  EXPECT_FALSE(io::parse_point_record(bytes.substr(0, bytes.size() - 1), v, back, why));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
  EXPECT_FALSE(io::parse_point_record(bytes.substr(0, 40), v, back, why));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
  // Another layout version.
  EXPECT_FALSE(io::parse_point_record(bytes, v + 1, back, why));
  EXPECT_NE(why.find("another version"), std::string::npos) << why;
  // One payload byte flipped: the checksum catches it.
  std::string flipped = bytes;
  flipped[flipped.size() - 3] ^= 0x10;
  EXPECT_FALSE(io::parse_point_record(flipped, v, back, why));
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  EXPECT_FALSE(io::parse_point_record("frf.csv,junk\n", v, back, why));

  // In a folder: valid records are read back, a bad file is listed with its reason.
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "pdamp_journal";
  std::filesystem::remove_all(folder);
  const io::PointJournal journal(folder);
  EXPECT_TRUE(journal.empty());
  journal.write(r, v);
  io::PointRecord r2 = r;
  r2.point = 3;
  journal.write(r2, v);
  {
    std::FILE* f = std::fopen((journal.dir() / "p00000009.rec").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size() / 2, f);  // what a torn write would leave
    std::fclose(f);
  }
  const auto contents = journal.read(v);
  ASSERT_EQ(contents.records.size(), 2u);
  EXPECT_EQ(contents.records[0].point, 3u);
  EXPECT_EQ(contents.records[1].point, 17u);
  ASSERT_EQ(contents.rejected.size(), 1u);
  EXPECT_NE(contents.rejected[0].find("p00000009.rec: truncated"), std::string::npos) << contents.rejected[0];
}

TEST(PointStudy, ShardsSplitEveryTaskOnceTheSameWayEveryTime) {
  std::vector<study::StudyTask> tasks;
  for (std::size_t t = 0; t < 23; ++t) tasks.push_back({{t}, t % 5 == 0 ? 0.0 : 1e6 * static_cast<double>((t * 7) % 11 + 1)});
  for (std::size_t n : {1u, 2u, 3u, 7u, 30u}) {
    std::vector<int> seen(tasks.size(), 0);
    double most = 0.0, least = 1e300;
    for (std::size_t i = 1; i <= n; ++i) {
      const auto mine = study::shard_tasks(tasks, i, n);
      EXPECT_EQ(mine, study::shard_tasks(tasks, i, n));  // deterministic
      double load = 0.0;
      for (std::size_t t : mine) {
        ++seen[t];
        load += tasks[t].cost;
      }
      most = std::max(most, load);
      least = std::min(least, load);
      // Handed out longest first within the shard.
      for (std::size_t k = 1; k < mine.size(); ++k) EXPECT_GE(tasks[mine[k - 1]].cost, tasks[mine[k]].cost);
    }
    for (int s : seen) EXPECT_EQ(s, 1) << n << " shards";
    // Greedy to the least loaded: a shard got its last task when it was the least loaded, so no
    // shard exceeds another by more than the largest task (11e6; plus the 1-unit floor of the
    // zero-cost tasks).
    EXPECT_LE(most - least, 11e6 + 5.0) << n << " shards";
  }
}

}  // namespace
}  // namespace pdamp

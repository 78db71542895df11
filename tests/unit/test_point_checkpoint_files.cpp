// Checkpoint files of points in progress: the two files alternate and the newest is read back;
// a damaged newest one falls back to the older with a note; a truncated, corrupted or foreign
// (another format version, another case, another point) file is refused with one line that names
// the file and says what to do; a finished point's files go. When a point takes one: by count, by
// wall time, and at once when a stop is requested.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "pdamp/core/error.hpp"
#include "pdamp/io/point_checkpoint.hpp"
#include "pdamp/io/run_manifest.hpp"
#include "pdamp/study/point_study.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path path;
  explicit Folder(const std::string& name) : path(fs::temp_directory_path() / ("pdamp_ckpt_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write(const fs::path& f, const std::string& s) {
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out << s;
}

// The refusal's message, or "" when nothing was thrown.
std::string refusal(const io::PointCheckpoints& c, std::size_t point, const std::string& identity) {
  try {
    c.newest(point, identity);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kState1 = std::string("state one \0 with a zero byte", 28);
const std::string kState2 = "state two, longer than the first one";

TEST(PointCheckpointFiles, AlternateAndReadTheNewest) {
  Folder f("alternate");
  io::PointCheckpoints c(f.path, "hash1");
  EXPECT_FALSE(c.newest(3, "id3"));
  c.write(3, "id3", 4, kState1);
  c.write(3, "id3", 8, kState2);
  EXPECT_TRUE(fs::exists(c.file(3, 0)));
  EXPECT_TRUE(fs::exists(c.file(3, 1)));
  auto found = c.newest(3, "id3");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->state, kState2);
  EXPECT_EQ(found->cycles, 8u);
  EXPECT_TRUE(found->note.empty());
  // A third write replaces the older file; a new writer (a rerun) continues the numbering.
  c.write(3, "id3", 12, kState1);
  EXPECT_EQ(c.newest(3, "id3")->cycles, 12u);
  io::PointCheckpoints rerun(f.path, "hash1");
  rerun.write(3, "id3", 16, kState2);
  EXPECT_EQ(rerun.newest(3, "id3")->cycles, 16u);
  EXPECT_EQ(rerun.newest(3, "id3")->state, kState2);
  EXPECT_EQ(rerun.points(), std::vector<std::size_t>{3});
  rerun.remove(3);
  EXPECT_FALSE(fs::exists(c.file(3, 0)) || fs::exists(c.file(3, 1)));
  EXPECT_TRUE(rerun.points().empty());
}

TEST(PointCheckpointFiles, DamagedNewestFallsBackToTheOlderWithANote) {
  Folder f("fallback");
  io::PointCheckpoints c(f.path, "hash1");
  c.write(5, "id5", 4, kState1);  // .a, then .b
  c.write(5, "id5", 8, kState2);
  const fs::path newer = c.newest(5, "id5")->file;
  const std::string bytes = read(newer);
  write(newer, bytes.substr(0, bytes.size() - 3));  // truncated
  auto found = c.newest(5, "id5");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->state, kState1);
  EXPECT_NE(found->note.find("truncated"), std::string::npos) << found->note;
  EXPECT_NE(found->note.find(newer.filename().string()), std::string::npos) << found->note;
  // A flipped byte in the state: the checksum says so.
  std::string flipped = bytes;
  flipped.back() ^= 1;
  write(newer, flipped);
  found = c.newest(5, "id5");
  ASSERT_TRUE(found);
  EXPECT_NE(found->note.find("checksum"), std::string::npos) << found->note;
}

TEST(PointCheckpointFiles, BadFilesAreRefusedWithOneLineNamingTheFile) {
  Folder f("refused");
  io::PointCheckpoints c(f.path, "hash1");
  c.write(7, "id7", 4, kState1);
  const fs::path file = c.newest(7, "id7")->file;
  const std::string good = read(file);
  const auto expect_refused = [&](const std::string& what, const std::string& identity = "id7",
                                  const io::PointCheckpoints* reader = nullptr) {
    const std::string m = refusal(reader ? *reader : c, 7, identity);
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
    EXPECT_NE(m.find("--fresh"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  };
  // Truncated (the only file), in its state or in its header.
  write(file, good.substr(0, good.size() - 5));
  expect_refused("truncated");
  write(file, good.substr(0, 30));
  expect_refused("truncated");
  write(file, "");
  expect_refused("empty");
  // Another format version.
  std::string other = good;
  other.replace(other.find("format 1"), 8, "format 9");
  write(file, other);
  expect_refused("another version");
  // Another case (results hash), another point.
  write(file, good);
  const io::PointCheckpoints other_case(f.path, "hash2");
  expect_refused("another case", "id7", &other_case);
  expect_refused("another point", "id-of-another-point");
  // Not a checkpoint at all.
  write(file, "garbage\n");
  expect_refused("not a pdamp checkpoint");
  // A foreign file is refused even beside a valid one.
  write(file, good);
  c.write(7, "id7", 8, kState2);
  write(file, other);
  expect_refused("another version");
}

TEST(CheckpointSchedule, ByCountByTimeAndOnStop) {
  bool stopping = false;
  study::CheckpointSchedule by_count(4, 0.0, [&] { return stopping; });
  EXPECT_FALSE(by_count.due(1));
  EXPECT_FALSE(by_count.due(3));
  EXPECT_TRUE(by_count.due(4));
  EXPECT_TRUE(by_count.due(8));
  EXPECT_FALSE(by_count.due(9));
  stopping = true;  // a stop: the next boundary, whatever the count
  EXPECT_TRUE(by_count.due(9));
  stopping = false;
  // 0.001 min = 60 ms since the last checkpoint (or the start).
  study::CheckpointSchedule by_time(0, 0.001, {});
  EXPECT_FALSE(by_time.due(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(by_time.due(2));
  by_time.taken();
  EXPECT_FALSE(by_time.due(3));
  study::CheckpointSchedule never(0, 0.0, {});
  for (std::uint64_t c = 1; c < 100; ++c) EXPECT_FALSE(never.due(c));
}

}  // namespace
}  // namespace pdamp

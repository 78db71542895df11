#pragma once
// The journal of a result folder: one small file per finished point, <folder>/points/p<index>.rec,
// written atomically (temporary file, fsync, rename, fsync of the folder) as soon as the point
// finishes. A run killed at any moment (SIGKILL, power cut after the fsync) loses at most the
// points in progress; a rerun reads the journal and skips what it holds.
// A record (text header, then the payload's bytes):
//   pdamp point record 1
//   codec <layout version of the payload>
//   hash <results hash of the case>
//   point <index>
//   identity <what the point is: case, seed, frequency, amplitude as exact bits>
//   bytes <payload length>
//   checksum <FNV-1a of the payload>
//   ---
// A record that does not parse, is truncated, or fails its checksum is reported and ignored (its
// point is computed again), never trusted.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pdamp::io {

struct PointRecord {
  std::size_t point = 0;
  std::string hash;
  std::string identity;
  std::string payload;
};

// The record's bytes, and the record read back from them (false: not a valid record; `why` says
// what is wrong).
std::string format_point_record(const PointRecord& r, int codec_version);
bool parse_point_record(std::string_view bytes, int codec_version, PointRecord& out, std::string& why);

class PointJournal {
 public:
  explicit PointJournal(std::filesystem::path folder);

  const std::filesystem::path& dir() const { return dir_; }
  void write(const PointRecord& r, int codec_version) const;

  struct Contents {
    std::vector<PointRecord> records;  // valid ones, by point index
    std::vector<std::string> rejected;  // "file: why", one per invalid record
  };
  Contents read(int codec_version) const;
  bool empty() const;

 private:
  std::filesystem::path dir_;
};

}  // namespace pdamp::io

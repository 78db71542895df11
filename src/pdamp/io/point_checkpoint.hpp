#pragma once
// Checkpoints of the points in progress of a result folder: the state of a point (the bytes of
// study::PointCheckpointing) in <folder>/points/p<index>.ckpt.a and .b, written alternately and
// atomically (temporary file, fsync, rename, fsync of the folder), so that a kill at any moment,
// even during a write, leaves the previous complete checkpoint. A finished point's record is
// written first, then its checkpoints are removed.
// A file (text header, then the state's bytes):
//   pdamp checkpoint
//   format <kCheckpointFormat>   the layout of header and state; bumped whenever a state changes
//   hash <results hash of the case>
//   point <index>
//   identity <FNV-1a of the point's identity: case parameters, seed, frequency, amplitude, step>
//   sequence <n>                 grows with every checkpoint of the point: the newest is the largest
//   cycles <n>                   drive cycles the point had run
//   bytes <state length>
//   checksum <FNV-1a of the state>
//   ---
// Reading a point's checkpoints: a file of another format, case or point is refused (InputError,
// one line naming the file and what to do), never used; so is a damaged one (truncated, or a
// checksum that does not match) unless the other file of the point is valid, which is then used
// with a one-line note.
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pdamp::io {

// Bumped whenever the header or a state layout (dem, coupling, study) changes.
inline constexpr int kCheckpointFormat = 1;

struct CheckpointHeader {
  int format = 0;
  std::string hash;
  std::size_t point = 0;
  std::string identity;  // FNV-1a hex of the point's identity
  std::uint64_t sequence = 0, cycles = 0, bytes = 0;
  std::string checksum;
};

std::string format_checkpoint(const CheckpointHeader& h, std::string_view state);

struct FoundCheckpoint {
  std::string state;
  std::uint64_t cycles = 0;
  std::filesystem::path file;
  std::string note;  // set when a damaged newer file was passed over
};

class PointCheckpoints {
 public:
  PointCheckpoints(std::filesystem::path folder, std::string results_hash);

  // Writes point's next checkpoint (the file not holding its newest one). Safe to call from
  // several threads at once for different points.
  void write(std::size_t point, const std::string& identity, std::uint64_t cycles, std::string_view state);
  // The newest valid checkpoint of `point` whose identity is `identity`, or none when it has no
  // checkpoint file; throws InputError for a file that must not be used (see above).
  std::optional<FoundCheckpoint> newest(std::size_t point, const std::string& identity) const;
  // Removes the point's checkpoint files (a finished point).
  void remove(std::size_t point);
  // The points that have a checkpoint file.
  std::vector<std::size_t> points() const;
  // Removes the temporary files that a write killed half-way left for these points (never read:
  // a checkpoint is renamed into place only when complete). Only for points no live run computes.
  void remove_leftovers(const std::vector<std::size_t>& points) const;
  std::filesystem::path file(std::size_t point, int slot) const;  // slot 0: .a, 1: .b

 private:
  std::filesystem::path dir_;
  std::string hash_;
  struct Slot {
    std::uint64_t sequence = 0;
    int slot = 1;  // the one holding the newest (the next write goes to the other)
  };
  mutable std::mutex mutex_;
  std::map<std::size_t, Slot> last_;
};

}  // namespace pdamp::io

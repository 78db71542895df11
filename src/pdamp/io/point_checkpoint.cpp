#include "pdamp/io/point_checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <fstream>

#include "pdamp/core/error.hpp"
#include "pdamp/core/text.hpp"
#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/run_manifest.hpp"

namespace pdamp::io {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic = "pdamp checkpoint\n";

bool to_u64(std::string_view s, std::uint64_t& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

// Reads "<key> <value>\n" at `pos`.
bool field(std::string_view s, std::size_t& pos, std::string_view key, std::string& value) {
  if (s.substr(pos, key.size()) != key || s.substr(pos + key.size(), 1) != " ") return false;
  const std::size_t end = s.find('\n', pos);
  if (end == std::string_view::npos) return false;
  value = std::string(s.substr(pos + key.size() + 1, end - pos - key.size() - 1));
  pos = end + 1;
  return true;
}

void fsync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

enum class Verdict { Valid, Damaged, Foreign };

struct Parsed {
  Verdict verdict = Verdict::Damaged;
  std::string why;
  CheckpointHeader header;
  std::size_t state_at = 0;
};

// The header of `s`; the payload is checked only when `check_payload`.
Parsed parse(std::string_view s, bool check_payload) {
  Parsed p;
  if (s.substr(0, kMagic.size()) != kMagic) {
    p.why = s.empty() ? "empty file" : "not a pdamp checkpoint";
    return p;
  }
  std::size_t pos = kMagic.size();
  std::string format, point, sequence, cycles, bytes;
  CheckpointHeader& h = p.header;
  if (!field(s, pos, "format", format)) {
    p.why = "truncated header";
    return p;
  }
  std::uint64_t f = 0;
  if (!to_u64(format, f) || f != static_cast<std::uint64_t>(kCheckpointFormat)) {
    p.verdict = Verdict::Foreign;
    p.why = fmt::format("written by another version of pdamp (format {}, this pdamp reads {})",
                        echo(format), kCheckpointFormat);
    return p;
  }
  h.format = kCheckpointFormat;
  std::uint64_t index = 0;
  if (!field(s, pos, "hash", h.hash) || !field(s, pos, "point", point) || !field(s, pos, "identity", h.identity) ||
      !field(s, pos, "sequence", sequence) || !field(s, pos, "cycles", cycles) || !field(s, pos, "bytes", bytes) ||
      !field(s, pos, "checksum", h.checksum) || s.substr(pos, 4) != "---\n" || !to_u64(point, index) ||
      !to_u64(sequence, h.sequence) || !to_u64(cycles, h.cycles) || !to_u64(bytes, h.bytes)) {
    p.why = "truncated or malformed header";
    return p;
  }
  h.point = static_cast<std::size_t>(index);
  p.state_at = pos + 4;
  if (check_payload) {
    const std::size_t have = s.size() - p.state_at;
    if (have != h.bytes) {
      p.why = have < h.bytes ? fmt::format("truncated ({} of {} state bytes)", have, h.bytes)
                             : fmt::format("{} bytes longer than its header says", have - h.bytes);
      return p;
    }
    if (fnv1a_hex(s.substr(p.state_at)) != h.checksum) {
      p.why = "checksum mismatch (the file is damaged)";
      return p;
    }
  }
  p.verdict = Verdict::Valid;
  return p;
}

std::string read_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the checkpoint", f.string()));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string format_checkpoint(const CheckpointHeader& h, std::string_view state) {
  std::string out = fmt::format("{}format {}\nhash {}\npoint {}\nidentity {}\nsequence {}\ncycles {}\nbytes {}\n"
                                "checksum {}\n---\n",
                                kMagic, h.format, h.hash, h.point, h.identity, h.sequence, h.cycles, state.size(),
                                fnv1a_hex(state));
  out.append(state);
  return out;
}

PointCheckpoints::PointCheckpoints(fs::path folder, std::string results_hash)
    : dir_(std::move(folder) / "points"), hash_(std::move(results_hash)) {}

fs::path PointCheckpoints::file(std::size_t point, int slot) const {
  return dir_ / fmt::format("p{:08}.ckpt.{}", point, slot == 0 ? 'a' : 'b');
}

void PointCheckpoints::write(std::size_t point, const std::string& identity, std::uint64_t cycles,
                             std::string_view state) {
  Slot next;
  {
    std::lock_guard lock(mutex_);
    auto it = last_.find(point);
    if (it == last_.end()) {  // the first write of this run: continue the files' numbering
      Slot found{0, 1};
      for (int s = 0; s < 2; ++s) {
        std::error_code ec;
        if (!fs::exists(file(point, s), ec)) continue;
        const Parsed p = parse(read_bytes(file(point, s)), false);
        if (p.verdict == Verdict::Valid && p.header.sequence >= found.sequence) found = {p.header.sequence, s};
      }
      it = last_.emplace(point, found).first;
    }
    it->second = {it->second.sequence + 1, 1 - it->second.slot};
    next = it->second;
  }
  CheckpointHeader h;
  h.format = kCheckpointFormat;
  h.hash = hash_;
  h.point = point;
  h.identity = fnv1a_hex(identity);
  h.sequence = next.sequence;
  h.cycles = cycles;
  write_file_atomic(file(point, next.slot), format_checkpoint(h, state));
  fsync_dir(dir_);
}

std::optional<FoundCheckpoint> PointCheckpoints::newest(std::size_t point, const std::string& identity) const {
  const std::string id = fnv1a_hex(identity);
  struct Candidate {
    fs::path file;
    Parsed parsed;
    std::string bytes;
  };
  std::vector<Candidate> valid, damaged;
  const std::string fix = fmt::format("delete it to compute point {} from its start, or rerun with --fresh", point);
  for (int s = 0; s < 2; ++s) {
    const fs::path f = file(point, s);
    std::error_code ec;
    if (!fs::exists(f, ec)) continue;
    Candidate c{f, {}, read_bytes(f)};
    c.parsed = parse(c.bytes, true);
    const CheckpointHeader& h = c.parsed.header;
    const std::string name = f.string();
    if (c.parsed.verdict == Verdict::Foreign)
      throw InputError(fmt::format("{}: checkpoint {}; {}", name, c.parsed.why, fix));
    if (c.parsed.verdict == Verdict::Valid && h.hash != hash_)
      throw InputError(fmt::format("{}: checkpoint of another case (results hash {}, this case {}); {}", name,
                                   echo(h.hash), hash_, fix));
    if (c.parsed.verdict == Verdict::Valid && (h.point != point || h.identity != id))
      throw InputError(fmt::format("{}: checkpoint of another point (point {}, identity {}; expected point {}, "
                                   "identity {}); {}", name, h.point, echo(h.identity), point, id, fix));
    (c.parsed.verdict == Verdict::Valid ? valid : damaged).push_back(std::move(c));
  }
  if (valid.empty() && damaged.empty()) return std::nullopt;
  if (valid.empty())
    throw InputError(fmt::format("{}: damaged checkpoint: {}; {}", damaged.front().file.string(),
                                 damaged.front().parsed.why, fix));
  const Candidate* best = &valid.front();
  for (const auto& c : valid)
    if (c.parsed.header.sequence > best->parsed.header.sequence) best = &c;
  FoundCheckpoint out;
  out.file = best->file;
  out.cycles = best->parsed.header.cycles;
  out.state = best->bytes.substr(best->parsed.state_at);
  if (!damaged.empty())
    out.note = fmt::format("{}: damaged checkpoint ({}) passed over; point {} continues from {} (cycle {})",
                           damaged.front().file.string(), damaged.front().parsed.why, point,
                           best->file.filename().string(), out.cycles);
  return out;
}

void PointCheckpoints::remove(std::size_t point) {
  std::error_code ec;
  bool removed = false;
  for (int s = 0; s < 2; ++s) removed = fs::remove(file(point, s), ec) || removed;
  if (removed) fsync_dir(dir_);
  std::lock_guard lock(mutex_);
  last_.erase(point);
}

std::vector<std::size_t> PointCheckpoints::points() const {
  std::vector<std::size_t> out;
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    // p<8 digits>.ckpt.a or .b
    if (n.size() != 16 || n[0] != 'p' || n.compare(9, 6, ".ckpt.") != 0 || (n[15] != 'a' && n[15] != 'b')) continue;
    std::uint64_t index = 0;
    if (!to_u64(std::string_view(n).substr(1, 8), index)) continue;
    const auto p = static_cast<std::size_t>(index);
    if (out.empty() || out.back() != p) out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void PointCheckpoints::remove_leftovers(const std::vector<std::size_t>& points) const {
  std::error_code ec;
  if (points.empty() || !fs::is_directory(dir_, ec)) return;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    // p<8 digits>.ckpt.a.tmp.<pid> or .b.tmp.<pid>
    if (n.size() < 21 || n[0] != 'p' || n.compare(9, 6, ".ckpt.") != 0 || n.compare(16, 5, ".tmp.") != 0) continue;
    std::uint64_t index = 0;
    if (!to_u64(std::string_view(n).substr(1, 8), index)) continue;
    if (std::binary_search(points.begin(), points.end(), static_cast<std::size_t>(index))) doomed.push_back(e.path());
  }
  for (const auto& f : doomed) fs::remove(f, ec);
}

}  // namespace pdamp::io

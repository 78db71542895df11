#include "pdamp/io/point_journal.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>

#include "pdamp/io/atomic_file.hpp"
#include "pdamp/io/run_manifest.hpp"

namespace pdamp::io {

namespace {

constexpr std::string_view kMagic = "pdamp point record 1\n";

// Reads "<key> <value>\n" at `pos`.
bool field(std::string_view s, std::size_t& pos, std::string_view key, std::string& value) {
  if (s.substr(pos, key.size() + 1) != std::string(key) + " ") return false;
  const std::size_t end = s.find('\n', pos);
  if (end == std::string_view::npos) return false;
  value = std::string(s.substr(pos + key.size() + 1, end - pos - key.size() - 1));
  pos = end + 1;
  return true;
}

bool to_u64(const std::string& s, std::uint64_t& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

void fsync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string format_point_record(const PointRecord& r, int codec_version) {
  std::string identity = r.identity;
  std::replace(identity.begin(), identity.end(), '\n', ' ');
  return fmt::format("{}codec {}\nhash {}\npoint {}\nidentity {}\nbytes {}\nchecksum {}\n---\n", kMagic, codec_version,
                     r.hash, r.point, identity, r.payload.size(), fnv1a_hex(r.payload)) +
         r.payload;
}

bool parse_point_record(std::string_view s, int codec_version, PointRecord& out, std::string& why) {
  if (s.substr(0, kMagic.size()) != kMagic) {
    why = "not a pdamp point record";
    return false;
  }
  std::size_t pos = kMagic.size();
  std::string codec, point, bytes, checksum;
  if (!field(s, pos, "codec", codec) || !field(s, pos, "hash", out.hash) || !field(s, pos, "point", point) ||
      !field(s, pos, "identity", out.identity) || !field(s, pos, "bytes", bytes) ||
      !field(s, pos, "checksum", checksum) || s.substr(pos, 4) != "---\n") {
    why = "truncated or malformed header";
    return false;
  }
  pos += 4;
  std::uint64_t n = 0, index = 0;
  if (codec != std::to_string(codec_version)) {
    why = fmt::format("written by another version (layout {}, this pdamp reads {})", codec, codec_version);
    return false;
  }
  if (!to_u64(point, index) || !to_u64(bytes, n)) {
    why = "malformed header";
    return false;
  }
  if (s.size() - pos != n) {
    why = fmt::format("truncated ({} of {} payload bytes)", s.size() - pos, n);
    return false;
  }
  out.payload = std::string(s.substr(pos));
  if (fnv1a_hex(out.payload) != checksum) {
    why = "checksum mismatch";
    return false;
  }
  out.point = static_cast<std::size_t>(index);
  return true;
}

PointJournal::PointJournal(std::filesystem::path folder) : dir_(std::move(folder) / "points") {}

void PointJournal::write(const PointRecord& r, int codec_version) const {
  write_file_atomic(dir_ / fmt::format("p{:08}.rec", r.point), format_point_record(r, codec_version));
  fsync_dir(dir_);
}

PointJournal::Contents PointJournal::read(int codec_version) const {
  Contents c;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec)) return c;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec))
    if (e.path().extension() == ".rec") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    PointRecord r;
    std::string why;
    if (parse_point_record(read_text_file(f), codec_version, r, why))
      c.records.push_back(std::move(r));
    else
      c.rejected.push_back(fmt::format("{}: {}", f.string(), why));
  }
  return c;
}

bool PointJournal::empty() const {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec)) return true;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec))
    if (e.path().extension() == ".rec") return false;
  return true;
}

}  // namespace pdamp::io

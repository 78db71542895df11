#pragma once
// A read position in a Gmsh .msh file, for gmsh_reader.cpp: whitespace-separated ASCII tokens
// (with the line number of each, for messages) and little-endian binary values (with their byte
// offset). Every read is bounds-checked; a failed read is an InputError
// "file:line N: $Section: ..." or "file: byte N: $Section: ...".
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace pdamp::fem::mesh {

// What is being read, for a message: a text, or a pattern with one "{}" for a number (a node or
// element tag), formatted only when the read fails (so that a large mesh is not slowed by it).
struct What {
  What(std::string_view t) : text(t) {}  // NOLINT: implicit on purpose
  What(const char* t) : text(t) {}       // NOLINT
  What(const std::string& t) : text(t) {}  // NOLINT: a temporary lives to the end of the call
  What(std::string_view pattern, long long n) : text(pattern), tag(n), has_tag(true) {}
  std::string str() const;
  std::string_view text;
  long long tag = 0;
  bool has_tag = false;
};

class MshCursor {
 public:
  MshCursor(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}

  // The section being read ("Nodes"), for messages.
  void set_section(std::string_view name) { section_ = name; }
  // From now on values are read as binary (after the binary $MeshFormat line).
  void set_binary(bool binary, int size_t_bytes) {
    binary_ = binary;
    size_bytes_ = size_t_bytes;
  }
  bool binary() const { return binary_; }

  // True when only whitespace is left.
  bool at_end();
  // The next ASCII token (never empty; an error at the end of the data).
  std::string_view token(What what);
  // Consumes the rest of the current line, newline included.
  void rest_of_line();
  // A double-quoted string on the current line (a physical group's name).
  std::string quoted(What what);
  // Moves past the next occurrence of `text` (skipping a section it does not read); false if absent.
  bool skip_past(std::string_view text);

  // A value in the file's encoding: ASCII token or binary (int: 4 bytes, size: size_t bytes).
  long long integer(What what);
  std::uint64_t size(What what);
  double real(What what);
  // A raw 4-byte binary int (the endianness probe of $MeshFormat).
  std::int32_t binary_int(What what);

  [[noreturn]] void fail(std::string_view message) const;

 private:
  const char* need(std::size_t bytes, const What& what);
  std::string where() const;

  std::string_view data_;
  std::string file_;
  std::string section_;
  std::size_t pos_ = 0;
  std::size_t mark_ = 0;  // start of the value being read, for messages
  bool binary_ = false;
  int size_bytes_ = 8;
};

}  // namespace pdamp::fem::mesh

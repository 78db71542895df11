#pragma once
// Text from the user inside error lines. An error is one line (error.hpp): a value echoed in it
// (a key, a string, a --set setting, a file name) may hold newlines, terminal control sequences
// or megabytes, so it is escaped and cut before it goes in, and the whole line is bounded.
#include <cstddef>
#include <string>
#include <string_view>

namespace pdamp {

// Control characters (bytes < 0x20 and 0x7f) escaped as \n, \t, \r or \xNN, backslashes as
// themselves; cut to at most `max` bytes of the escaped form, ending in "..." when cut.
std::string echo(std::string_view text, std::size_t max = 80);

// A whole error message as one line of at most `max` bytes: escaped as echo(); when longer, its
// absolute paths first cut to their last two components (".../bad/case.toml"), and when still
// longer, its beginning (file, line, key) and its end (the allowed range) kept around " ... ".
std::string one_line(std::string_view message, std::size_t max = 300);

}  // namespace pdamp

// Fuzz target: the case-file reader, from the TOML text through the schema check, every section
// reader and the cross-key checks (read_case_text), then the structure-only reader of `pdamp
// modes` (read_structure_text). An input is either accepted or refused with an InputError; any
// other exception escaping is what the command-line program reports as an internal error, and
// aborts here (as a crash does), so that the fuzz driver keeps the input.
//
// The first line of the input may be `#set key=value`: one --set override, to reach the
// override parser (apply_override) too.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/study/study_cases.hpp"

namespace {
[[noreturn]] void escaped(const char* what, const std::exception& e) {
  std::fprintf(stderr, "case_file target: %s escaped: %s\n", what, e.what());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("#set ", 0) == 0) {
    const auto nl = text.find('\n');
    overrides.push_back(text.substr(5, nl == std::string::npos ? std::string::npos : nl - 5));
  }
  try {
    const pdamp::config::CaseConfig c = pdamp::config::read_case_text(text, "fuzz.toml", overrides);
    // The study's cases are counted (bounded by the reader), not expanded: expanding is linear in
    // the count and is exercised by the unit tests.
    (void)pdamp::study::study_parameter_names(c);
  } catch (const pdamp::Error&) {
  } catch (const std::exception& e) {
    escaped("read_case_text: exception", e);
  }
  try {
    (void)pdamp::config::read_structure_text(text, "fuzz.toml");
  } catch (const pdamp::Error&) {
  } catch (const std::exception& e) {
    escaped("read_structure_text: exception", e);
  }
  return 0;
}

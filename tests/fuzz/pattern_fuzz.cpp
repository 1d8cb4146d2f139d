// libFuzzer target: any bytes read as a pattern file must either be refused
// with snns::FileError or be accepted; an accepted set must write a file
// that reads back (unless it holds inf/nan, which SNNS cannot read back
// either) and writes the same text again.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "formats/error.h"
#include "formats/pattern_file.h"

namespace {

bool all_finite(const snns::PatternSet& set) {
  for (const snns::Pattern& p : set.patterns) {
    for (float v : p.input)
      if (!std::isfinite(v)) return false;
    for (float v : p.output)
      if (!std::isfinite(v)) return false;
  }
  for (float v : set.remap_parameters)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  snns::PatternSet set;
  try {
    set = snns::read_pattern_file(text, "fuzz.pat");
  } catch (const snns::FileError&) {
    return 0;
  }
  const std::string date = "Tue Jan  2 03:04:05 2024";
  const std::string written = snns::write_pattern_file(set, date);
  if (!all_finite(set)) return 0;
  try {
    const snns::PatternSet again = snns::read_pattern_file(written, "written.pat");
    if (snns::write_pattern_file(again, date) != written) std::abort();
  } catch (const snns::FileError&) {
    std::abort();
  }
  return 0;
}

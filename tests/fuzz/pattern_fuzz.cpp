// libFuzzer target: any bytes read as a pattern file must either be refused
// with snns::FileError or be accepted; an accepted set must write a file
// that reads back (unless it holds inf/nan, which SNNS cannot read back
// either) and writes the same text again. An accepted set then goes where
// training takes it: cut into sub-patterns (variable sizes, classes and
// their redistribution), refused with one std::runtime_error or giving
// consistent counts, and every shuffled order of the right length, of
// sub-patterns that exist, a permutation where SNNS's is one.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "formats/error.h"
#include "formats/pattern_file.h"
#include "lib/nets/pattern_data.h"
#include "lib/nets/pattern_order.h"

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

// The sub-patterns as training reads them; aborts on an inconsistency.
void check_sub_patterns(const snns::PatternSet& set) {
  nets::PatternData data;
  try {
    data = nets::PatternData::from_set(set, "fuzz.pat");
  } catch (const std::runtime_error&) {
    return;
  }
  if (static_cast<int>(data.pattern_begin.size()) != data.pattern_count() + 1 ||
      data.pattern_begin.back() != data.count ||
      data.input.size() != static_cast<size_t>(data.count) * data.inputs ||
      data.target.size() != static_cast<size_t>(data.count) * data.outputs)
    std::abort();
  for (int i = 0; i < data.count; ++i)
    if (data.pattern_number(i) < 1 || data.pattern_number(i) > static_cast<int>(set.patterns.size()) ||
        data.sub_pattern_number(i) < 1)
      std::abort();
  if (data.count > 100000) return;  // the orders below are linear in it; keep each input fast
  for (int mode = 1; mode < 4; ++mode) {
    nets::Drand48 random(mode);
    nets::PatternOrder order({(mode & 1) != 0, (mode & 2) != 0}, random);
    for (int call = 0; call < 2; ++call) {
      const std::vector<int>& o = order.next(data);
      if (static_cast<int>(o.size()) != data.count) std::abort();
      std::vector<char> seen(static_cast<size_t>(data.count), 0);
      for (int i : o) {
        if (i < 0 || i >= data.count) std::abort();
        // Both shuffles draw with replacement, and class redistribution
        // presents a pattern as often as its chunks take it; otherwise each
        // sub-pattern comes once.
        if (mode != 3 && !data.redistribution && seen[static_cast<size_t>(i)]++) std::abort();
      }
    }
  }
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
  check_sub_patterns(set);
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

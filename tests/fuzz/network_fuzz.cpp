// libFuzzer entry for the .net reader: whatever it accepts must be writable
// (or refused by the writer's line-length check), and what it writes must be
// accepted again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "formats/error.h"
#include "formats/network_file.h"

namespace {

bool fits(int v, int width) { return std::to_string(v).size() <= static_cast<size_t>(width); }

// Outputs SNNS itself cannot read back (FORMATS.md P4, §2.12, P13): negative
// subnet rows, time-delay fields wider than the reader's field widths, and
// the empty name line "network name : ".
bool readable_by_snns(const snns::NetworkFile& net) {
  if (net.name && net.name->empty()) return false;
  for (const snns::Unit& u : net.units)
    if (u.subnet < 0) return false;
  if (net.learning_function == "TimeDelayBackprop") {
    if (net.units.size() > 9999) return false;
    for (const snns::Unit& u : net.units) {
      const snns::TimeDelay& t = u.time_delay;
      if (!fits(t.lln, 4) || !fits(t.lun, 4) || !fits(t.toff, 5) || !fits(t.soff, 5) || !fits(t.ctype, 6)) return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  snns::NetworkFile net;
  try {
    net = snns::read_network_file(text, "fuzz.net");
  } catch (const snns::FileError&) {
    return 0;
  }
  std::string out;
  try {
    out = snns::write_network_file(net, "Thu Jan  1 00:00:00 1970");
  } catch (const snns::NetworkSaveError&) {
    return 0;
  }
  if (!readable_by_snns(net)) return 0;
  try {
    snns::read_network_file(out, "rewritten.net");
  } catch (const snns::FileError&) {
    std::abort();  // our own output must load again
  }
  return 0;
}

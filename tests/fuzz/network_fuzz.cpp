// libFuzzer entry for the .net reader: whatever it accepts must be writable
// (or refused by the writer's line-length check), and what it writes must be
// accepted again and, in the --keep-order layout (snns-fmt --keep-order),
// written back to the same text: bytes -> read -> write -> read -> write
// gives the same second and third text. The default layout reverses the
// link lists on every load+save (FORMATS.md §2.15), so only keep-order is
// idempotent after one pass.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "formats/error.h"
#include "formats/network_file.h"

namespace {

const char* const kDate = "Thu Jan  1 00:00:00 1970";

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

// As snns-fmt --keep-order saves a loaded net.
std::string write_keep_order(snns::NetworkFile net) {
  snns::reverse_list_order(net);
  return snns::write_network_file(net, kDate);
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
  std::string first;
  try {
    first = write_keep_order(net);
  } catch (const snns::NetworkSaveError&) {
    return 0;
  }
  if (!readable_by_snns(net)) return 0;
  try {
    // Our own output must load again, save again (the same widths), and
    // give the same text.
    if (write_keep_order(snns::read_network_file(first, "rewritten.net")) != first) std::abort();
  } catch (const snns::FileError&) {
    std::abort();
  } catch (const snns::NetworkSaveError&) {
    std::abort();
  }
  return 0;
}

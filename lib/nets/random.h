#pragma once
// The C library's 48-bit linear congruential generator (drand48 family), as
// SNNS draws from it (shared/snns/ELMAN.md §10). Our own state, so results do
// not depend on anything else in the process calling drand48.
#include <cstdint>

namespace nets {

class Drand48 {
 public:
  // Like srand48(seed): only the low 32 bits of the seed are used.
  explicit Drand48(long seed = 0) { seed48(seed); }
  void seed48(long seed) { x_ = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed)) << 16) | 0x330Eu; }
  double drand48() { return static_cast<double>(next()) / 281474976710656.0; }
  long lrand48() { return static_cast<long>(next() >> 17); }

 private:
  std::uint64_t next() {
    x_ = (0x5DEECE66Dull * x_ + 0xBu) & 0xFFFFFFFFFFFFull;
    return x_;
  }
  std::uint64_t x_ = 0;
};

}  // namespace nets

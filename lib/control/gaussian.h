#pragma once
// Seeded Gaussian noise with a fixed mapping from the 64-bit Mersenne
// Twister (Box-Muller), so a seed gives the same numbers with any standard
// library (std::normal_distribution's algorithm is implementation-defined).
#include <cmath>
#include <cstdint>
#include <random>

namespace control {

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  // One draw from N(0, 1).
  double operator()() {
    const double u1 = ((rng_() >> 11) + 1) * 0x1.0p-53, u2 = (rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2);
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace control

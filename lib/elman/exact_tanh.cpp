#include "lib/elman/exact_tanh.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace elman {
namespace {

constexpr int kLanes = 8;

// tanh(|x|) in double, relative error well below 1e-14, written so that the
// compiler can evaluate a whole lane array with vector instructions.
void tanh_lanes(const double* ax, double* t) {
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 6.93147180369123816490e-01,
                   kLn2Lo = 1.90821492927058770002e-10, kRound = 6755399441055744.0;  // 1.5 * 2^52
  for (int i = 0; i < kLanes; ++i) {
    const double a = ax[i] > 20.0 ? 20.0 : ax[i];
    // exp(2a) = 2^k * exp(r), |r| <= ln2/2, by a degree-13 Taylor polynomial.
    const double y = 2.0 * a;
    const double kr = (y * kLog2e + kRound) - kRound;
    const double r = (y - kr * kLn2Hi) - kr * kLn2Lo;
    double p = 1.0 / 6227020800.0;
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    std::int64_t k = static_cast<std::int64_t>(kr);
    std::uint64_t bits = static_cast<std::uint64_t>(k + 1023) << 52;
    double scale;
    std::memcpy(&scale, &bits, sizeof scale);
    const double e = p * scale;
    const double big = 1.0 - 2.0 / (e + 1.0);
    // Small |x|: the odd series avoids the cancellation in 1 - 2/(e+1).
    const double x2 = a * a;
    const double small =
        a * (1.0 + x2 * (-1.0 / 3 + x2 * (2.0 / 15 + x2 * (-17.0 / 315 + x2 * (62.0 / 2835 + x2 * (-1382.0 / 155925 +
             x2 * (21844.0 / 6081075 + x2 * (-929569.0 / 638512875))))))));
    t[i] = a < 0.0625 ? small : big;
  }
}

// Whether rounding t to float is decided with a margin of 2^12 double ulps
// (t is positive and normal as a float, or we say no).
bool decided(double t) {
  if (!(t >= 1e-30)) return false;
  std::uint64_t b;
  std::memcpy(&b, &t, sizeof b);
  const std::int64_t low = static_cast<std::int64_t>(b & ((1ull << 29) - 1));
  const std::int64_t from_half = low - (1ll << 28);
  return from_half > 4096 || from_half < -4096;
}

}  // namespace

void exact_tanh(const float* in, float* out, int n) {
  double ax[kLanes], t[kLanes];
  for (int base = 0; base < n; base += kLanes) {
    const int m = n - base < kLanes ? n - base : kLanes;
    for (int i = 0; i < kLanes; ++i) ax[i] = i < m ? std::fabs(static_cast<double>(in[base + i])) : 0.0;
    tanh_lanes(ax, t);
    for (int i = 0; i < m; ++i) {
      const float x = in[base + i];
      if (ax[i] >= 20.0) {
        out[base + i] = std::signbit(x) ? -1.0f : 1.0f;  // tanh rounds to exactly 1 in double there
      } else if (decided(t[i])) {
        const float f = static_cast<float>(t[i]);
        out[base + i] = std::signbit(x) ? -f : f;
      } else {
        out[base + i] = static_cast<float>(std::tanh(static_cast<double>(x)));
      }
    }
  }
}

}  // namespace elman

#include "lib/elman/exact_tanh.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace elman {
namespace {

constexpr int kLanes = 2;  // one SSE2 register of doubles

constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 6.93147180369123816490e-01,
                 kLn2Lo = 1.90821492927058770002e-10, kRound = 6755399441055744.0;  // 1.5 * 2^52
constexpr double kExp[14] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                             1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,     1.0 / 720.0,
                             1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,        0.5,
                             1.0,                1.0};
constexpr double kOdd[8] = {-929569.0 / 638512875, 21844.0 / 6081075, -1382.0 / 155925, 62.0 / 2835,
                            -17.0 / 315,           2.0 / 15,          -1.0 / 3,         1.0};

// tanh(|x|) in double for |x| < 20, relative error well below 1e-14:
// exp(2a) = 2^k * exp(r), |r| <= ln2/2, by a degree-13 Taylor polynomial,
// then 1 - 2/(exp(2a) + 1); for a < 1/16 the odd series instead (no
// cancellation). Vector code where SSE2 is there (always on x86-64).
#if defined(__SSE2__)
void tanh_lanes(const double* ax, double* t) {
  const __m128d twenty = _mm_set1_pd(20.0), round = _mm_set1_pd(kRound);
  const __m128i round_bits = _mm_castpd_si128(round), bias = _mm_set1_epi64x(1023);
  for (int i = 0; i < kLanes; i += 2) {
    const __m128d a = _mm_min_pd(_mm_loadu_pd(ax + i), twenty);
    const __m128d y = _mm_add_pd(a, a);
    const __m128d v = _mm_add_pd(_mm_mul_pd(y, _mm_set1_pd(kLog2e)), round);
    const __m128d kr = _mm_sub_pd(v, round);
    const __m128d r = _mm_sub_pd(_mm_sub_pd(y, _mm_mul_pd(kr, _mm_set1_pd(kLn2Hi))), _mm_mul_pd(kr, _mm_set1_pd(kLn2Lo)));
    __m128d q = _mm_set1_pd(kExp[0]);
    for (int c = 1; c < 14; ++c) q = _mm_add_pd(_mm_mul_pd(q, r), _mm_set1_pd(kExp[c]));
    const __m128i k = _mm_sub_epi64(_mm_castpd_si128(v), round_bits);
    const __m128d scale = _mm_castsi128_pd(_mm_slli_epi64(_mm_add_epi64(k, bias), 52));
    const __m128d e = _mm_mul_pd(q, scale);
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d big = _mm_sub_pd(one, _mm_div_pd(_mm_set1_pd(2.0), _mm_add_pd(e, one)));
    const __m128d x2 = _mm_mul_pd(a, a);
    __m128d s = _mm_set1_pd(kOdd[0]);
    for (int c = 1; c < 8; ++c) s = _mm_add_pd(_mm_mul_pd(s, x2), _mm_set1_pd(kOdd[c]));
    const __m128d small = _mm_mul_pd(a, s);
    const __m128d use_small = _mm_cmplt_pd(a, _mm_set1_pd(0.0625));
    _mm_storeu_pd(t + i, _mm_or_pd(_mm_and_pd(use_small, small), _mm_andnot_pd(use_small, big)));
  }
}
#else
void tanh_lanes(const double* ax, double* t) {
  for (int i = 0; i < kLanes; ++i) {
    const double a = ax[i] < 20.0 ? ax[i] : 20.0;
    const double y = 2.0 * a;
    const double v = y * kLog2e + kRound;
    const double kr = v - kRound;
    const double r = (y - kr * kLn2Hi) - kr * kLn2Lo;
    double q = kExp[0];
    for (int c = 1; c < 14; ++c) q = q * r + kExp[c];
    const double e = std::ldexp(q, static_cast<int>(kr));
    const double x2 = a * a;
    double s = kOdd[0];
    for (int c = 1; c < 8; ++c) s = s * x2 + kOdd[c];
    t[i] = a < 0.0625 ? a * s : 1.0 - 2.0 / (e + 1.0);
  }
}
#endif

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
      } else if (ax[i] < 20.0 && decided(t[i])) {
        const float f = static_cast<float>(t[i]);
        out[base + i] = std::signbit(x) ? -f : f;
      } else {
        out[base + i] = static_cast<float>(std::tanh(static_cast<double>(x)));
      }
    }
  }
}

}  // namespace elman

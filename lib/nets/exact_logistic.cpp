#include "lib/nets/exact_logistic.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <immintrin.h>

#include "lib/nets/arith.h"

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace nets {
namespace exact_logistic_detail {

// exp(x) = 2^m * 2^(j/16) * exp(r), x = (16 m + j) ln2/16 + r, |r| <= ln2/32.
// Sixteen table entries fit two vectors: a permutation looks them up (a
// gather costs more).
constexpr int kSteps = 16;
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
constexpr double kInvStep = 23.083120654223414;  // 16 / ln 2 (only picks the step)
// ln2/16 in two parts (Cody and Waite): the high part has 32 significant
// bits, so n * kStepHi is exact for |n| < 2^21; the low part is the rest,
// from the long double ln 2.
constexpr long double kLn2 = 0.693147180559945309417232121458176568L;
constexpr double kStepHi = 2977044471.0 / 68719476736.0;  // floor(ln2/16 * 2^36) / 2^36, exact
constexpr double kStepLo = static_cast<double>(kLn2 / 16 - kStepHi);
// Taylor coefficients of exp(r); for |r| <= ln2/32 the first omitted term
// (r^8/8!) is under 2e-18.
constexpr double kC2 = 1.0 / 2, kC3 = 1.0 / 6, kC4 = 1.0 / 24, kC5 = 1.0 / 120, kC6 = 1.0 / 720, kC7 = 1.0 / 5040;
// The table is within 1 ulp, the series and its Horner steps about 4: some
// 5e-16 relative in all; the margin is 200 times that.
constexpr double kMargin = 1e-13;

inline const std::array<double, kSteps>& powers() {
  static const std::array<double, kSteps> t = [] {
    std::array<double, kSteps> v{};
    for (int j = 0; j < kSteps; ++j) v[j] = static_cast<double>(std::exp2(static_cast<long double>(j) / kSteps));
    return v;
  }();
  return t;
}

#define NETS_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl"), always_inline)) inline

// exp(x) for x in [-88, 88.72] (SNNS's guards take the rest), 8 lanes.
NETS_AVX512 __m512d exp8(__m512d x) {
  const __m512d magic = _mm512_set1_pd(kRound);
  const __m512d shifted = _mm512_add_pd(_mm512_mul_pd(x, _mm512_set1_pd(kInvStep)), magic);
  const __m512d n = _mm512_sub_pd(shifted, magic);
  const __m512i ni = _mm512_sub_epi64(_mm512_castpd_si512(shifted), _mm512_castpd_si512(magic));
  const __m512d r = _mm512_sub_pd(_mm512_sub_pd(x, _mm512_mul_pd(n, _mm512_set1_pd(kStepHi))),
                                  _mm512_mul_pd(n, _mm512_set1_pd(kStepLo)));
  __m512d p = _mm512_set1_pd(kC7);
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kC6));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kC5));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kC4));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kC3));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kC2));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(1.0));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(1.0));
  const __m512i j = _mm512_and_si512(ni, _mm512_set1_epi64(kSteps - 1));
  const __m512i m = _mm512_srai_epi64(ni, 4);  // floor(n / 16)
  const __m512d scale = _mm512_castsi512_pd(_mm512_slli_epi64(_mm512_add_epi64(m, _mm512_set1_epi64(1023)), 52));
  const __m512d t = _mm512_permutex2var_pd(_mm512_loadu_pd(powers().data()), j, _mm512_loadu_pd(powers().data() + 8));
  return _mm512_mul_pd(_mm512_mul_pd(t, p), scale);  // the scale is a power of two: exact
}

// (float)exp(x) on 8 lanes, with SNNS's guards; `ok` gets the lanes whose
// value is certain.
NETS_AVX512 __m256 exp8_float(__m512d x, __mmask8& ok) {
  const __mmask8 high = _mm512_cmp_pd_mask(x, _mm512_set1_pd(88.72), _CMP_GT_OQ);
  const __mmask8 low = _mm512_cmp_pd_mask(x, _mm512_set1_pd(-88.0), _CMP_LT_OQ);
  const __m512d clamped = _mm512_min_pd(_mm512_max_pd(x, _mm512_set1_pd(-88.0)), _mm512_set1_pd(88.72));
  const __m512d e = exp8(clamped);
  const __m256 below = _mm512_cvtpd_ps(_mm512_mul_pd(e, _mm512_set1_pd(1.0 - kMargin)));
  const __m256 above = _mm512_cvtpd_ps(_mm512_mul_pd(e, _mm512_set1_pd(1.0 + kMargin)));
  // Rounding is monotonic: where both ends round alike, so does the exact exp.
  // Not a number: min and max gave a number, libm is asked.
  ok = static_cast<__mmask8>((_mm256_cmp_ps_mask(below, above, _CMP_EQ_OQ) | high | low) &
                             _mm512_cmp_pd_mask(x, x, _CMP_ORD_Q));
  __m256 v = _mm256_mask_blend_ps(high, below, _mm256_set1_ps(3.40282347e38f));
  return _mm256_mask_blend_ps(low, v, _mm256_setzero_ps());
}

// 1 / (1 + e) in double, rounded to float.
NETS_AVX512 __m256 logistic_from_exp(__m256 e) {
  const __m512d one = _mm512_set1_pd(1.0);
  return _mm512_cvtpd_ps(_mm512_div_pd(one, _mm512_add_pd(one, _mm512_cvtps_pd(e))));
}

// One bias per unit (Bias = const float*) or one for all (Bias = float).
NETS_AVX512 __m512 bias_lanes(const float* bias, int begin, __mmask16 lanes) {
  return _mm512_maskz_loadu_ps(lanes, bias + begin);
}
NETS_AVX512 __m512 bias_lanes(float bias, int, __mmask16) { return _mm512_set1_ps(bias); }
inline float bias_at(const float* bias, int i) { return bias[i]; }
inline float bias_at(float bias, int) { return bias; }

template <class Bias>
NETS_AVX512 void logistic_avx512(const float* net, Bias bias, float* act, int n) {
  for (int begin = 0; begin < n; begin += 16) {
    const __mmask16 lanes = static_cast<__mmask16>(n - begin >= 16 ? 0xffff : (1u << (n - begin)) - 1);
    const __m512 s = _mm512_maskz_loadu_ps(lanes, net + begin);
    const __m512 b = bias_lanes(bias, begin, lanes);
    const __m512 a = _mm512_sub_ps(_mm512_xor_ps(s, _mm512_set1_ps(-0.0f)), b);  // (-net) - bias
    __mmask8 ok_lo, ok_hi;
    const __m256 e_lo = exp8_float(_mm512_cvtps_pd(_mm512_castps512_ps256(a)), ok_lo);
    const __m256 e_hi = exp8_float(_mm512_cvtps_pd(_mm512_extractf32x8_ps(a, 1)), ok_hi);
    alignas(64) float out[16];
    _mm256_store_ps(out, logistic_from_exp(e_lo));
    _mm256_store_ps(out + 8, logistic_from_exp(e_hi));
    unsigned redo = ~(static_cast<unsigned>(ok_lo) | static_cast<unsigned>(ok_hi) << 8) & lanes;
    for (int i = 0; redo; ++i, redo >>= 1)
      if (redo & 1) out[i] = logistic(net[begin + i], bias_at(bias, begin + i));
    _mm512_mask_storeu_ps(act + begin, lanes, _mm512_load_ps(out));
  }
}

__attribute__((target("avx512f,avx512dq,avx512vl"))) void logistic_units_avx512(const float* net, const float* bias,
                                                                        float* act, int n) {
  logistic_avx512(net, bias, act, n);
}
__attribute__((target("avx512f,avx512dq,avx512vl"))) void logistic_row_avx512(const float* net, float bias, float* act,
                                                                      int n) {
  logistic_avx512(net, bias, act, n);
}

bool cpu_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl");
  return yes;
}

#undef NETS_AVX512

}  // namespace exact_logistic_detail

void logistic_exact(const float* net, const float* bias, float* act, int n) {
  if (exact_logistic_detail::cpu_avx512()) exact_logistic_detail::logistic_units_avx512(net, bias, act, n);
  else logistic_exact_portable(net, bias, act, n);
}

void logistic_exact(const float* net, float bias, float* act, int n) {
  if (exact_logistic_detail::cpu_avx512()) exact_logistic_detail::logistic_row_avx512(net, bias, act, n);
  else logistic_exact_portable(net, bias, act, n);
}

void logistic_exact_avx512(const float* net, const float* bias, float* act, int n) {
  exact_logistic_detail::logistic_units_avx512(net, bias, act, n);
}

void logistic_exact_avx512(const float* net, float bias, float* act, int n) {
  exact_logistic_detail::logistic_row_avx512(net, bias, act, n);
}

void logistic_exact_portable(const float* net, const float* bias, float* act, int n) {
  for (int i = 0; i < n; ++i) act[i] = logistic(net[i], bias[i]);
}

void logistic_exact_portable(const float* net, float bias, float* act, int n) {
  for (int i = 0; i < n; ++i) act[i] = logistic(net[i], bias);
}

}  // namespace nets

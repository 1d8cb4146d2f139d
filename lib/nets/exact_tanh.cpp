#include "lib/nets/exact_tanh.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <immintrin.h>

#include "lib/nets/exact_tanh_avx512.h"
#include "lib/nets/tanh_table.h"

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace nets {
namespace {

constexpr int kLanes = 4;  // one group; fixed so the loops vectorise
using namespace tanh_grid;

// |x| = h + l with h on the grid and |l| <= 1/64:
//   tanh(h + l) = (T + U) / (1 + T U),  T = tanh(h), U = tanh(l).
// T is within 2 ulp, U within 2 ulp; T + U loses at most a factor 3 of that
// (|U| <= T/2 unless h = 0, where T = 0), 1 + TU, the division and the rest
// add about 4 ulp: about 10 ulp, 2.2e-15 relative, in all.
void group(const float* x, float* y, int* ok) {
  const double* tab = table().data();
  double t[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const double v = std::fabs(static_cast<double>(x[i]));
    const double a = v < kLimit ? v : kLimit;  // and NaN -> kLimit (caught below)
    const int k = static_cast<int>(a * kGrid + 0.5);
    const double l = a - k / kGrid;  // exact
    const double l2 = l * l;
    double q = kC9;
    q = q * l2 + kC7;
    q = q * l2 + kC5;
    q = q * l2 + kC3;
    const double u = l + l * (l2 * q);
    const double h = tab[k];
    t[i] = (h + u) / (1.0 + h * u);
  }
  // Rounding is monotonic: when t(1 - m) and t(1 + m) round to the same
  // float, so does everything between them, the exact tanh included.
  // (Also true for t = 0, i.e. x = ±0.)
  for (int i = 0; i < kLanes; ++i) {
    const float below = static_cast<float>(t[i] * (1.0 - kMargin));
    const float above = static_cast<float>(t[i] * (1.0 + kMargin));
    ok[i] = (below == above) & (x[i] == x[i]);
    y[i] = std::copysign(below, x[i]);
  }
}

// The same arithmetic on four lanes with AVX2 (plain IEEE double lanes, no
// FMA: every rounding as above). Lanes beyond `count` are neither read nor
// written. Returns the lanes that need std::tanh (left as they are in y).
__attribute__((target("avx2"))) int group_avx2(const float* x, float* y, int count) {
  const __m128i lanes = _mm_cmpgt_epi32(_mm_set1_epi32(count), _mm_setr_epi32(0, 1, 2, 3));
  const __m128 xf = _mm_maskload_ps(x, lanes);
  const __m128 sign = _mm_set1_ps(-0.0f);
  const __m256d v = _mm256_cvtps_pd(_mm_andnot_ps(sign, xf));
  const __m256d a = _mm256_min_pd(v, _mm256_set1_pd(kLimit));  // NaN -> kLimit (caught below)
  // Rounded to the grid by adding 1.5 * 2^52 (the integer k lands in the low
  // bits): shorter than converting to int and back.
  const __m256d magic = _mm256_set1_pd(kRound);
  const __m256d shifted = _mm256_add_pd(_mm256_mul_pd(a, _mm256_set1_pd(kGrid)), magic);
  const __m256i k = _mm256_sub_epi64(_mm256_castpd_si256(shifted), _mm256_castpd_si256(magic));
  const __m256d l = _mm256_sub_pd(a, _mm256_mul_pd(_mm256_sub_pd(shifted, magic), _mm256_set1_pd(1.0 / kGrid)));
  const __m256d l2 = _mm256_mul_pd(l, l);
  // The series by Estrin's scheme (shorter dependency chain than Horner's).
  const __m256d l4 = _mm256_mul_pd(l2, l2);
  const __m256d lo = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(kC5), l2), _mm256_set1_pd(kC3));
  const __m256d hi = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(kC9), l2), _mm256_set1_pd(kC7));
  const __m256d q = _mm256_add_pd(lo, _mm256_mul_pd(hi, l4));
  const __m256d u = _mm256_add_pd(l, _mm256_mul_pd(l, _mm256_mul_pd(l2, q)));
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  const __m256d h = _mm256_mask_i64gather_pd(_mm256_setzero_pd(), table().data(), k, all, 8);
  const __m256d t = _mm256_div_pd(_mm256_add_pd(h, u), _mm256_add_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(h, u)));
  const __m128 below = _mm256_cvtpd_ps(_mm256_mul_pd(t, _mm256_set1_pd(1.0 - kMargin)));
  const __m128 above = _mm256_cvtpd_ps(_mm256_mul_pd(t, _mm256_set1_pd(1.0 + kMargin)));
  const __m128 ok = _mm_and_ps(_mm_cmpeq_ps(below, above), _mm_cmpord_ps(xf, xf));
  const __m128 done = _mm_and_ps(ok, _mm_castsi128_ps(lanes));
  const __m128 value = _mm_or_ps(below, _mm_and_ps(sign, xf));  // t >= 0: copysign is an or
  // The lanes not done keep x (x may be y, and they still need it). A plain
  // store where possible: a masked one delays the loads that follow.
  if (count >= kLanes) _mm_storeu_ps(y, _mm_blendv_ps(xf, value, done));
  else _mm_maskstore_ps(y, _mm_castps_si128(done), value);
  return ~_mm_movemask_ps(done) & _mm_movemask_ps(_mm_castsi128_ps(lanes));
}

// Sixteen lanes at a time; x may be y.
__attribute__((target("avx512f,avx512dq"))) void exact_avx512(const float* x, float* y, int n) {
  for (int begin = 0; begin < n; begin += 16) {
    const __mmask16 lanes = static_cast<__mmask16>(n - begin >= 16 ? 0xffff : (1u << (n - begin)) - 1);
    alignas(64) float in[16];
    const __m512 xv = _mm512_maskz_loadu_ps(lanes, x + begin);
    _mm512_store_ps(in, xv);
    __mmask16 redo;
    alignas(64) float out[16];
    _mm512_store_ps(out, tanh16_exact(xv, redo));
    redo &= lanes;
    for (int i = 0; redo; ++i, redo >>= 1)
      if (redo & 1) out[i] = static_cast<float>(std::tanh(static_cast<double>(in[i])));
    _mm512_mask_storeu_ps(y + begin, lanes, _mm512_load_ps(out));
  }
}

}  // namespace

void tanh_exact(const float* x, float* y, int n) {
  static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"),
                    avx2 = __builtin_cpu_supports("avx2");
  if (avx512) exact_avx512(x, y, n);
  else if (avx2) tanh_exact_avx2(x, y, n);
  else tanh_exact_portable(x, y, n);
}

void tanh_exact_avx512(const float* x, float* y, int n) { exact_avx512(x, y, n); }

void tanh_exact_avx2(const float* x, float* y, int n) {
  for (int begin = 0; begin < n; begin += kLanes) {
    const int redo = group_avx2(x + begin, y + begin, n - begin);
    if (redo)
      for (int i = 0; i < kLanes; ++i)
        if (redo >> i & 1) y[begin + i] = static_cast<float>(std::tanh(static_cast<double>(x[begin + i])));
  }
}

void tanh_exact_portable(const float* x, float* y, int n) {
  float in[kLanes], out[kLanes];
  int ok[kLanes];
  for (int begin = 0; begin < n; begin += kLanes) {
    const int count = n - begin < kLanes ? n - begin : kLanes;
    std::memset(in, 0, sizeof in);
    std::memcpy(in, x + begin, sizeof(float) * count);
    group(in, out, ok);
    for (int i = 0; i < count; ++i)
      if (!ok[i]) out[i] = static_cast<float>(std::tanh(static_cast<double>(in[i])));
    std::memcpy(y + begin, out, sizeof(float) * count);
  }
}

}  // namespace nets

#pragma once
// The exact tanh's arithmetic (exact_tanh.cpp) on 16 float lanes with
// AVX-512, inlined into the kernels that call it: tanh_exact_avx512 and the
// recurrence (recurrence.cpp). Include only where the caller is compiled
// for AVX-512F/DQ through a target attribute, and run only where
// recurrence_supported() says the CPU has them.
#include <immintrin.h>

#include "lib/nets/tanh_table.h"

#define ELMAN_AVX512_INLINE __attribute__((target("avx512f,avx512dq"), always_inline)) inline

namespace nets::tanh_grid {

// |x| ≥ 0 (NaN allowed) → tanh(|x|) in double, tanh_exact's arithmetic on 8 lanes.
ELMAN_AVX512_INLINE __m512d tanh_abs(__m512d v) {
  const __m512d a = _mm512_min_pd(v, _mm512_set1_pd(kLimit));  // NaN -> kLimit (caught by the caller)
  const __m512d magic = _mm512_set1_pd(kRound);
  const __m512d shifted = _mm512_add_pd(_mm512_mul_pd(a, _mm512_set1_pd(kGrid)), magic);
  const __m512i k = _mm512_sub_epi64(_mm512_castpd_si512(shifted), _mm512_castpd_si512(magic));
  const __m512d l = _mm512_sub_pd(a, _mm512_mul_pd(_mm512_sub_pd(shifted, magic), _mm512_set1_pd(1.0 / kGrid)));
  const __m512d l2 = _mm512_mul_pd(l, l);
  const __m512d l4 = _mm512_mul_pd(l2, l2);
  const __m512d lo = _mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(kC5), l2), _mm512_set1_pd(kC3));
  const __m512d hi = _mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(kC9), l2), _mm512_set1_pd(kC7));
  const __m512d q = _mm512_add_pd(lo, _mm512_mul_pd(hi, l4));
  const __m512d u = _mm512_add_pd(l, _mm512_mul_pd(l, _mm512_mul_pd(l2, q)));
  const __m512d h = _mm512_i64gather_pd(k, table().data(), 8);
  return _mm512_div_pd(_mm512_add_pd(h, u), _mm512_add_pd(_mm512_set1_pd(1.0), _mm512_mul_pd(h, u)));
}

ELMAN_AVX512_INLINE __m512 join(__m256 lo, __m256 hi) {
  return _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
}

// (float)tanh((double)x) on 16 lanes; `redo` gets the lanes that need libm
// (near a float midpoint, or NaN), whose result lanes are not valid.
ELMAN_AVX512_INLINE __m512 tanh16_exact(__m512 x, __mmask16& redo) {
  const __m512 sign = _mm512_set1_ps(-0.0f);
  const __m512 ax = _mm512_andnot_ps(sign, x);
  const __m512d t_lo = tanh_abs(_mm512_cvtps_pd(_mm512_castps512_ps256(ax)));
  const __m512d t_hi = tanh_abs(_mm512_cvtps_pd(_mm512_extractf32x8_ps(ax, 1)));
  const __m512d below_f = _mm512_set1_pd(1.0 - kMargin), above_f = _mm512_set1_pd(1.0 + kMargin);
  const __m512 below =
      join(_mm512_cvtpd_ps(_mm512_mul_pd(t_lo, below_f)), _mm512_cvtpd_ps(_mm512_mul_pd(t_hi, below_f)));
  const __m512 above =
      join(_mm512_cvtpd_ps(_mm512_mul_pd(t_lo, above_f)), _mm512_cvtpd_ps(_mm512_mul_pd(t_hi, above_f)));
  // Rounding is monotonic: where both ends round alike, so does the exact tanh.
  const __mmask16 ok = _mm512_cmp_ps_mask(below, above, _CMP_EQ_OQ) & _mm512_cmp_ps_mask(x, x, _CMP_ORD_Q);
  redo = static_cast<__mmask16>(~ok);
  return _mm512_or_ps(below, _mm512_and_ps(sign, x));  // tanh(|x|) >= 0: copysign is an or
}

}  // namespace nets::tanh_grid

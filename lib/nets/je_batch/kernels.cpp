#include "lib/nets/je_batch/kernels.h"

#include <cmath>
#include <immintrin.h>

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace nets::je_batch {
namespace {

using Float8 = float __attribute__((vector_size(32)));
using Float16 = float __attribute__((vector_size(64)));

// Exact slope sums of one block over patterns begin..end, each in pattern
// order: t[r][j] = t[r][j] + (-delta_r[p]) * x[p][j]. The accumulators of
// RB units × JV vectors of sources stay in registers for the whole chunk.
// The vectors are plain IEEE float lanes (no FMA), so the vector width does
// not change a single rounding.
template <typename V, int RB, int JV>
inline __attribute__((always_inline)) void slope_tile(float* t, int stride, const float* const* delta, int delta_stride,
                                                      const float* x, int x_stride, int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  V acc[RB][JV];
  for (int r = 0; r < RB; ++r)
    for (int v = 0; v < JV; ++v) std::memcpy(&acc[r][v], t + r * stride + v * W, sizeof(V));
  const float* row = x + static_cast<size_t>(begin) * x_stride;
  for (int p = begin; p < end; ++p, row += x_stride) {
    V xs[JV];
    for (int v = 0; v < JV; ++v) std::memcpy(&xs[v], row + v * W, sizeof(V));
    for (int r = 0; r < RB; ++r) {
      // m - (+0) is m in every lane, -0 included: a plain broadcast.
      const V nd = -delta[r][static_cast<size_t>(p) * delta_stride] - V{};
      for (int v = 0; v < JV; ++v) acc[r][v] = acc[r][v] + nd * xs[v];
    }
  }
  for (int r = 0; r < RB; ++r)
    for (int v = 0; v < JV; ++v) std::memcpy(t + r * stride + v * W, &acc[r][v], sizeof(V));
}

template <typename V, int RB>
inline __attribute__((always_inline)) void slope_rows(float* t, int stride, const float* const* delta, int delta_stride,
                                                      const float* x, int x_stride, int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  int j = 0;
  for (; j + 2 * W <= stride; j += 2 * W)
    slope_tile<V, RB, 2>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  if constexpr (W == 16) {
    // stride is a multiple of 8 only
    if (j + W <= stride) slope_tile<V, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end), j += W;
    if (j < stride) slope_tile<Float8, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  } else {
    if (j < stride) slope_tile<V, RB, 1>(t + j, stride, delta, delta_stride, x + j, x_stride, begin, end);
  }
}

// stride: a multiple of 8.
template <typename V>
inline __attribute__((always_inline)) void slope_block(float* t, int units, int stride, const float* const* delta,
                                                       int delta_stride, const float* x, int x_stride, int begin,
                                                       int end) {
  int r = 0;
  for (; r + 4 <= units; r += 4)
    slope_rows<V, 4>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end);
  switch (units - r) {
    case 3: slope_rows<V, 3>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    case 2: slope_rows<V, 2>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    case 1: slope_rows<V, 1>(t + r * stride, stride, delta + r, delta_stride, x, x_stride, begin, end); break;
    default: break;
  }
}

void slope_block_sse(float* t, int units, int stride, const float* const* delta, int delta_stride, const float* x,
                     int x_stride, int begin, int end) {
  slope_block<Float4>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// AVX2 only widens the lanes; chosen at run time where the CPU has it.
__attribute__((target("avx2"))) void slope_block_avx2(float* t, int units, int stride, const float* const* delta,
                                                      int delta_stride, const float* x, int x_stride, int begin,
                                                      int end) {
  slope_block<Float8>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// out[p] = (((0 + w[0] rows[0][p]) + w[1] rows[1][p]) + ...) for p in begin..end:
// a sum in the order of the rows, kept in a register, vectorised across patterns.
template <typename V>
inline __attribute__((always_inline)) void weighted_rows(const float* const* rows, const float* w, int m, float* out,
                                                         int begin, int end) {
  constexpr int W = sizeof(V) / sizeof(float);
  int p = begin;
  for (; p + W <= end; p += W) {
    V a = {};
    for (int i = 0; i < m; ++i) {
      V r;
      std::memcpy(&r, rows[i] + p, sizeof r);
      a = a + w[i] * r;
    }
    std::memcpy(out + p, &a, sizeof a);
  }
  for (; p < end; ++p) {
    float a = 0.0f;
    for (int i = 0; i < m; ++i) a = a + w[i] * rows[i][p];
    out[p] = a;
  }
}

void weighted_rows_sse(const float* const* rows, const float* w, int m, float* out, int begin, int end) {
  weighted_rows<Float4>(rows, w, m, out, begin, end);
}

__attribute__((target("avx2"))) void weighted_rows_avx2(const float* const* rows, const float* w, int m, float* out,
                                                        int begin, int end) {
  weighted_rows<Float8>(rows, w, m, out, begin, end);
}

__attribute__((target("avx512f"))) void weighted_rows_avx512(const float* const* rows, const float* w, int m,
                                                              float* out, int begin, int end) {
  weighted_rows<Float16>(rows, w, m, out, begin, end);
}


__attribute__((target("avx512f"))) void slope_block_avx512(float* t, int units, int stride, const float* const* delta,
                                                           int delta_stride, const float* x, int x_stride, int begin,
                                                           int end) {
  slope_block<Float16>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

// Fast mode: the same kernels with fused multiply-adds (one rounding per
// term instead of two, half the operations).
__attribute__((target("avx512f,fma"), optimize("fp-contract=fast"))) void fused_slopes(
    float* t, int units, int stride, const float* const* delta, int delta_stride, const float* x, int x_stride,
    int begin, int end) {
  slope_block<Float16>(t, units, stride, delta, delta_stride, x, x_stride, begin, end);
}

__attribute__((target("avx512f,fma"), optimize("fp-contract=fast"))) void fused_weighted_rows(
    const float* const* rows, const float* w, int m, float* out, int begin, int end) {
  weighted_rows<Float16>(rows, w, m, out, begin, end);
}


// One output's errors over patterns begin..end: d = target - out; where
// |d| > dmax, e[p] = e[p] + d d; delta = d deriv (Quickprop: d (deriv + 0.1)
// in double). Returns whether some pattern lies within the tolerance.
// Branch-free (a skipped pattern's delta is never read).
bool output_errors_portable(const float* target, size_t t_stride, const float* out, const float* deriv, float* e,
                            float* delta, unsigned char* skip, bool quickprop, float dmax, int begin, int end) {
  bool any = false;
  for (int p = begin; p < end; ++p) {
    const float d = target[p * t_stride] - out[p];
    const bool in_tolerance = std::fabs(d) <= dmax;
    skip[p] = in_tolerance;
    any = any | in_tolerance;
    const float sum = e[p] + d * d;
    e[p] = in_tolerance ? e[p] : sum;
    delta[p] = quickprop ? static_cast<float>(d * (static_cast<double>(deriv[p]) + 0.1)) : d * deriv[p];
  }
  return any;
}

// The same 16 patterns at a time, the targets gathered (without Quickprop).
__attribute__((target("avx512f"))) bool output_errors_avx512(const float* target, size_t t_stride, const float* out,
                                                              const float* deriv, float* e, float* delta,
                                                              unsigned char* skip, float dmax, int begin, int end) {
  const __m512i offsets = _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                                             _mm512_set1_epi32(static_cast<int>(t_stride)));
  const __m512 limit = _mm512_set1_ps(dmax);
  __mmask16 any = 0;
  int p = begin;
  for (; p + 16 <= end; p += 16) {
    const __m512 t = _mm512_i32gather_ps(offsets, target + static_cast<size_t>(p) * t_stride, 4);
    const __m512 d = _mm512_sub_ps(t, _mm512_loadu_ps(out + p));
    const __mmask16 in_tolerance = _mm512_cmp_ps_mask(_mm512_abs_ps(d), limit, _CMP_LE_OQ);
    any |= in_tolerance;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(skip + p),
                     _mm512_cvtepi32_epi8(_mm512_maskz_set1_epi32(in_tolerance, 1)));
    const __m512 sum = _mm512_loadu_ps(e + p);
    _mm512_storeu_ps(e + p, _mm512_mask_add_ps(sum, static_cast<__mmask16>(~in_tolerance), sum, _mm512_mul_ps(d, d)));
    _mm512_storeu_ps(delta + p, _mm512_mul_ps(d, _mm512_loadu_ps(deriv + p)));
  }
  const bool rest = output_errors_portable(target, t_stride, out, deriv, e, delta, skip, false, dmax, p, end);
  return any != 0 || rest;
}

bool output_errors_exact_avx512(const float* target, size_t t_stride, const float* out, const float* deriv, float* e,
                                float* delta, unsigned char* skip, bool quickprop, float dmax, int begin, int end) {
  if (quickprop) return output_errors_portable(target, t_stride, out, deriv, e, delta, skip, true, dmax, begin, end);
  return output_errors_avx512(target, t_stride, out, deriv, e, delta, skip, dmax, begin, end);
}

Kernels exact_for_this_cpu() {
  if (__builtin_cpu_supports("avx512f")) return {slope_block_avx512, weighted_rows_avx512, output_errors_exact_avx512};
  if (__builtin_cpu_supports("avx2")) return {slope_block_avx2, weighted_rows_avx2, output_errors_portable};
  return {slope_block_sse, weighted_rows_sse, output_errors_portable};
}

}  // namespace

const Kernels& exact_kernels() {
  static const Kernels kernels = exact_for_this_cpu();
  return kernels;
}

const Kernels& fused_kernels() {
  static const Kernels kernels = {fused_slopes, fused_weighted_rows, exact_kernels().output_errors};
  return kernels;
}

}  // namespace nets::je_batch

#pragma once
// The vector kernels of the batched engine (gradient.h), and the one
// table that picks their widest version for this CPU. Exact kernels use
// plain IEEE float lanes without FMA, so the vector width (SSE, AVX2 or
// AVX-512) changes no rounding; the fused ones are fast mode's.
#include <cstddef>
#include <cstring>

namespace nets::je_batch {

using Float4 = float __attribute__((vector_size(16)));

// The sums of a block of at most L units, kept in registers, L/4 vectors of
// four lanes, each s = s + w * x in position order. padded: [position][L],
// lanes beyond the block's units zero, so they come out 0; all L lanes of
// result are written. x[column[j]] is position j's source (x: a slope row,
// or all units' outputs with column the block's sources).
template <int L>
inline void row_sums(const float* padded, const int* column, size_t positions, const float* x, float* result) {
  constexpr int V = L / 4;
  Float4 s[V] = {};
  const float* w = padded;
  for (size_t j = 0; j < positions; ++j) {
    const float v = x[column[j]];
    for (int i = 0; i < V; ++i) {
      Float4 wi;
      std::memcpy(&wi, w + 4 * i, sizeof wi);
      s[i] = s[i] + wi * v;
    }
    w += L;
  }
  std::memcpy(result, s, sizeof s);
}

// t[r][j] = t[r][j] + (-delta[r][p * delta_stride]) * x[p * x_stride + j] for
// r < units, j < stride (a multiple of 8), p in begin..end, in pattern order.
using SlopeKernel = void (*)(float* t, int units, int stride, const float* const* delta, int delta_stride,
                             const float* x, int x_stride, int begin, int end);
// out[p] = (((0 + w[0] rows[0][p]) + w[1] rows[1][p]) + ...) for p in begin..end.
using RowsKernel = void (*)(const float* const* rows, const float* w, int m, float* out, int begin, int end);
// One output's errors over patterns begin..end: d = target - out; where
// |d| > dmax, e[p] = e[p] + d d; delta = d deriv (Quickprop: d (deriv + 0.1)
// in double); skip[p]: inside the tolerance. Returns whether any pattern is.
using ErrorsKernel = bool (*)(const float* target, size_t t_stride, const float* out, const float* deriv, float* e,
                              float* delta, unsigned char* skip, bool quickprop, float dmax, int begin, int end);

struct Kernels {
  SlopeKernel slopes;
  RowsKernel weighted_rows;
  ErrorsKernel output_errors;
};

// SNNS's roundings, in the widest lanes this CPU has (chosen once).
const Kernels& exact_kernels();
// Fast mode on AVX-512: the sums with fused multiply-adds (the errors stay exact).
const Kernels& fused_kernels();

}  // namespace nets::je_batch

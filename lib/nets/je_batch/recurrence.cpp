#include "lib/nets/je_batch/recurrence.h"

#include <immintrin.h>

#include <cmath>

#include "lib/nets/exact_tanh_avx512.h"

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace nets {
namespace {

using namespace tanh_grid;

#define AVX512 ELMAN_AVX512_INLINE

// a0 + a1 z + a2 z² + a3 z³ + a4 z⁴ by Estrin's scheme (a shorter chain than Horner's).
AVX512 __m512 estrin(__m512 z, __m512 z2, __m512 z4, float a0, float a1, float a2, float a3, float a4) {
  const __m512 lo = _mm512_fmadd_ps(_mm512_set1_ps(a1), z, _mm512_set1_ps(a0));
  const __m512 hi = _mm512_fmadd_ps(_mm512_set1_ps(a3), z, _mm512_set1_ps(a2));
  return _mm512_fmadd_ps(z4, _mm512_set1_ps(a4), _mm512_fmadd_ps(z2, hi, lo));
}

// Fast mode: x P(x²) / Q(x²) on |x| <= 8 (a least-squares rational fit,
// error under 6e-9 before rounding), ±tanh(8) beyond; NaN stays NaN.
AVX512 __m512 tanh16_fast(__m512 x) {
  const __m512 c = _mm512_max_ps(_mm512_min_ps(x, _mm512_set1_ps(8.0f)), _mm512_set1_ps(-8.0f));
  const __m512 z = _mm512_mul_ps(c, c), z2 = _mm512_mul_ps(z, z), z4 = _mm512_mul_ps(z2, z2);
  const __m512 p = estrin(z, z2, z4, 0.9999999698635057f, 0.13437992536757468f, 0.003563919615823043f,
                          2.176926768621708e-05f, 1.505592025119822e-08f);
  const __m512 q = estrin(z, z2, z4, 1.0f, 0.46771313235800466f, 0.026135117980001538f, 0.00033987899265828543f,
                          8.451345444778723e-07f);
  const __m512 y = _mm512_div_ps(_mm512_mul_ps(c, p), q);
  return _mm512_mask_mov_ps(y, _mm512_cmp_ps_mask(x, x, _CMP_UNORD_Q), x);
}

AVX512 __m512 fused_term(const float* w, __m512 x, __m512 sum) {
  return _mm512_fmadd_ps(_mm512_loadu_ps(w), x, sum);
}

AVX512 __m512 broadcast_lane(__m512 v, int lane) { return _mm512_permutexvar_ps(_mm512_set1_epi32(lane), v); }

// a0 + the sum over terms t < count of w[t] (16 lanes each) times lane
// lane[t] of x, in four chains of fused multiply-adds (fast mode).
AVX512 __m512 lane_terms(const float* w, const int* lane, int count, __m512 x, __m512 a0) {
  __m512 a1 = _mm512_setzero_ps(), a2 = a1, a3 = a1;
  int t = 0;
  for (; t + 4 <= count; t += 4) {
    a0 = fused_term(w + 16 * t, broadcast_lane(x, lane[t]), a0);
    a1 = fused_term(w + 16 * (t + 1), broadcast_lane(x, lane[t + 1]), a1);
    a2 = fused_term(w + 16 * (t + 2), broadcast_lane(x, lane[t + 2]), a2);
    a3 = fused_term(w + 16 * (t + 3), broadcast_lane(x, lane[t + 3]), a3);
  }
  for (; t < count; ++t) a0 = fused_term(w + 16 * t, broadcast_lane(x, lane[t]), a0);
  return _mm512_add_ps(_mm512_add_ps(a0, a1), _mm512_add_ps(a2, a3));
}

// 0, 1, ..., 15: every lane in order.
inline const int* lane_index() {
  static const int lanes[kRecurrenceLanes] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  return lanes;
}

// The per-pattern values that stay fixed through a call.
struct Constants {
  __m512 zero, one, bias, w0, w1;
  __m512i from0, from1;
  __mmask16 two, units, bias_lane;
  int stride, deltas;
};

AVX512 Constants constants(const Recurrence& r, int input_count) {
  Constants k;
  k.zero = _mm512_setzero_ps();
  k.one = _mm512_set1_ps(1.0f);
  k.bias = _mm512_loadu_ps(r.bias);
  k.w0 = _mm512_loadu_ps(r.w0);
  k.w1 = _mm512_loadu_ps(r.w1);
  k.from0 = _mm512_loadu_si512(r.from0);
  k.from1 = _mm512_loadu_si512(r.from1);
  k.two = static_cast<__mmask16>(r.two_links);
  k.units = static_cast<__mmask16>((1u << r.hidden) - 1);
  k.bias_lane = static_cast<__mmask16>(1u << kBiasLane);
  k.stride = record_stride(input_count, r.backward);
  k.deltas = delta_lane(input_count);
  return k;
}

// The pattern's record: outputs, the contexts its sums read, its inputs.
AVX512 void store_record(const Constants& k, float* rec, __m512 h, __m512 c, const float* in, int input_count) {
  _mm512_storeu_ps(rec, _mm512_mask_mov_ps(h, k.bias_lane, k.one));
  _mm512_storeu_ps(rec + kRecurrenceLanes, _mm512_mask_mov_ps(c, k.bias_lane, k.one));
  for (int i = 0; i < input_count; i += 16) {
    const __mmask16 m = static_cast<__mmask16>(input_count - i >= 16 ? 0xffff : (1u << (input_count - i)) - 1);
    _mm512_mask_storeu_ps(rec + 2 * kRecurrenceLanes + i, m, _mm512_maskz_loadu_ps(m, in + i));
  }
}

// The contexts after the pattern: (0 + w0 x0) + w1 x1, SNNS's arithmetic.
AVX512 __m512 next_context(const Recurrence& r, const Constants& k, __m512 h, __m512 c) {
  const __m512 x0 = r.direct_contexts ? h : _mm512_permutex2var_ps(h, k.from0, c);
  const __m512 x1 = r.direct_contexts ? c : _mm512_permutex2var_ps(h, k.from1, c);
  const __m512 first = _mm512_add_ps(k.zero, _mm512_mul_ps(k.w0, x0));
  return _mm512_mask_add_ps(first, k.two, first, _mm512_mul_ps(k.w1, x1));
}

__attribute__((target("avx512f,avx512dq"))) void run_exact(const Recurrence& r, RecurrenceData& data, int begin,
                                                            int end) {
  const Constants k = constants(r, data.input_count);
  const int positions = static_cast<int>(r.source.size());
  const int* source = r.source.data();
  const float* weight = r.weight.data();
  __m512 c = _mm512_loadu_ps(data.context);
  for (int p = begin; p < end; ++p) {
    const float* in = data.inputs + static_cast<size_t>(p) * data.input_count;
    // One chain through the positions, as SNNS sums them.
    __m512 s = k.zero;
    for (int j = 0; j < positions; ++j) {
      const int src = source[j];
      const __m512 x = src >= 0 ? _mm512_set1_ps(in[src]) : broadcast_lane(c, -1 - src);
      s = _mm512_add_ps(s, _mm512_mul_ps(_mm512_loadu_ps(weight + 16 * j), x));
    }
    const __m512 a = _mm512_add_ps(s, k.bias);
    __mmask16 redo;
    __m512 h = tanh16_exact(a, redo);
    redo &= k.units;
    if (redo) {
      alignas(64) float av[16], hv[16];
      _mm512_store_ps(av, a);
      _mm512_store_ps(hv, h);
      for (int i = 0; i < 16; ++i)
        if (redo >> i & 1) hv[i] = static_cast<float>(std::tanh(static_cast<double>(av[i])));
      h = _mm512_load_ps(hv);
    }
    store_record(k, data.record + static_cast<size_t>(p) * k.stride, h, c, in, data.input_count);
    c = next_context(r, k, h, c);
  }
  _mm512_storeu_ps(data.context, c);
}

// Fast mode. From the second pattern of a call on, the contexts' part of the
// sum comes straight from the previous pattern's outputs and contexts (the
// context update folded into the weights), so the recurrence's chain is
// tanh, one multiply-add per source lane and the sums' tree; the contexts
// themselves are computed beside it, for the records.
__attribute__((target("avx512f,avx512dq"))) void run_fast(const Recurrence& r, RecurrenceData& data, int begin,
                                                           int end) {
  const Constants k = constants(r, data.input_count);
  const int positions = static_cast<int>(r.source.size()), contexts = r.leading_contexts;
  const int* source = r.source.data();
  const float* weight = r.weight.data();
  const int h_terms = static_cast<int>(r.from_h.size()), c_terms = static_cast<int>(r.from_c.size());
  __m512 c = _mm512_loadu_ps(data.context), h_prev = k.zero, c_prev = k.zero;
  for (int p = begin; p < end; ++p) {
    const float* in = data.inputs + static_cast<size_t>(p) * data.input_count;
    __m512 i0 = k.bias, i1 = k.zero, i2 = k.zero, i3 = k.zero;
    int j = contexts;
    for (; j + 4 <= positions; j += 4) {
      i0 = fused_term(weight + 16 * j, _mm512_set1_ps(in[source[j]]), i0);
      i1 = fused_term(weight + 16 * (j + 1), _mm512_set1_ps(in[source[j + 1]]), i1);
      i2 = fused_term(weight + 16 * (j + 2), _mm512_set1_ps(in[source[j + 2]]), i2);
      i3 = fused_term(weight + 16 * (j + 3), _mm512_set1_ps(in[source[j + 3]]), i3);
    }
    for (; j < positions; ++j) i0 = fused_term(weight + 16 * j, _mm512_set1_ps(in[source[j]]), i0);
    __m512 rest = _mm512_add_ps(_mm512_add_ps(i0, i1), _mm512_add_ps(i2, i3));
    __m512 s;
    if (p == begin) {
      alignas(64) int lanes[kRecurrenceLanes];
      for (int t = 0; t < contexts; ++t) lanes[t] = -1 - source[t];
      s = lane_terms(weight, lanes, contexts, c, rest);
    } else {
      rest = lane_terms(r.weight_c.data(), r.from_c.data(), c_terms, c_prev, rest);
      s = lane_terms(r.weight_h.data(), r.from_h.data(), h_terms, h_prev, rest);
    }
    const __m512 h = tanh16_fast(s);
    store_record(k, data.record + static_cast<size_t>(p) * k.stride, h, c, in, data.input_count);
    c_prev = c;
    c = next_context(r, k, h, c);
    h_prev = h;
  }
  _mm512_storeu_ps(data.context, c);
}

__attribute__((target("avx512f"))) void transpose(const float* records, int stride, int lanes, float* const* rows,
                                                   int begin, int end) {
  const __m512i offsets = _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                                             _mm512_set1_epi32(stride));
  for (int i = 0; i < lanes; ++i) {
    int p = begin;
    for (; p + 16 <= end; p += 16)
      _mm512_storeu_ps(rows[i] + p, _mm512_i32gather_ps(offsets, records + static_cast<size_t>(p) * stride + i, 4));
    for (; p < end; ++p) rows[i][p] = records[static_cast<size_t>(p) * stride + i];
  }
}

__attribute__((target("avx512f,avx512dq"))) float backward(const Recurrence& r, const RecurrenceData& data,
                                                            int begin, int end, float* last_output) {
  const int stride = record_stride(data.input_count, true), deltas = delta_lane(data.input_count);
  const __mmask16 outputs = static_cast<__mmask16>((1u << r.outputs) - 1);
  __m512 squares = _mm512_setzero_ps();  // summed across lanes once, at the end
  for (int p = begin; p < end; ++p) {
    float* rec = data.record + static_cast<size_t>(p) * stride;
    const __m512 h = _mm512_loadu_ps(rec);
    const __m512 o = lane_terms(r.out_weight.data(), lane_index(), r.hidden, h, _mm512_loadu_ps(r.out_bias));
    if (p == end - 1) _mm512_storeu_ps(last_output, o);
    const __m512 d = _mm512_sub_ps(_mm512_maskz_loadu_ps(outputs, data.targets + static_cast<size_t>(p) * r.outputs), o);
    _mm512_storeu_ps(rec + deltas + kRecurrenceLanes, d);
    squares = _mm512_fmadd_ps(d, d, squares);
    const __m512 acc = lane_terms(r.back_weight.data(), lane_index(), r.outputs, d, _mm512_setzero_ps());
    const __m512 slope = _mm512_fnmadd_ps(h, h, _mm512_set1_ps(1.0f));  // tanh' = 1 - h²
    _mm512_storeu_ps(rec + deltas, _mm512_mul_ps(slope, acc));
  }
  return _mm512_reduce_add_ps(squares);
}

__attribute__((target("avx512f,avx512dq"))) void fast_tanh_groups(const float* x, float* y, int n) {
  for (int i = 0; i < n; i += 16) {
    const __mmask16 m = static_cast<__mmask16>(n - i >= 16 ? 0xffff : (1u << (n - i)) - 1);
    _mm512_mask_storeu_ps(y + i, m, tanh16_fast(_mm512_maskz_loadu_ps(m, x + i)));
  }
}

}  // namespace

void fast_tanh(const float* x, float* y, int n) { fast_tanh_groups(x, y, n); }

float run_backward(const Recurrence& r, const RecurrenceData& data, int begin, int end, float* last_output) {
  return backward(r, data, begin, end, last_output);
}

void transpose_lanes(const float* records, int stride, int lanes, float* const* rows, int begin, int end) {
  transpose(records, stride, lanes, rows, begin, end);
}

bool recurrence_supported() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return yes;
}

void run_recurrence(const Recurrence& r, RecurrenceData& data, int begin, int end) {
  if (r.fast) run_fast(r, data, begin, end);
  else run_exact(r, data, begin, end);
}

}  // namespace nets

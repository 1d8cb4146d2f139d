#include "lib/elman/recurrence.h"

#include <immintrin.h>

#include <cmath>

#include "lib/elman/tanh_table.h"

// GCC 12's AVX-512 intrinsics take an undefined vector as the unused merge
// source, and warn about it once inlined under a target attribute.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace elman {
namespace {

using namespace tanh_grid;

#define AVX512 __attribute__((target("avx512f,avx512dq"), always_inline)) inline

// |x| ≥ 0 (NaN allowed) → tanh(|x|) in double, tanh_exact's arithmetic on 8 lanes.
AVX512 __m512d tanh_abs(__m512d v) {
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

AVX512 __m512 join(__m256 lo, __m256 hi) { return _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1); }

// (float)tanh((double)x) on 16 lanes; `redo` gets the lanes that need libm
// (near a float midpoint, or NaN), whose result lanes are not valid.
AVX512 __m512 tanh16_exact(__m512 x, __mmask16& redo) {
  const __m512 sign = _mm512_set1_ps(-0.0f);
  const __m512 ax = _mm512_andnot_ps(sign, x);
  const __m512d t_lo = tanh_abs(_mm512_cvtps_pd(_mm512_castps512_ps256(ax)));
  const __m512d t_hi = tanh_abs(_mm512_cvtps_pd(_mm512_extractf32x8_ps(ax, 1)));
  const __m512d below_f = _mm512_set1_pd(1.0 - kMargin), above_f = _mm512_set1_pd(1.0 + kMargin);
  const __m512 below = join(_mm512_cvtpd_ps(_mm512_mul_pd(t_lo, below_f)), _mm512_cvtpd_ps(_mm512_mul_pd(t_hi, below_f)));
  const __m512 above = join(_mm512_cvtpd_ps(_mm512_mul_pd(t_lo, above_f)), _mm512_cvtpd_ps(_mm512_mul_pd(t_hi, above_f)));
  // Rounding is monotonic: where both ends round alike, so does the exact tanh.
  const __mmask16 ok = _mm512_cmp_ps_mask(below, above, _CMP_EQ_OQ);
  redo = static_cast<__mmask16>(~ok);
  return _mm512_or_ps(below, _mm512_and_ps(sign, x));  // tanh(|x|) >= 0: copysign is an or
}

// Fast mode: x P(x²) / Q(x²) on |x| <= 8 (a least-squares rational fit,
// error under 6e-9 before rounding), ±tanh(8) beyond; NaN stays NaN.
AVX512 __m512 tanh16_fast(__m512 x) {
  const __m512 c = _mm512_max_ps(_mm512_min_ps(x, _mm512_set1_ps(8.0f)), _mm512_set1_ps(-8.0f));
  const __m512 z = _mm512_mul_ps(c, c);
  __m512 p = _mm512_set1_ps(1.505592025119822e-08f);
  p = _mm512_fmadd_ps(p, z, _mm512_set1_ps(2.176926768621708e-05f));
  p = _mm512_fmadd_ps(p, z, _mm512_set1_ps(0.003563919615823043f));
  p = _mm512_fmadd_ps(p, z, _mm512_set1_ps(0.13437992536757468f));
  p = _mm512_fmadd_ps(p, z, _mm512_set1_ps(0.9999999698635057f));
  __m512 q = _mm512_set1_ps(8.451345444778723e-07f);
  q = _mm512_fmadd_ps(q, z, _mm512_set1_ps(0.00033987899265828543f));
  q = _mm512_fmadd_ps(q, z, _mm512_set1_ps(0.026135117980001538f));
  q = _mm512_fmadd_ps(q, z, _mm512_set1_ps(0.46771313235800466f));
  q = _mm512_fmadd_ps(q, z, _mm512_set1_ps(1.0f));
  const __m512 y = _mm512_div_ps(_mm512_mul_ps(c, p), q);
  return _mm512_mask_mov_ps(y, _mm512_cmp_ps_mask(x, x, _CMP_UNORD_Q), x);
}

AVX512 __m512 fused_term(const float* w, __m512 x, __m512 sum) { return _mm512_fmadd_ps(_mm512_loadu_ps(w), x, sum); }

AVX512 __m512 broadcast_lane(__m512 v, int lane) { return _mm512_permutexvar_ps(_mm512_set1_epi32(lane), v); }

// Fast mode's backward step for one pattern (see Recurrence); returns the
// pattern's SSE.
// sum over i < count of w[i] x[i] (w: 16 lanes per term) in four chains,
// so that its latency does not exceed the recurrence's.
AVX512 __m512 sum4(const float* w, const float* x, int count) {
  __m512 a0 = _mm512_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    a0 = fused_term(w + 16 * i, _mm512_set1_ps(x[i]), a0);
    a1 = fused_term(w + 16 * (i + 1), _mm512_set1_ps(x[i + 1]), a1);
    a2 = fused_term(w + 16 * (i + 2), _mm512_set1_ps(x[i + 2]), a2);
    a3 = fused_term(w + 16 * (i + 3), _mm512_set1_ps(x[i + 3]), a3);
  }
  for (; i < count; ++i) a0 = fused_term(w + 16 * i, _mm512_set1_ps(x[i]), a0);
  return _mm512_add_ps(_mm512_add_ps(a0, a1), _mm512_add_ps(a2, a3));
}

// The lanes are broadcast from the record, where they were just stored: a
// load each, which leaves the shuffle unit to the recurrence.
AVX512 __m512 output_step(const Recurrence& r, const float* target, __mmask16 outputs, float* rec, int deltas) {
  const __m512 o = _mm512_add_ps(_mm512_loadu_ps(r.out_bias), sum4(r.out_weight.data(), rec, r.hidden));
  _mm512_storeu_ps(rec + deltas + kRecurrenceLanes, _mm512_sub_ps(_mm512_maskz_loadu_ps(outputs, target), o));
  return o;
}

__attribute__((target("avx512f,avx512dq"))) void run(const Recurrence& r, RecurrenceData& data, int begin, int end) {
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __mmask16 bias_lane = static_cast<__mmask16>(1u << kBiasLane);
  const int input_count = data.input_count;
  const float* inputs = data.inputs;
  float* record = data.record;
  const int stride = record_stride(input_count, r.outputs_step), deltas = delta_lane(input_count);
  const __mmask16 outputs = static_cast<__mmask16>((1u << r.outputs) - 1);
  const __m512 bias = _mm512_loadu_ps(r.bias);
  const __m512 w0 = _mm512_loadu_ps(r.w0), w1 = _mm512_loadu_ps(r.w1);
  const __m512i from0 = _mm512_loadu_si512(r.from0), from1 = _mm512_loadu_si512(r.from1);
  const __mmask16 two = static_cast<__mmask16>(r.two_links);
  const __mmask16 units = static_cast<__mmask16>((1u << r.hidden) - 1);
  const int positions = static_cast<int>(r.source.size());
  const int* source = r.source.data();
  const float* weight = r.weight.data();
  __m512 c = _mm512_loadu_ps(data.context);
  // The output step of pattern p - 1 comes first in pattern p: its inputs
  // are ready, so it runs beside the recurrence instead of queueing behind it.
  for (int p = begin; p < end; ++p) {
    if (r.outputs_step && p > begin)
      output_step(r, data.targets + static_cast<size_t>(p - 1) * r.outputs, outputs,
                  record + static_cast<size_t>(p - 1) * stride, deltas);
    __m512 s;
    const float* in = inputs + static_cast<size_t>(p) * input_count;
    if (!r.fast) {
      // One chain through the positions, as SNNS sums them.
      s = zero;
      for (int j = 0; j < positions; ++j) {
        const int src = source[j];
        const __m512 x = src >= 0 ? _mm512_set1_ps(in[src]) : broadcast_lane(c, -1 - src);
        s = _mm512_add_ps(s, _mm512_mul_ps(_mm512_loadu_ps(weight + 16 * j), x));
      }
    } else {
      // The inputs' part in four chains that do not wait for the previous
      // pattern, the contexts' in two.
      __m512 i0 = zero, i1 = zero, i2 = zero, i3 = zero, c0 = zero, c1 = zero;
      int j = r.leading_contexts;
      for (; j + 4 <= positions; j += 4) {
        i0 = fused_term(weight + 16 * j, _mm512_set1_ps(in[source[j]]), i0);
        i1 = fused_term(weight + 16 * (j + 1), _mm512_set1_ps(in[source[j + 1]]), i1);
        i2 = fused_term(weight + 16 * (j + 2), _mm512_set1_ps(in[source[j + 2]]), i2);
        i3 = fused_term(weight + 16 * (j + 3), _mm512_set1_ps(in[source[j + 3]]), i3);
      }
      for (; j < positions; ++j) i0 = fused_term(weight + 16 * j, _mm512_set1_ps(in[source[j]]), i0);
      j = 0;
      for (; j + 2 <= r.leading_contexts; j += 2) {
        c0 = fused_term(weight + 16 * j, broadcast_lane(c, -1 - source[j]), c0);
        c1 = fused_term(weight + 16 * (j + 1), broadcast_lane(c, -1 - source[j + 1]), c1);
      }
      if (j < r.leading_contexts) c0 = fused_term(weight + 16 * j, broadcast_lane(c, -1 - source[j]), c0);
      s = _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(i0, i1), _mm512_add_ps(i2, i3)), _mm512_add_ps(c0, c1));
    }
    const __m512 a = _mm512_add_ps(s, bias);
    __m512 h;
    if (!r.fast) {
      __mmask16 redo;
      h = tanh16_exact(a, redo);
      redo &= units;
      if (redo) {
        alignas(64) float av[16], hv[16];
        _mm512_store_ps(av, a);
        _mm512_store_ps(hv, h);
        for (int i = 0; i < 16; ++i)
          if (redo >> i & 1) hv[i] = static_cast<float>(std::tanh(static_cast<double>(av[i])));
        h = _mm512_load_ps(hv);
      }
    } else {
      h = tanh16_fast(a);
    }
    float* rec = record + static_cast<size_t>(p) * stride;
    _mm512_storeu_ps(rec, _mm512_mask_mov_ps(h, bias_lane, one));
    _mm512_storeu_ps(rec + kRecurrenceLanes, _mm512_mask_mov_ps(c, bias_lane, one));
    for (int i = 0; i < input_count; i += 16) {
      const __mmask16 m = static_cast<__mmask16>(input_count - i >= 16 ? 0xffff : (1u << (input_count - i)) - 1);
      _mm512_mask_storeu_ps(rec + 2 * kRecurrenceLanes + i, m, _mm512_maskz_loadu_ps(m, in + i));
    }
    const __m512 x0 = _mm512_permutex2var_ps(h, from0, c), x1 = _mm512_permutex2var_ps(h, from1, c);
    const __m512 first = _mm512_add_ps(zero, _mm512_mul_ps(w0, x0));
    c = _mm512_mask_add_ps(first, two, first, _mm512_mul_ps(w1, x1));
  }
  if (r.outputs_step && end > begin)
    _mm512_storeu_ps(data.last_output, output_step(r, data.targets + static_cast<size_t>(end - 1) * r.outputs,
                                                   outputs, record + static_cast<size_t>(end - 1) * stride, deltas));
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

__attribute__((target("avx512f,avx512dq"))) float hidden_deltas(const Recurrence& r, float* records, int input_count,
                                                        int begin, int end) {
  const int stride = record_stride(input_count, true), deltas = delta_lane(input_count);
  float error = 0.0f;
  for (int p = begin; p < end; ++p) {
    float* rec = records + static_cast<size_t>(p) * stride;
    const __m512 h = _mm512_loadu_ps(rec);
    const __m512 d = _mm512_loadu_ps(rec + deltas + kRecurrenceLanes);
    error += _mm512_reduce_add_ps(_mm512_mul_ps(d, d));
    const __m512 acc = sum4(r.back_weight.data(), rec + deltas + kRecurrenceLanes, r.outputs);
    _mm512_storeu_ps(rec + deltas, _mm512_mul_ps(_mm512_fnmadd_ps(h, h, _mm512_set1_ps(1.0f)), acc));  // tanh' = 1 - h²
  }
  return error;
}

__attribute__((target("avx512f,avx512dq"))) void fast_tanh_groups(const float* x, float* y, int n) {
  for (int i = 0; i < n; i += 16) {
    const __mmask16 m = static_cast<__mmask16>(n - i >= 16 ? 0xffff : (1u << (n - i)) - 1);
    _mm512_mask_storeu_ps(y + i, m, tanh16_fast(_mm512_maskz_loadu_ps(m, x + i)));
  }
}

}  // namespace

void fast_tanh(const float* x, float* y, int n) { fast_tanh_groups(x, y, n); }

float run_hidden_deltas(const Recurrence& r, float* records, int input_count, int begin, int end) {
  return hidden_deltas(r, records, input_count, begin, end);
}

void transpose_lanes(const float* records, int stride, int lanes, float* const* rows, int begin, int end) {
  transpose(records, stride, lanes, rows, begin, end);
}

bool recurrence_supported() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  return yes;
}

void run_recurrence(const Recurrence& r, RecurrenceData& data, int begin, int end) {
  run(r, data, begin, end);
}

}  // namespace elman

#pragma once
// f32(tanh((double)x)) for a block of values, exactly as rounding glibc's
// tanh to float gives it, but several values at a time: a double-precision
// evaluation that is far more accurate than float needs, and the C library's
// tanh for any value whose double result lies too close to a float rounding
// boundary to decide (about 1 in 50000).
namespace elman {

// out[i] = f32(tanh((double)in[i])) for i < n; in and out may be the same.
void exact_tanh(const float* in, float* out, int n);

}  // namespace elman

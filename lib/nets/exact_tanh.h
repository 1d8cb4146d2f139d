#pragma once
// SNNS's TanH activation, static_cast<float>(std::tanh(double(x))), for many
// values at once and bit for bit (arith.h tanh_act is the one-value form).
//
// A table-and-series double approximation (relative error about 2e-15, see
// exact_tanh.cpp) is rounded to float; where the approximation lies within
// 1e-13 (relative) of a float rounding midpoint, or x is not a number, the
// value is recomputed with std::tanh. Elsewhere both round to the same
// float, because the exact tanh lies on the same side of every midpoint.
namespace nets {

// y[i] = (float)std::tanh((double)x[i]) for i < n; x and y may be the same array.
// Uses AVX-512 or AVX2 where the CPU has them.
void tanh_exact(const float* x, float* y, int n);
// The same at one vector width each (what tanh_exact chooses from), for
// testing; the first two only on CPUs with AVX-512F/DQ, respectively AVX2.
void tanh_exact_avx512(const float* x, float* y, int n);
void tanh_exact_avx2(const float* x, float* y, int n);
void tanh_exact_portable(const float* x, float* y, int n);

}  // namespace nets

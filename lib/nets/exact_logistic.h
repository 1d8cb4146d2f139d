#pragma once
// SNNS's Act_Logistic, arith.h logistic(net, bias), for many units at once
// and bit for bit: only the float-rounded exponential needs care, the rest
// is IEEE double arithmetic that any vector width does alike.
//
// As exact_tanh: a double approximation of exp (relative error about 1e-15)
// is rounded to float; where it lies within 1e-13 (relative) of a float
// rounding midpoint, or the argument is not a number, the unit is
// recomputed with std::exp. Elsewhere both round to the same float.
namespace nets {

// act[i] = logistic(net[i], bias[i]) for i < n (act may be net).
// Uses AVX-512 where the CPU has it, else the scalar form.
void logistic_exact(const float* net, const float* bias, float* act, int n);
// act[i] = logistic(net[i], bias): one unit over many patterns.
void logistic_exact(const float* net, float bias, float* act, int n);
// The same at one width each, for testing (the first on AVX-512F/DQ/VL CPUs only).
void logistic_exact_avx512(const float* net, const float* bias, float* act, int n);
void logistic_exact_avx512(const float* net, float bias, float* act, int n);
void logistic_exact_portable(const float* net, const float* bias, float* act, int n);
void logistic_exact_portable(const float* net, float bias, float* act, int n);

}  // namespace nets

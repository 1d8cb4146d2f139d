#pragma once
// SNNS's unit arithmetic, rounded exactly where SNNS rounds
// (shared/snns/ELMAN.md §2; kernel/sources/trans_f.c, tbl_func.c). Every
// function takes and returns float (SNNS's FlintType); the steps SNNS does in
// double, because of a double constant or a libm call, are done in double
// here too, and rounded back to float where SNNS assigns or returns.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lib/nets/logistic_table.h"

namespace nets {

// The activation functions of SNNS 4.3's function table that are a plain
// function of one unit's net input and bias (no state of their own, no
// sites), named as in .net files without "Act_" (parse_act_func in
// network.h has the names).
enum class ActFunc : std::uint8_t {
  Logistic,
  LogisticTbl,
  LogSym,
  Elliott,
  TanH,
  TanHXdiv2,
  Identity,
  IdentityPlusBias,
  BSB,
  Sinus,
  Exponential,
  Softmax,
  Signum,
  Signum0,
  StepFunc,
  Perceptron,
  CCThresh,
  LessThan0,
  AtMost0,
  AtLeast1,
  AtLeast2,
  Exactly1,
  Product,
};
enum class OutFunc : std::uint8_t { Identity, Clip01, Clip11, Threshold05 };

// How an activation function forms its net input from the weighted outputs
// w * out of its links (each product rounded to float), in memory order.
enum class NetKind : std::uint8_t {
  Sum,          // s = 0, then s += w * out
  SumFromBias,  // s = bias, then s += w * out (Act_Sinus, Act_Exponential)
  Product,      // p = 1, then p *= w * out, stopping at the first p == 0 (Act_Product)
};

constexpr NetKind net_kind(ActFunc f) {
  switch (f) {
    case ActFunc::Sinus:
    case ActFunc::Exponential: return NetKind::SumFromBias;
    case ActFunc::Product: return NetKind::Product;
    default: return NetKind::Sum;
  }
}

// SNNS's guarded exponential: the limits are double constants, and the
// result is rounded to float before the caller forms 1 + e.
inline float safe_exp(float a) {
  if (static_cast<double>(a) > 88.72) return 3.40282347e38f;
  if (static_cast<double>(a) < -88.0) return 0.0f;
  return static_cast<float>(std::exp(static_cast<double>(a)));
}

inline float logistic(float net, float bias) {
  float e = safe_exp((-net) - bias);
  return static_cast<float>(1.0 / (1.0 + static_cast<double>(e)));
}

inline float tanh_act(float net, float bias) {
  return static_cast<float>(std::tanh(static_cast<double>(net + bias)));
}

// Act_Logistic's (and Act_LogisticTbl's) derivative from the activation.
inline float logistic_derivative(float act) {
  return static_cast<float>(static_cast<double>(act) * (1.0 - static_cast<double>(act)));
}

// Act_TanH's: the square is a float product; only the subtraction is double.
inline float tanh_derivative(float act) { return static_cast<float>(1.0 - static_cast<double>(act * act)); }

// Act_Sinus and Act_Exponential scale and square in double (SNNS's 0.1 and
// -0.5 are double constants); net already holds the bias.
constexpr double sinus_factor = 0.1;
inline float exponential_exponent(float net) {
  return static_cast<float>(-0.5 * static_cast<double>(net) * static_cast<double>(net));
}

// The activation of a unit whose net input (as net_kind(f) forms it) is net.
inline float activation(ActFunc f, float net, float bias) {
  switch (f) {
    case ActFunc::Logistic: return logistic(net, bias);
    case ActFunc::LogisticTbl: return logistic_tbl(net + bias);
    case ActFunc::LogSym:
      // The quotient is rounded to float before the double 0.5 is taken off.
      return static_cast<float>(static_cast<double>(logistic(net, bias)) - 0.5);
    case ActFunc::Elliott: {
      const double s = net + bias;
      return static_cast<float>(s <= 0.0 ? s / (1.0 - s) : s / (1.0 + s));
    }
    case ActFunc::TanH: return tanh_act(net, bias);
    case ActFunc::TanHXdiv2: {
      // tanh(x/2) as (e^x - 1) / (e^x + 1), all in float, x clipped to [-9, 9].
      float x = net + bias;
      if (x > 9.0f) x = 9.0f;
      if (x < -9.0f) x = -9.0f;
      const float e = safe_exp(x);
      return (e - 1.0f) / (e + 1.0f);
    }
    case ActFunc::Identity: return net;
    case ActFunc::IdentityPlusBias: return net + bias;
    case ActFunc::BSB: return net * bias;
    case ActFunc::Sinus: return static_cast<float>(std::sin(sinus_factor * static_cast<double>(net)));
    case ActFunc::Exponential: return safe_exp(exponential_exponent(net));
    // SNNS's Act_Softmax is not normalised over a layer: each unit gives
    // exp(-(net + bias)), the logistic's exponential.
    case ActFunc::Softmax: return safe_exp((-net) - bias);
    // The threshold functions ignore the bias unless it is their threshold.
    case ActFunc::Signum: return net > 0.0f ? 1.0f : -1.0f;
    case ActFunc::Signum0: return net > 0.0f ? 1.0f : net < 0.0f ? -1.0f : 0.0f;
    case ActFunc::StepFunc: return net > 0.0f ? 1.0f : 0.0f;
    case ActFunc::Perceptron: return net >= bias ? 1.0f : 0.0f;
    case ActFunc::CCThresh: return net >= -bias ? 1.0f : 0.0f;
    case ActFunc::LessThan0: return net >= 0.0f ? 0.0f : 1.0f;
    case ActFunc::AtMost0: return net > 0.0f ? 0.0f : 1.0f;
    case ActFunc::AtLeast1: return net >= 1.0f ? 1.0f : 0.0f;
    case ActFunc::AtLeast2: return net >= 2.0f ? 1.0f : 0.0f;
    // The limits are double constants: 0.8f, just above 0.8, is inside.
    case ActFunc::Exactly1: {
      const double s = net;
      return s > 0.8 && s < 1.2 ? 1.0f : 0.0f;
    }
    case ActFunc::Product: return net;
  }
  return net;
}

// Whether SNNS's derivative of f reads the net input (it recomputes it from
// the unit's links when the learning function calls it).
constexpr bool derivative_reads_net(ActFunc f) { return net_kind(f) == NetKind::SumFromBias; }

// The derivative SNNS's learning functions use for a unit with activation
// act, net input net (as net_kind(f) forms it; read only where
// derivative_reads_net(f)) and bias. Functions without a derivative give
// SNNS's dummy 1.
inline float derivative(ActFunc f, float act, float net, float bias) {
  switch (f) {
    case ActFunc::Logistic:
    case ActFunc::LogisticTbl: return logistic_derivative(act);
    case ActFunc::LogSym: return static_cast<float>(0.25 - static_cast<double>(act * act));
    case ActFunc::Elliott: {
      const float d = act <= 0.0f ? static_cast<float>(1.0 + static_cast<double>(act))
                                  : static_cast<float>(1.0 - static_cast<double>(act));
      return d * d;
    }
    case ActFunc::TanH: return tanh_derivative(act);
    case ActFunc::TanHXdiv2:
      // SNNS's formula, 1 - act²/2 (not tanh(x/2)'s (1 - act²)/2).
      return static_cast<float>(1.0 - static_cast<double>((act * act) / 2.0f));
    case ActFunc::BSB: return bias;
    case ActFunc::Sinus:
      return static_cast<float>(sinus_factor * std::cos(sinus_factor * static_cast<double>(net)));
    case ActFunc::Exponential: return (-net) * safe_exp(exponential_exponent(net));
    default: return 1.0f;
  }
}

// The clips differ from SNNS's only for -0 and NaN, which SNNS passes
// unchanged; lib/export's generated code clips the same way as here.
inline float output(OutFunc f, float act) {
  switch (f) {
    case OutFunc::Identity: return act;
    case OutFunc::Clip01: return std::min(1.0f, std::max(0.0f, act));
    case OutFunc::Clip11: return std::min(1.0f, std::max(-1.0f, act));
    case OutFunc::Threshold05: return act < 0.5f ? 0.0f : 1.0f;
  }
  return act;
}

// Teacher forcing (ELMAN.md §4.2): p * out is a float product, the rest double.
inline float teacher_mix(float p, float target, float out) {
  return static_cast<float>((1.0 - static_cast<double>(p)) * static_cast<double>(target) +
                            static_cast<double>(p * out));
}

}  // namespace nets

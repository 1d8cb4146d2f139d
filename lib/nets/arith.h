#pragma once
// SNNS's unit arithmetic, rounded exactly where SNNS rounds
// (shared/snns/ELMAN.md §2). Every function takes and returns float; the
// steps SNNS does in double are done in double here too.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace nets {

enum class ActFunc : std::uint8_t { Logistic, TanH, Identity, IdentityPlusBias };
enum class OutFunc : std::uint8_t { Identity, Clip01, Clip11, Threshold05 };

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

inline float activation(ActFunc f, float net, float bias) {
  switch (f) {
    case ActFunc::Logistic: return logistic(net, bias);
    case ActFunc::TanH: return tanh_act(net, bias);
    case ActFunc::Identity: return net;
    case ActFunc::IdentityPlusBias: return net + bias;
  }
  return net;
}

// The derivative SNNS's learning functions use, from the activation.
inline float derivative(ActFunc f, float act) {
  switch (f) {
    case ActFunc::Logistic:
      return static_cast<float>(static_cast<double>(act) * (1.0 - static_cast<double>(act)));
    case ActFunc::TanH:
      // The square is a float product; only the subtraction is double.
      return static_cast<float>(1.0 - static_cast<double>(act * act));
    case ActFunc::Identity:
    case ActFunc::IdentityPlusBias: return 1.0f;
  }
  return 1.0f;
}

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

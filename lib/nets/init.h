#pragma once
// SNNS's init functions (kernel init_f.c): JE_Weights (shared/snns/ELMAN.md
// §9), Randomize_Weights and Random_Weights_Perc. Each draws from the
// session's generator in unit-number order, then each unit's incoming links
// in memory order; none touches an activation except JE_Weights' contexts.
//
// Seeding: SNNS's Randomize_Weights and JE_Weights seed the C library's
// generator from the clock the first time they run if setSeed was never
// called; Random_Weights_Perc does not seed at all (it draws from glibc's
// unseeded state, X = 0, which no seed gives). Here the caller owns the
// generator and its seed.
#include <string>
#include <variant>
#include <vector>

#include "lib/nets/network.h"
#include "lib/nets/random.h"

namespace nets {

// JE_Weights' five positional parameters.
struct JeWeightsOptions {
  float min = 1.0f;            // p1: forward weights and biases from [min, max)
  float max = -1.0f;           // p2 (min > max is accepted: the range is then negative)
  float self_weight = 0.3f;    // p3: self-links of context units
  float context_weight = 1.0f; // p4: all other links into context units
  float context_act = 0.5f;    // p5: initial activation of context units
  // Exactly five values, as SNNS requires; throws std::runtime_error otherwise.
  static JeWeightsOptions from_snns(const std::vector<float>& params);
};

// Draws biases and weights in SNNS's order and sets the contexts' initial and
// current activation (the state's act/out of context units too).
void je_weights(Network& net, NetState& state, const JeWeightsOptions& options, Drand48& random);

// Randomize_Weights (p1 min, p2 max; batchman's defaults for a parameter not
// given are 1.0 and -1.0). Every unit that is not special (i, h, o; not si,
// so, sh) gets bias = f32(f32(drand48) * (max - min)) + min, then each of its
// links the same draw. min > max is accepted (negative range); min == max
// sets everything to min without drawing.
struct RandomizeWeightsOptions {
  float min = 1.0f;
  float max = -1.0f;
  // At most two values; throws std::runtime_error otherwise.
  static RandomizeWeightsOptions from_snns(const std::vector<float>& params);
};

// Random_Weights_Perc (p1 min, p2 max, defaults as Randomize_Weights): every
// non-special unit's bias is 0 and each of its n links is drawn from the range
// scaled by 1/n, f32(drand48) * (max/n - min/n) + min/n. min == max sets
// biases and weights to min without drawing (the range is not scaled then).
struct RandomWeightsPercOptions {
  float min = 1.0f;
  float max = -1.0f;
  // At most two values; throws std::runtime_error otherwise.
  static RandomWeightsPercOptions from_snns(const std::vector<float>& params);
};

// One init function with its options, as batchman's setInitFunc names it.
struct InitSpec {
  std::variant<JeWeightsOptions, RandomizeWeightsOptions, RandomWeightsPercOptions> options;

  // SNNS's name and positional parameters. Throws std::runtime_error for an
  // unknown name (listing the known ones) or bad parameters.
  static InitSpec from_snns(const std::string& name, const std::vector<float>& params);
  const char* name() const;
};

// The names InitSpec::from_snns knows.
std::vector<std::string> init_function_names();

// initNet(): runs the init function on the net (weights, biases and, for
// JE_Weights, the contexts' activations in `state`).
void initialise(const InitSpec& spec, Network& net, NetState& state, Drand48& random);

void randomize_weights(Network& net, const RandomizeWeightsOptions& options, Drand48& random);
void random_weights_perc(Network& net, const RandomWeightsPercOptions& options, Drand48& random);

}  // namespace nets

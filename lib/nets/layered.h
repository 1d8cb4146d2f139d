#pragma once
// A fast path, bit for bit the same as the per-pattern loops, for
// feed-forward nets in layers: SNNS's online backpropagation
// (Std_Backpropagation, BackpropMomentum: backprop.cpp's online_cycle) and
// the batch functions' slope sums (ff_gradient.h).
//
// A layered net: every hidden unit reads only units of the layer before it
// (the inputs for the first), every output only the last hidden layer, all
// units of a layer have the same number of links, the hidden list holds the
// layers one after the other. A layer is "dense" when every unit reads the
// whole layer before it in its order (nettalk, letters, font's outputs),
// else each unit has its own sources (font's receptive fields).
//
// What stays as SNNS computes it: each unit's net input is summed over its
// links in memory order (one vector lane per unit, the links one after the
// other); each hidden unit's error is summed over its successors in the
// backward pass's order (one lane per hidden unit); every weight, change and
// slope gets the same float operations, in the same order per element.
// What changes is only which elements are computed at the same time:
// - the weights are kept transposed (link position × unit) for the forward
//   pass and the updates, and also in memory order (unit × link) for layers
//   whose sources are hidden units, whose error sums read them by successor;
//   both copies get the same operations and so stay equal;
// - in the online rule a layer's links all change after the layer's error
//   has been handed back; SNNS hands back each link's error before that
//   link changes, and no other link of the layer is read after it, so the
//   values are the same.
// Not taken (the plain loops run): context units, shortcut or skipping
// links, links from outputs, special (si/so) units, output functions other
// than Out_Identity, unequal link counts within a layer.
#include <memory>
#include <string>
#include <vector>

#include "lib/nets/network.h"
#include "lib/nets/pattern_data.h"

namespace nets {

class PatternLanes;  // layered_batch.h

// Std_Backpropagation's and BackpropMomentum's arithmetic (backprop.h's
// options mapped once by their learning functions).
struct OnlineRule {
  float eta = 0;
  float dmax = 0;          // an output within dmax of its target learns nothing
  bool momentum = false;   // BackpropMomentum: change = learn * out + mu * previous change
  float mu = 0;
  float flat_spot = 0;     // BackpropMomentum adds it to every derivative
};

// The batch functions' sums (as ff_gradient.h's FfGradientRule).
struct GradientRule {
  float dmax = -1.0f;         // negative: every output counts
  bool prime_offset = false;  // Quickprop: + 0.1 (double) on every derivative
  bool plus = false;          // sum +delta*x (BackpropBatch, SCG); else -delta*x (Rprop, Quickprop)
};

class LayeredNet {
 public:
  ~LayeredNet();
  LayeredNet(const LayeredNet&) = delete;
  LayeredNet& operator=(const LayeredNet&) = delete;

  // The plan for `net`, or nullptr where the net is not layered as above
  // (`why`, if given, says what is in the way). portable: never the AVX-512
  // build of the kernels (for testing the other one).
  static std::unique_ptr<LayeredNet> plan(const Network& net, std::string* why = nullptr, bool portable = false);
  // Whether the net still has the structure the plan was made from (units,
  // links, functions, special marks); a learning function plans again when not.
  bool fits(const Network& net) const;
  // The layers as "35 inputs -> 10 (35 links each, dense) -> 26 (...)".
  std::string summary() const;

  // One cycle of the online rule over `order`: what backprop.cpp's
  // online_cycle gives, bit for bit (weights, biases, `change`, the state of
  // the last pattern, the returned SSE). `change`: BackpropMomentum's
  // previous changes (bias u -> u, link l -> unit_count + l); unused without
  // momentum.
  float online_cycle(Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                     const OnlineRule& rule, float* change);
  // What ff_gradient gives, bit for bit: adds the cycle's slopes into
  // `slope` (bias u -> u, link l -> unit_count + l), returns the summed error.
  // Nets whose layers are all dense take layered_batch.h's kernel (one lane
  // per sub-pattern), the others one lane per unit.
  float gradient(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                 const GradientRule& rule, float* slope);

  // Whether gradient() takes the pattern-lane kernel; for testing the
  // unit-lane one on the same nets, use_unit_lanes() turns it off.
  bool pattern_lanes() const { return lanes_ != nullptr; }
  void use_unit_lanes();

  struct Layer;

 private:
  LayeredNet() = default;
  // A first layer that is not dense reads its inputs through a gather; the
  // gathered values of every pattern are kept while the patterns stay the same.
  const float* gathered_inputs(const PatternData& patterns);
  size_t gathered_row() const;
  bool avx512_ = false;
  std::vector<float> cached_input_, gathered_;
  // The structure the plan was made from.
  std::vector<int> link_begin_, link_src_;
  std::vector<ActFunc> act_func_;
  std::vector<OutFunc> out_func_;
  std::vector<std::uint8_t> special_;
  std::vector<Layer> layers_;  // hidden layers, then the outputs
  std::unique_ptr<PatternLanes> lanes_;  // all layers dense: the batch kernel with a lane per sub-pattern
};

// Whether the CPU runs the AVX-512 build of the kernels (else the portable one).
bool layered_avx512();

}  // namespace nets

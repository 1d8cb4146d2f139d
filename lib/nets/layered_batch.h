#pragma once
// The batch functions' slope sums (ff_gradient.h) on layered nets whose
// layers are all dense (layered.h), bit for bit, with one vector lane per
// sub-pattern instead of one per unit: narrow layers (letters: 10 and 26
// units) fill the vectors, and the weights and slopes are read and summed
// where the Network keeps them (no copies).
//
// What stays as SNNS computes it, per lane (= per sub-pattern): each unit's
// net input summed over its links in memory order, its activation, the
// output errors and deltas, each hidden unit's error summed over the next
// layer's units from the last to the first; the pattern's error summed over
// the outputs from the last to the first. The sums over sub-patterns, in
// the call's order, are sequential chains: each slope adds its terms in
// the order (vectors across links here), and the cycle's error adds each
// pattern's error in the order.
//
// The sub-patterns go through in chunks of 64 positions of the order: the
// work space stays small for large pattern sets, and each chunk's slopes
// are summed before the next chunk's.
#include <memory>
#include <vector>

#include "lib/nets/layered.h"
#include "lib/nets/vec16.h"

namespace nets {

class PatternLanes {
 public:
  // One layer as layered.h's plan found it (dense: every unit reads the
  // same sources in the same order, each once).
  struct Shape {
    std::vector<int> units;       // network index by position
    std::vector<int> first_link;  // each unit's first link
    std::vector<int> perm;        // link i's source: its position in the layer before
    int sources = 0;              // units in the layer before
    std::vector<ActFunc> act_func;
  };
  // portable: never the AVX-512 build (for testing the other one).
  PatternLanes(const std::vector<Shape>& shapes, bool avx512);
  ~PatternLanes();
  PatternLanes(const PatternLanes&) = delete;
  PatternLanes& operator=(const PatternLanes&) = delete;

  // LayeredNet::gradient's contract: adds the slopes of the sub-patterns in
  // `order` into `slope` (bias u -> u, link l -> unit_count + l), leaves the
  // last pattern's activations in `state`, returns the summed error.
  float gradient(const Network& net, NetState& state, const PatternData& patterns, const std::vector<int>& order,
                 const GradientRule& rule, float* slope);

  struct Layer;
  struct Chunk;

 private:
  // The inputs, targets and first-layer rows of the order's chunks, kept
  // while the order and the patterns stay the same value for value.
  void prepare_chunks(const PatternData& patterns, const std::vector<int>& order);
  void fill_chunk(Chunk& chunk, const PatternData& patterns, const std::vector<int>& order, int t0);
  bool avx512_;
  int inputs_ = 0;
  std::vector<Layer> layers_;
  std::vector<Chunk> chunks_;
  bool cached_ = false;  // chunks_ hold every chunk of cached_order_
  std::vector<int> cached_order_;
  std::vector<float> cached_input_, cached_target_;
};

}  // namespace nets

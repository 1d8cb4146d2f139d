#pragma once
// The hidden/context recurrence of an Elman net, pattern after pattern, in
// AVX-512 registers: the one pass of a cycle that cannot run across
// patterns, so the pass everything else waits for (gradient.h).
//
// Shape: one block of at most 15 hidden units sharing one source list, all
// Act_TanH with Out_Identity, summing from input units and contexts; at
// most 15 contexts, Act_Identity/Out_Identity, each with one or two links
// from the block's units or from itself.
//
// Exact: every lane does SNNS's float operations in SNNS's order (plain
// IEEE lanes, no FMA) and tanh is tanh_exact's arithmetic, so every value
// is bit for bit that of the per-pattern loop. Fast: the sums run in
// several chains with fused multiply-adds, the input units' part apart from
// the contexts' (so it does not wait for the previous pattern), the context
// update is folded into the weights, zero links are left out, and tanh is
// a rational approximation (absolute error under 1e-6). For outputs
// Act_IdentityPlusBias summing from the block only, with no error
// tolerance, run_backward then takes fast mode's per-pattern backward step
// from the records, and only the slope sums remain.
#include <vector>

namespace nets {

constexpr int kRecurrenceLanes = 16;
// What the kernel records per pattern, for the steps that follow: lanes
// 0..15 the block's outputs, 16..31 the contexts its sums read, then the
// pattern's inputs. Lanes 15 and 31 hold 1, so a row of the record can
// serve as a slope row with its bias column.
constexpr int kBiasLane = kRecurrenceLanes - 1;
// With the backward step, the hidden units' and then the outputs' error
// signals (SNNS's delta) follow, 16 lanes each, from lane delta_lane.
inline int delta_lane(int inputs) { return 2 * kRecurrenceLanes + (inputs + 15) / 16 * 16; }
inline int record_stride(int inputs, bool backward) {
  return delta_lane(inputs) + (backward ? 2 * kRecurrenceLanes : 0);
}

struct Recurrence {
  bool fast = false;
  int hidden = 0;  // the block's units, lanes 0..hidden-1
  // The block's sum, position by position in SNNS's order: source k >= 0 is
  // input k, source -1-m is context lane m. weight: [position][lane], zero
  // beyond `hidden`. Fast: the first leading_contexts positions are the
  // contexts', the rest the inputs'.
  std::vector<int> source;
  int leading_contexts = 0;
  std::vector<float> weight;
  float bias[kRecurrenceLanes] = {};
  // Context lane m: net = (0 + w0 x0) + w1 x1, the second term only where
  // two_links has bit m; x from lane from0/from1 of the pattern's record
  // (0..15 the block's new outputs, 16..31 the contexts before the update).
  // Unused lanes have zero weights.
  int from0[kRecurrenceLanes] = {}, from1[kRecurrenceLanes] = {};
  float w0[kRecurrenceLanes] = {}, w1[kRecurrenceLanes] = {};
  unsigned two_links = 0;
  // Lane m's sources are lane m of the block and the context itself (as
  // BigNet lays out Elman nets): no lane shuffles for the update.
  bool direct_contexts = false;
  // Fast mode: the contexts' part of the sum as terms of the previous
  // pattern's block lanes (from_h) and contexts (from_c), the update's
  // weights folded in: weight_* 16 lanes per term.
  std::vector<int> from_h, from_c;
  std::vector<float> weight_h, weight_c;
  // The backward step (fast mode): output k = out_bias[k] + sum over block
  // lanes j of out_weight[j][k] h[j], its error signal d[k] = target - output;
  // hidden lane j's error: sum over k of back_weight[k][j] d[k].
  bool backward = false;
  int outputs = 0;
  std::vector<float> out_weight, back_weight;
  float out_bias[kRecurrenceLanes] = {};
};

// A cycle's data. inputs, targets: pattern-major rows. context: the 16
// context lanes, carried from call to call. record: record_stride() floats
// per pattern.
struct RecurrenceData {
  const float* inputs = nullptr;
  int input_count = 0;
  const float* targets = nullptr;
  float* record = nullptr;
  float context[kRecurrenceLanes] = {};
};

// Whether this CPU can run it (AVX-512F and DQ).
bool recurrence_supported();

// Patterns begin..end.
void run_recurrence(const Recurrence& r, RecurrenceData& data, int begin, int end);

// Fast mode's backward step for patterns begin..end, once they are
// recorded: the outputs' error signals (target - output) and the block's
// ((1 - h²) times the back-propagated error) into their record lanes.
// Returns the patterns' SSE; last_output gets the outputs of pattern end - 1.
float run_backward(const Recurrence& r, const RecurrenceData& data, int begin, int end, float* last_output);

// Fast mode's tanh, y[i] for x[i], i < n (what the kernel applies).
void fast_tanh(const float* x, float* y, int n);

// rows[i][p] = records[p][lane i] for i < lanes and p in begin..end: the
// record's lanes as rows across patterns.
void transpose_lanes(const float* records, int stride, int lanes, float* const* rows, int begin, int end);

}  // namespace nets

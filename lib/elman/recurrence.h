#pragma once
// The hidden/context recurrence of an Elman net, pattern after pattern, in
// AVX-512 registers: the one pass of a cycle that cannot run across
// patterns, so the pass everything else waits for (batch_gradient.h).
//
// Shape: one block of at most 16 hidden units sharing one source list, all
// Act_TanH with Out_Identity, summing from input units and contexts; at
// most 16 contexts, Act_Identity/Out_Identity, each with one or two links
// from the block's units or from itself.
//
// Exact: every lane does SNNS's float operations in SNNS's order (plain
// IEEE lanes, no FMA) and tanh is tanh_exact's arithmetic, so every value
// is bit for bit that of the per-pattern loop. Fast: the sums run in
// several chains with fused multiply-adds, the input units' part apart from
// the contexts' (so it does not wait for the previous pattern), and tanh is
// a rational approximation (absolute error under 1e-6).
#include <vector>

namespace elman {

constexpr int kRecurrenceLanes = 16;
// Per pattern: the block's outputs, then the contexts its sums read.
constexpr int kRecordStride = 2 * kRecurrenceLanes;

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
};

// Columns column .. column+length-1 of a row take `length` floats from a
// pattern's record, starting at lane `from`, or (input) from its inputs.
struct RowCopy {
  bool input;
  int from, column, length;
};

// Whether this CPU can run it (AVX-512F and DQ).
bool recurrence_supported();

// Patterns begin..end. inputs: pattern-major rows of input_count floats.
// context: the 16 context lanes, carried from call to call. record:
// kRecordStride floats per pattern.
void run_recurrence(const Recurrence& r, const float* inputs, int input_count, float* context, float* record,
                    int begin, int end);

// Rows of `stride` floats for patterns begin..end, laid out by `copies`
// from the records and the pattern-major inputs (the other columns untouched).
void copy_record_rows(const std::vector<RowCopy>& copies, const float* records, const float* inputs,
                      int input_count, float* rows, int stride, int begin, int end);

}  // namespace elman

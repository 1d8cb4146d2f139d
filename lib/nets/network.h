#pragma once
// An SNNS net, feed-forward or partial-recurrent (Elman/Jordan), as SNNS's
// learning and update functions see it (shared/snns/ELMAN.md §1): flat float
// arrays indexed by unit (unit number minus 1), incoming links in memory
// order as CSR arrays, and the four topological lists.
#include <cstdint>
#include <string>
#include <vector>

#include "formats/network_file.h"
#include "lib/nets/arith.h"

namespace nets {

enum class Kind : std::uint8_t { Input, Hidden, Output, Context };

// Activation and output of every unit: what a JE_ function changes besides
// the weights.
struct NetState {
  std::vector<float> act;
  std::vector<float> out;
};

struct Network {
  int unit_count = 0;
  std::vector<Kind> kind;
  std::vector<std::uint8_t> special;  // si/so: never trained (ELMAN.md §1.1)
  std::vector<ActFunc> act_func;
  std::vector<OutFunc> out_func;
  std::vector<float> bias;
  std::vector<float> initial_act;  // i_act: where every epoch puts the contexts
  std::vector<float> file_act;     // the act column as read
  // Links into unit u: indices link_begin[u] .. link_begin[u+1]-1.
  std::vector<int> link_begin;
  std::vector<int> link_src;  // 0-based source unit
  std::vector<float> weight;
  // ELMAN.md §1.4, 0-based unit indices: inputs and outputs in unit order,
  // hidden units in depth-first post-order from the outputs (SNNS's
  // topological sort); contexts (sh units) only in a partial-recurrent net.
  std::vector<int> inputs, hidden, outputs, contexts;

  int link_count() const { return static_cast<int>(weight.size()); }
  // Trainable parameters are numbered bias u -> u, link l -> unit_count + l.
  int parameter_count() const { return unit_count + link_count(); }

  // Checks the net and builds the lists as SNNS sorts it: a net with context
  // (sh) units as the JE check and sort do (kr_topoCheckJE, kr_topoSortJE),
  // any other as Topological_Order's feed-forward sort (kr_topoSort with
  // TOPOLOGICAL_FF). Either refuses cycles, dead units, input units with
  // incoming links, outputs feeding other (non-context) units, and nets
  // without inputs or outputs; every unit's functions must be in arith.h.
  // Throws std::runtime_error "NAME: what is wrong" (NAME: the file name for
  // messages).
  static Network from_file(const snns::NetworkFile& file, const std::string& name);

  // The state right after loading: act from the file, out = outfunc(act).
  NetState loaded_state() const;

  // Writes weights, biases, initial activations, unit roles and the state's
  // activations back into `file`, which must be the file this net was made
  // from (or a copy; std::logic_error otherwise). Units and links the net
  // has lost to pruning are dropped from the file and the rest renumbered,
  // as SNNS saves a pruned net; everything else is left as it is.
  void store(const NetState& state, snns::NetworkFile& file) const;

  // Pruning (BackpropWeightDecay). The file unit (0-based) each unit was made
  // from; empty: unit u is file unit u, as from_file leaves it.
  std::vector<int> file_unit;
  // SNNS's kr_deleteLink: link l goes, the unit's other links keep their order.
  void remove_link(int l);
  // SNNS's kr_removeUnit with the unit array compacted after it: hidden unit u
  // goes with its links in and out, and the units after it move down one.
  void remove_unit(int u);
  // After links or units went: `hidden` in topological order again, as SNNS
  // sorts the net again before the next learn or test call.
  void sort_hidden();
};

// The net input of unit u from the units' outputs, as its activation
// function forms it (arith.h NetKind), in the links' memory order.
inline float net_input(const Network& net, const std::vector<float>& out, int u) {
  const int begin = net.link_begin[u], end = net.link_begin[u + 1];
  switch (net_kind(net.act_func[u])) {
    case NetKind::Sum: break;
    case NetKind::SumFromBias: {
      float s = net.bias[u];
      for (int l = begin; l < end; ++l) s = s + net.weight[l] * out[net.link_src[l]];
      return s;
    }
    case NetKind::Product: {
      float p = 1.0f;
      for (int l = begin; l < end && p != 0.0f; ++l) p = p * (net.weight[l] * out[net.link_src[l]]);
      return p;
    }
  }
  float s = 0.0f;
  for (int l = begin; l < end; ++l) s = s + net.weight[l] * out[net.link_src[l]];
  return s;
}

// The derivative a learning function takes for unit u. As SNNS's derivative
// functions do, those that read the net input recompute it from the current
// outputs.
inline float unit_derivative(const Network& net, const NetState& state, int u) {
  const ActFunc f = net.act_func[u];
  const float x = derivative_reads_net(f) ? net_input(net, state.out, u) : 0.0f;
  return derivative(f, state.act[u], x, net.bias[u]);
}

inline void update_unit(const Network& net, NetState& state, int u) {
  float a = activation(net.act_func[u], net_input(net, state.out, u), net.bias[u]);
  state.act[u] = a;
  state.out[u] = output(net.out_func[u], a);
}

// ELMAN.md §4.1: contexts back to i_act.
void reset_contexts(const Network& net, NetState& state);

// The functions by their SNNS names ("Act_Logistic", "Out_Clip_01"); an
// unknown or unsupported name throws std::runtime_error
// "activation function not supported: NAME" (or "output function ...").
ActFunc parse_act_func(const std::string& name);
OutFunc parse_out_func(const std::string& name);
const char* act_func_name(ActFunc f);

}  // namespace nets

#include "lib/nets/order.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "formats/number_text.h"

namespace nets {
namespace {

// An input unit visited by an update function: its act stays what the
// pattern gave it, only its output is computed.
void update_input(const Network& net, NetState& state, int u) { state.out[u] = output(net.out_func[u], state.act[u]); }

void visit(const Network& net, NetState& state, int u) {
  if (net.kind[u] == Kind::Input)
    update_input(net, state, u);
  else
    update_unit(net, state, u);
}

void je_update(const Network& net, NetState& st, std::vector<float>& next_context) {
  for (int u : net.inputs) update_input(net, st, u);
  for (int u : net.hidden) update_unit(net, st, u);
  for (int u : net.outputs) update_unit(net, st, u);
  for (size_t k = 0; k < net.contexts.size(); ++k) {
    const int c = net.contexts[k];
    next_context[k] = activation(net.act_func[c], net_input(net, st.out, c), net.bias[c]);
  }
  for (size_t k = 0; k < net.contexts.size(); ++k) {
    const int c = net.contexts[k];
    st.act[c] = next_context[k];
    st.out[c] = output(net.out_func[c], st.act[c]);
  }
}

void set_inputs(const Network& net, NetState& state, const float* inputs) {
  for (size_t k = 0; k < net.inputs.size(); ++k) state.act[net.inputs[k]] = inputs[k];
}

void get_outputs(const Network& net, const NetState& state, float* outputs) {
  for (size_t k = 0; k < net.outputs.size(); ++k) outputs[k] = state.out[net.outputs[k]];
}

}  // namespace

JeOrderState je_order_start(const Network& net, std::optional<float> context_act) {
  JeOrderState s = je_order_continue(net, net.loaded_state());
  if (context_act)
    for (int c : net.contexts) {
      s.units.act[c] = *context_act;
      s.units.out[c] = output(net.out_func[c], *context_act);
    }
  return s;
}

JeOrderState je_order_continue(const Network& net, NetState state) {
  JeOrderState s;
  s.units = std::move(state);
  s.next_context.resize(net.contexts.size());
  return s;
}

void je_order_step(const Network& net, JeOrderState& state, const float* inputs, float* outputs) {
  set_inputs(net, state.units, inputs);
  je_update(net, state.units, state.next_context);
  get_outputs(net, state.units, outputs);
}

namespace {

struct NamedUpdate {
  const char* name;
  UpdateFunction::Kind kind;
};

constexpr NamedUpdate kUpdateFunctions[] = {
    {"Topological_Order", UpdateFunction::TopologicalOrder},
    {"Serial_Order", UpdateFunction::SerialOrder},
    {"Random_Order", UpdateFunction::RandomOrder},
    {"Random_Permutation", UpdateFunction::RandomPermutation},
    {"JE_Order", UpdateFunction::JeOrder},
};

}  // namespace

UpdateFunction UpdateFunction::from_snns(const std::string& name) {
  for (const NamedUpdate& f : kUpdateFunctions)
    if (name == f.name) return {f.kind};
  std::string known;
  for (const NamedUpdate& f : kUpdateFunctions) known += (known.empty() ? "" : ", ") + std::string(f.name);
  throw std::runtime_error("unknown update function '" + name + "' (known: " + known + ")");
}

const char* UpdateFunction::name() const {
  for (const NamedUpdate& f : kUpdateFunctions)
    if (kind == f.kind) return f.name;
  return "";
}

std::vector<std::string> update_function_names() {
  std::vector<std::string> names;
  for (const NamedUpdate& f : kUpdateFunctions) names.emplace_back(f.name);
  return names;
}

UpdateFunction update_function_for(const Network& net, const std::string& file_function,
                                   const std::string& requested) {
  if (!requested.empty()) return UpdateFunction::from_snns(requested);
  if (!net.contexts.empty()) return {UpdateFunction::JeOrder};
  return UpdateFunction::from_snns(file_function);
}

NetUpdate::NetUpdate(const Network& net, UpdateFunction function) : function_(function) {
  if (function.kind == UpdateFunction::TopologicalOrder && !net.contexts.empty())
    throw std::runtime_error(
        "Topological_Order: the net has context units, whose loops SNNS's feed-forward sort refuses (use JE_Order)");
  next_context_.resize(net.contexts.size());
}

std::vector<int> snns_unit_permutation(int units, Drand48& random) {
  const long n = units + 1;  // the units and the end marker in front
  std::vector<int> slots(static_cast<size_t>(n));
  slots[0] = -1;
  for (int u = 0; u < units; ++u) slots[static_cast<size_t>(u) + 1] = u;
  for (long i = 0; i < n; ++i) {
    const long a = random.lrand48() % n;
    const long b = random.lrand48() % n;
    std::swap(slots[static_cast<size_t>(a)], slots[static_cast<size_t>(b)]);
  }
  std::vector<int> order;
  for (size_t k = 1; k < slots.size() && slots[k] != -1; ++k) order.push_back(slots[k]);
  return order;
}

void NetUpdate::step(const Network& net, NetState& state, const float* inputs, float* outputs, Drand48& random) {
  set_inputs(net, state, inputs);
  switch (function_.kind) {
    case UpdateFunction::TopologicalOrder:
      // For a net without contexts this is JE_Order's pass: the same lists.
    case UpdateFunction::JeOrder: je_update(net, state, next_context_); break;
    case UpdateFunction::SerialOrder:
      for (int u = 0; u < net.unit_count; ++u) visit(net, state, u);
      break;
    case UpdateFunction::RandomOrder:
      for (int k = 0; k < net.unit_count; ++k) visit(net, state, static_cast<int>(random.lrand48() % net.unit_count));
      break;
    case UpdateFunction::RandomPermutation:
      if (!permutation_) permutation_ = snns_unit_permutation(net.unit_count, random);
      for (int u : *permutation_) visit(net, state, u);
      break;
  }
  get_outputs(net, state, outputs);
}

snns::ResultFile result_file(const Network& net, NetUpdate& update, NetState& state, const PatternData& patterns,
                             const ResultOptions& options, Drand48& random) {
  const int end = options.end == 0 ? patterns.pattern_count() : options.end;
  if (options.start < 1 || end > patterns.pattern_count() || end < options.start)
    throw std::runtime_error("invalid pattern range " + std::to_string(options.start) + ".." + std::to_string(end) +
                             " for " + std::to_string(patterns.pattern_count()) + " patterns");
  snns::ResultFile file;
  file.input_units = file.output_units = 0;
  // SNNS counts special input and output units twice in the header (FORMATS.md §3.5).
  for (int u : net.inputs) file.input_units += net.special[u] ? 2 : 1;
  for (int u : net.outputs) file.output_units += net.special[u] ? 2 : 1;
  file.start_pattern = options.start;
  file.end_pattern = end;
  file.include_input = options.include_input;
  file.include_target = options.include_target;
  // Every sub-pattern of the patterns start..end, numbered as in the file.
  for (int p = patterns.first_sub_pattern(options.start - 1); p < patterns.first_sub_pattern(end); ++p) {
    snns::ResultBlock block;
    block.pattern = patterns.pattern_number(p);
    block.subpattern = patterns.sub_pattern_number(p);
    const float* in = patterns.input_of(p);
    const float* target = patterns.target_of(p);
    if (options.include_input) block.input.assign(in, in + patterns.inputs);
    if (options.include_target) block.target.assign(target, target + patterns.outputs);
    block.output.resize(net.outputs.size());
    update.step(net, state, in, block.output.data(), random);
    file.blocks.push_back(std::move(block));
  }
  return file;
}

snns::ResultFile result_file(const Network& net, JeOrderState& state, const PatternData& patterns,
                             const ResultOptions& options) {
  NetUpdate update(net, {UpdateFunction::JeOrder});
  Drand48 unused;  // JE_Order draws nothing
  return result_file(net, update, state.units, patterns, options, unused);
}

std::string outputs_tsv(const snns::ResultFile& result) {
  std::string text;
  for (const snns::ResultBlock& block : result.blocks) {
    for (size_t k = 0; k < block.output.size(); ++k) {
      if (k) text += '\t';
      text += snns::printf_text("%.9g", block.output[k]);
    }
    text += '\n';
  }
  return text;
}

}  // namespace nets

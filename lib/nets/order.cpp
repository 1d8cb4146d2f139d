#include "lib/nets/order.h"

#include <stdexcept>
#include <string>

#include "formats/number_text.h"

namespace nets {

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
  NetState& st = state.units;
  for (size_t k = 0; k < net.inputs.size(); ++k) {
    const int u = net.inputs[k];
    st.act[u] = inputs[k];
    st.out[u] = output(net.out_func[u], inputs[k]);
  }
  for (int u : net.hidden) update_unit(net, st, u);
  for (int u : net.outputs) update_unit(net, st, u);
  for (size_t k = 0; k < net.contexts.size(); ++k) {
    const int c = net.contexts[k];
    state.next_context[k] = activation(net.act_func[c], net_input(net, st.out, c), net.bias[c]);
  }
  for (size_t k = 0; k < net.contexts.size(); ++k) {
    const int c = net.contexts[k];
    st.act[c] = state.next_context[k];
    st.out[c] = output(net.out_func[c], st.act[c]);
  }
  for (size_t k = 0; k < net.outputs.size(); ++k) outputs[k] = st.out[net.outputs[k]];
}

snns::ResultFile result_file(const Network& net, JeOrderState& state, const PatternData& patterns,
                             const ResultOptions& options) {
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
    je_order_step(net, state, in, block.output.data());
    file.blocks.push_back(std::move(block));
  }
  return file;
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

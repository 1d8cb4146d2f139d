#include "lib/nets/init.h"

#include <stdexcept>
#include <string>

namespace nets {

JeWeightsOptions JeWeightsOptions::from_snns(const std::vector<float>& params) {
  if (params.size() != 5)
    throw std::runtime_error("JE_Weights takes exactly 5 parameters (min max self-weight context-weight "
                             "context-activation), got " + std::to_string(params.size()));
  return {params[0], params[1], params[2], params[3], params[4]};
}

void je_weights(Network& net, NetState& state, const JeWeightsOptions& options, Drand48& random) {
  const float range = options.max - options.min;
  auto draw = [&] { return static_cast<float>(random.drand48()) * range + options.min; };
  for (int u = 0; u < net.unit_count; ++u) {
    if (net.kind[u] == Kind::Context) {
      net.bias[u] = 0.5f;
      net.initial_act[u] = state.act[u] = options.context_act;
      state.out[u] = options.context_act;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l)
        net.weight[l] = net.link_src[l] == u ? options.self_weight : options.context_weight;
    } else {
      net.bias[u] = draw();
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) net.weight[l] = draw();
    }
  }
}

}  // namespace nets

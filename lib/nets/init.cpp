#include "lib/nets/init.h"

#include <stdexcept>
#include <string>

namespace nets {
namespace {

// SNNS's IS_SPECIAL_UNIT: si, so and sh units are left alone by
// Randomize_Weights and Random_Weights_Perc (no draw either).
bool is_special(const Network& net, int u) { return net.special[u] != 0 || net.kind[u] == Kind::Context; }

// batchman's setInitFunc fills the parameters not given with 1.0, -1.0.
void min_max(const char* function, const std::vector<float>& params, float& min, float& max) {
  if (params.size() > 2)
    throw std::runtime_error(std::string(function) + " takes at most 2 parameters (min max), got " +
                             std::to_string(params.size()));
  if (params.size() > 0) min = params[0];
  if (params.size() > 1) max = params[1];
}

}  // namespace

JeWeightsOptions JeWeightsOptions::from_snns(const std::vector<float>& params) {
  if (params.size() != 5)
    throw std::runtime_error("JE_Weights takes exactly 5 parameters (min max self-weight context-weight "
                             "context-activation), got " + std::to_string(params.size()));
  return {params[0], params[1], params[2], params[3], params[4]};
}

RandomizeWeightsOptions RandomizeWeightsOptions::from_snns(const std::vector<float>& params) {
  RandomizeWeightsOptions options;
  min_max("Randomize_Weights", params, options.min, options.max);
  return options;
}

RandomWeightsPercOptions RandomWeightsPercOptions::from_snns(const std::vector<float>& params) {
  RandomWeightsPercOptions options;
  min_max("Random_Weights_Perc", params, options.min, options.max);
  return options;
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

void randomize_weights(Network& net, const RandomizeWeightsOptions& options, Drand48& random) {
  // The float range is what SNNS tests against zero.
  const float range = options.max - options.min;
  auto value = [&] { return range == 0.0f ? options.min : static_cast<float>(random.drand48()) * range + options.min; };
  for (int u = 0; u < net.unit_count; ++u) {
    if (is_special(net, u)) continue;
    net.bias[u] = value();
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) net.weight[l] = value();
  }
}

void random_weights_perc(Network& net, const RandomWeightsPercOptions& options, Drand48& random) {
  const float range = options.max - options.min;
  for (int u = 0; u < net.unit_count; ++u) {
    if (is_special(net, u)) continue;
    const int begin = net.link_begin[u], end = net.link_begin[u + 1];
    if (range == 0.0f) {
      net.bias[u] = options.min;
      for (int l = begin; l < end; ++l) net.weight[l] = options.min;
      continue;
    }
    net.bias[u] = 0.0f;
    if (begin == end) continue;
    // SNNS counts the links into a float and divides both ends by it, each
    // quotient and the difference rounded to float.
    const float n = static_cast<float>(end - begin);
    const float low = options.min / n;
    const float width = options.max / n - low;
    for (int l = begin; l < end; ++l) net.weight[l] = static_cast<float>(random.drand48()) * width + low;
  }
}

InitSpec InitSpec::from_snns(const std::string& name, const std::vector<float>& params) {
  if (name == "JE_Weights") return {JeWeightsOptions::from_snns(params)};
  if (name == "Randomize_Weights") return {RandomizeWeightsOptions::from_snns(params)};
  if (name == "Random_Weights_Perc") return {RandomWeightsPercOptions::from_snns(params)};
  std::string known;
  for (const std::string& n : init_function_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown init function '" + name + "' (known: " + known + ")");
}

const char* InitSpec::name() const {
  switch (options.index()) {
    case 0: return "JE_Weights";
    case 1: return "Randomize_Weights";
    default: return "Random_Weights_Perc";
  }
}

std::vector<std::string> init_function_names() { return {"JE_Weights", "Randomize_Weights", "Random_Weights_Perc"}; }

void initialise(const InitSpec& spec, Network& net, NetState& state, Drand48& random) {
  if (auto* je = std::get_if<JeWeightsOptions>(&spec.options))
    je_weights(net, state, *je, random);
  else if (auto* rw = std::get_if<RandomizeWeightsOptions>(&spec.options))
    randomize_weights(net, *rw, random);
  else
    random_weights_perc(net, std::get<RandomWeightsPercOptions>(spec.options), random);
}

}  // namespace nets

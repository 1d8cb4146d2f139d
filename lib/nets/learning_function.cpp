#include "lib/nets/learning_function.h"

#include <functional>
#include <stdexcept>
#include <utility>

#include "lib/nets/backprop.h"
#include "lib/nets/quickprop.h"
#include "lib/nets/rprop.h"
#include "lib/nets/scg.h"
#include "lib/nets/training.h"

namespace nets {
namespace {

using Factory = std::function<std::unique_ptr<LearningFunction>(const std::string&, const std::vector<float>&,
                                                                const LearningSetup&)>;

std::unique_ptr<LearningFunction> je_function(const std::string& name, const std::vector<float>& params,
                                              const LearningSetup& setup) {
  return std::make_unique<JeTrainer>(LearnSpec::from_snns(name, params), setup.fast);
}

// A function that takes only its parameters.
template <std::unique_ptr<LearningFunction> (*make)(const std::vector<float>&)>
std::unique_ptr<LearningFunction> plain(const std::string&, const std::vector<float>& params, const LearningSetup&) {
  return make(params);
}

// SNNS's names, in the order --help lists them.
const std::vector<std::pair<std::string, Factory>>& learning_functions() {
  static const std::vector<std::pair<std::string, Factory>> functions = {
      {"JE_Rprop", je_function},
      {"JE_BP", je_function},
      {"JE_BP_Momentum", je_function},
      {"JE_Quickprop", je_function},
      {"Std_Backpropagation", plain<make_backprop>},
      {"BackpropMomentum", plain<make_backprop_momentum>},
      {"BackpropWeightDecay", plain<make_backprop_weight_decay>},
      {"BackpropBatch", plain<make_backprop_batch>},
      {"BackpropChunk", plain<make_backprop_chunk>},
      {"Rprop", plain<make_rprop>},
      {"Quickprop", plain<make_quickprop>},
      {"SCG", plain<make_scg>},
  };
  return functions;
}

}  // namespace

std::unique_ptr<LearningFunction> make_learning_function(const std::string& name, const std::vector<float>& params,
                                                         const LearningSetup& setup) {
  for (const auto& [known, factory] : learning_functions())
    if (known == name) return factory(name, params, setup);
  std::string list;
  for (const auto& entry : learning_functions()) list += (list.empty() ? "" : ", ") + entry.first;
  throw std::runtime_error("learning function not supported: " + name + " (supported: " + list + ")");
}

std::vector<std::string> learning_function_names() {
  std::vector<std::string> names;
  for (const auto& entry : learning_functions()) names.push_back(entry.first);
  return names;
}

}  // namespace nets

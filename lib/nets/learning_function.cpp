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

// SNNS's names, in the order --help lists them.
const std::vector<std::pair<std::string, Factory>>& learning_functions() {
  static const std::vector<std::pair<std::string, Factory>> functions = {
      {"JE_Rprop", je_function},
      {"JE_BP", je_function},
      {"JE_BP_Momentum", je_function},
      {"JE_Quickprop", je_function},
      {"Std_Backpropagation", [](const std::string&, const std::vector<float>& p, const LearningSetup&) { return make_backprop(p); }},
      {"BackpropMomentum", [](const std::string&, const std::vector<float>& p, const LearningSetup&) { return make_backprop_momentum(p); }},
      {"Rprop", [](const std::string&, const std::vector<float>& p, const LearningSetup&) { return make_rprop(p); }},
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

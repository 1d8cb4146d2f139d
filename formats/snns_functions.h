#pragma once
// Names of the functions SNNS 4.3's kernel function table knows, by kind.
// The .net reader refuses any other name, as SNNS does ("Invalid learning
// function", "Invalid unit activation function", ...).
#include <string_view>

namespace snns {

enum class FunctionKind {
  Activation,
  Output,
  Site,
  Learning,
  Update,
  Pruning,
  // Learning functions PruningFeedForward may use underneath (flagged as
  // feed-forward learning functions in SNNS's table).
  FeedForwardLearning,
};

bool is_snns_function(FunctionKind kind, std::string_view name);

}  // namespace snns

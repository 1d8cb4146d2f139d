#include "lib/nets/pattern_order.h"

#include <numeric>

namespace nets {

const std::vector<int>& PatternOrder::next(const PatternData& patterns) {
  order_.resize(static_cast<size_t>(patterns.count));
  std::iota(order_.begin(), order_.end(), 0);
  return order_;
}

}  // namespace nets

#include "lib/nets/pattern_order.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace nets {

void PatternOrder::permute(std::vector<int>& v) {
  // SNNS's shuffle: entry i swaps with entry i + lrand48() % (n − i).
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) std::swap(v[i], v[i + static_cast<int>(random_->lrand48() % (n - i))]);
}

void PatternOrder::switch_to(const PatternData& patterns) {
  if (current_ == &patterns) return;
  current_ = &patterns;
  patterns_.clear();
  subs_.clear();
  chunks_.clear();
}

void PatternOrder::shuffle_chunks(const PatternData& patterns) {
  const int g = patterns.global_chunks;
  if (chunks_.empty()) {
    // As loading left them: each class's patterns, repeated to fill its
    // share of the epoch.
    for (const PatternClass& c : patterns.classes) {
      const size_t sa = c.members.size();
      std::vector<int> list(std::max(sa, static_cast<size_t>(g) * c.chunk_amount));
      for (size_t j = 0; j < list.size(); ++j) list[j] = c.members[j % sa];
      chunks_.push_back(std::move(list));
    }
  }
  for (size_t k = 0; k < patterns.classes.size(); ++k) {
    const PatternClass& c = patterns.classes[k];
    if (c.chunk_amount <= 0) continue;
    std::vector<int>& list = chunks_[k];
    const int sa = static_cast<int>(c.members.size());
    const int total = g * c.chunk_amount;
    const int copies = 1 + (total - 1) / sa;
    const int last_part = total - (copies - 1) * sa;
    std::vector<int> block(list.begin(), list.begin() + sa);
    // Every further copy of the class is a new permutation of the first
    // block; the first block is then permuted once more.
    for (int i = 1; i < copies; ++i) {
      permute(block);
      std::copy(block.begin(), block.begin() + (i == copies - 1 ? last_part : sa), list.begin() + i * sa);
    }
    permute(block);
    std::copy(block.begin(), block.end(), list.begin());
  }
}

void PatternOrder::order_patterns(const PatternData& patterns, int first, int last) {
  if (!patterns.redistribution) {
    if (patterns_.empty() || first != first_ || last != last_) {
      patterns_.resize(static_cast<size_t>(last - first + 1));
      std::iota(patterns_.begin(), patterns_.end(), first);
      first_ = first;
      last_ = last;
    }
    if (options_.shuffle) permute(patterns_);
    return;
  }
  if (options_.shuffle) {
    shuffle_chunks(patterns);
  } else if (!patterns_.empty() && first == first_ && last == last_) {
    return;
  }
  // The virtual sequence from the chunk lists, positions first..last; the
  // order holds file patterns, as SNNS's does.
  std::vector<size_t> taken(patterns.classes.size(), 0);
  patterns_.clear();
  const std::vector<int> walk = chunk_walk(patterns.classes, patterns.global_chunks);
  for (int pos = 0; pos <= last; ++pos) {
    const int c = walk[pos];
    const int p = chunks_.empty() ? patterns.classes[c].members[taken[c] % patterns.classes[c].members.size()]
                                  : chunks_[c][taken[c]];
    ++taken[c];
    if (pos >= first) patterns_.push_back(patterns.first_virtual[p]);
  }
  first_ = first;
  last_ = last;
}

void PatternOrder::order_sub_patterns(int n_sub) {
  if (static_cast<int>(subs_.size()) != n_sub) {
    subs_.resize(static_cast<size_t>(n_sub));
    std::iota(subs_.begin(), subs_.end(), 0);
  }
  if (options_.sub_shuffle) permute(subs_);
}

void PatternOrder::prepare(const PatternData& patterns, int first, int last) {
  if (first < 0 || last >= patterns.pattern_count() || last < first)
    throw std::runtime_error("pattern range " + std::to_string(first + 1) + ".." + std::to_string(last + 1) +
                             " outside the " + std::to_string(patterns.pattern_count()) + " patterns");
  switch_to(patterns);
  if (options_.shuffle && options_.sub_shuffle) return;
  order_patterns(patterns, first, last);
  const int v = patterns_.front();
  order_sub_patterns(patterns.first_sub_pattern(v + 1) - patterns.first_sub_pattern(v));
}

const std::vector<int>& PatternOrder::next(const PatternData& patterns) {
  order_.clear();
  if (patterns.count == 0) return order_;
  if (options_.shuffle && options_.sub_shuffle) {
    switch_to(patterns);
    for (int i = 0; i < patterns.count; ++i) order_.push_back(static_cast<int>(random_->lrand48() % patterns.count));
    return order_;
  }
  prepare(patterns, 0, patterns.pattern_count() - 1);
  // SNNS orders a pattern's sub-patterns when it comes up; the first
  // pattern's were ordered by prepare.
  for (size_t k = 0; k < patterns_.size(); ++k) {
    const int v = patterns_[k];
    const int begin = patterns.first_sub_pattern(v);
    if (k > 0) order_sub_patterns(patterns.first_sub_pattern(v + 1) - begin);
    for (int s : subs_) order_.push_back(begin + s);
  }
  return order_;
}

}  // namespace nets

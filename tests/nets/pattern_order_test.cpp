// PatternOrder against a slow, literal model of kr_newpattern.c's order
// globals, and the draw counts ELMAN.md §10 verified on SNNS.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/nets/pattern_order.h"

namespace {

using nets::Drand48;
using nets::PatternData;
using nets::PatternOrder;
using nets::PatternOrderOptions;

// A set whose pattern v has subs[v] sub-patterns (data as PatternData keeps it).
PatternData with_sub_patterns(const std::vector<int>& subs) {
  PatternData d;
  d.inputs = 1;
  d.patterns = static_cast<int>(subs.size());
  d.pattern_begin.push_back(0);
  for (size_t v = 0; v < subs.size(); ++v) {
    for (int s = 0; s < subs[v]; ++s) {
      d.input.push_back(static_cast<float>(d.count++));
      d.pattern_no.push_back(static_cast<int>(v) + 1);
      d.sub_no.push_back(s + 1);
    }
    d.pattern_begin.push_back(d.count);
  }
  return d;
}

// SNNS's order globals, one call spelled out step by step: np_pat_train_order
// and np_sub_pat_train_order survive between calls and are only refilled
// 0, 1, 2, ... when their size changes.
struct SnnsOrderModel {
  bool shuffle, sub_shuffle;
  std::vector<int> pat_order, sub_order;

  void fisher_yates(std::vector<int>& a, Drand48& r) {
    for (size_t i = 0; i < a.size(); ++i) {
      const long s = r.lrand48() % static_cast<long>(a.size() - i);
      const int h = a[i];
      a[i] = a[i + s];
      a[i + s] = h;
    }
  }
  void sub_entries(int n, Drand48& r) {
    if (static_cast<int>(sub_order.size()) != n) {
      sub_order.clear();
      for (int i = 0; i < n; ++i) sub_order.push_back(i);
    }
    if (sub_shuffle) fisher_yates(sub_order, r);
  }
  // The (pattern, sub-pattern) pairs of one learning call.
  std::vector<std::pair<int, int>> call(const std::vector<int>& subs, Drand48& r) {
    std::vector<std::pair<int, int>> out;
    int total = 0;
    for (int n : subs) total += n;
    if (shuffle && sub_shuffle) {
      for (int k = 0; k < total; ++k) {
        int n = static_cast<int>(r.lrand48() % total), p = 0;
        while (n >= subs[p]) n -= subs[p++];
        out.push_back({p, n});
      }
      return out;
    }
    if (pat_order.size() != subs.size()) {
      pat_order.clear();
      for (size_t i = 0; i < subs.size(); ++i) pat_order.push_back(static_cast<int>(i));
    }
    if (shuffle) fisher_yates(pat_order, r);
    sub_entries(subs[pat_order[0]], r);
    for (size_t k = 0; k < pat_order.size(); ++k) {
      if (k > 0) sub_entries(subs[pat_order[k]], r);
      for (int s : sub_order) out.push_back({pat_order[k], s});
    }
    return out;
  }
};

std::vector<std::pair<int, int>> pairs(const PatternData& d, const std::vector<int>& order) {
  std::vector<std::pair<int, int>> out;
  for (int i : order) out.push_back({d.pattern_no[i] - 1, d.sub_no[i] - 1});
  return out;
}

// How many numbers `generator` has drawn beyond a fresh one of `seed`.
int draws_since(long seed, Drand48 generator) {
  Drand48 fresh(seed);
  const long target = generator.lrand48();
  for (int n = 0; n < 100000; ++n)
    if (fresh.lrand48() == target) return n;
  return -1;
}

void expect_like_snns(const std::vector<int>& subs, PatternOrderOptions options, int calls) {
  const PatternData d = with_sub_patterns(subs);
  Drand48 ours(7), theirs(7);
  PatternOrder order(options, ours);
  SnnsOrderModel model{options.shuffle, options.sub_shuffle, {}, {}};
  for (int c = 0; c < calls; ++c) {
    EXPECT_EQ(pairs(d, order.next(d)), model.call(subs, theirs)) << "call " << c;
    EXPECT_EQ(ours.lrand48(), theirs.lrand48()) << "call " << c;  // same draws, and as many
  }
}

TEST(PatternOrder, FileOrderDrawsNothing) {
  const PatternData d = with_sub_patterns({2, 1, 3});
  Drand48 r(3);
  PatternOrder order({}, r);
  EXPECT_EQ(order.next(d), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(draws_since(3, r), 0);
}

TEST(PatternOrder, ShuffledPatternsLikeSnns) {
  expect_like_snns({1, 1, 1, 1, 1, 1, 1}, {true, false}, 4);
  expect_like_snns({2, 3, 1, 2}, {true, false}, 3);
}

TEST(PatternOrder, ShuffledSubPatternsLikeSnns) { expect_like_snns({3, 3, 2, 3}, {false, true}, 3); }

TEST(PatternOrder, BothShuffledDrawSubPatternsWithReplacement) { expect_like_snns({3, 1, 2}, {true, true}, 3); }

TEST(PatternOrder, ShuffleContinuesFromTheLastOrder) {
  // The second call permutes the first call's order, not file order.
  const PatternData d = with_sub_patterns({1, 1, 1, 1, 1});
  Drand48 r(11);
  PatternOrder order({true, false}, r);
  const std::vector<int> first = order.next(d);
  const std::vector<int> second = order.next(d);
  Drand48 check(11);
  for (int i = 0; i < 5; ++i) check.lrand48();
  std::vector<int> expected = first;
  for (int i = 0; i < 5; ++i) std::swap(expected[i], expected[i + check.lrand48() % (5 - i)]);
  EXPECT_EQ(second, expected);
}

TEST(PatternOrder, AnotherSetStartsAgainFromFileOrder) {
  const PatternData a = with_sub_patterns({1, 1, 1, 1});
  const PatternData b = with_sub_patterns({1, 1, 1, 1});
  Drand48 r(5), fresh(5);
  PatternOrder order({true, false}, r);
  order.next(a);
  const std::vector<int> on_b = order.next(b);
  PatternOrder other({true, false}, fresh);
  for (int i = 0; i < 4; ++i) fresh.lrand48();  // the same draws, from file order
  EXPECT_EQ(on_b, other.next(b));
}

TEST(PatternOrder, PreparationDrawsAsElmanMdSection10Says) {
  // "after one shuffled JE_Rprop cycle on 16 patterns, JE_Weights equals
  // 'seed, skip 16, draw'"; sub-pattern shuffling alone: one number per
  // sub-pattern of the first pattern; both: nothing.
  const PatternData sixteen = with_sub_patterns(std::vector<int>(16, 1));
  const PatternData variable = with_sub_patterns({4, 2});
  struct Case {
    PatternOrderOptions options;
    const PatternData* data;
    int draws;
  };
  for (const Case& c : {Case{{true, false}, &sixteen, 16}, Case{{false, true}, &sixteen, 1},
                        Case{{true, true}, &sixteen, 0}, Case{{false, true}, &variable, 4}}) {
    Drand48 r(42);
    PatternOrder order(c.options, r);
    order.prepare(*c.data, 0, c.data->patterns - 1);
    EXPECT_EQ(draws_since(42, r), c.draws);
  }
  // JE_ functions' block size B: (0, B) draws B + 1.
  Drand48 r(42);
  PatternOrder order({true, false}, r);
  order.prepare(sixteen, 0, 4);
  EXPECT_EQ(draws_since(42, r), 5);
  EXPECT_THROW(order.prepare(sixteen, 0, 16), std::runtime_error);
}

// Classes b a b b a with redistribution [ 1 2 ]: chunks b b a, two per epoch.
PatternData classes() {
  return PatternData::from_set(snns::read_pattern_file("SNNS pattern definition file V4.2\ngenerated at now\n\n"
                                                       "No. of patterns : 5\nNo. of input units : 1\n"
                                                       "No. of output units : 1\nNo. of classes : 2\n"
                                                       "Class redistribution : [ 1 2 ]\n"
                                                       "1 0 b\n2 0 a\n3 0 b\n4 0 b\n5 0 a\n",
                                                       "c.pat"),
                               "c.pat");
}

std::vector<float> inputs_in(const PatternData& d, const std::vector<int>& order) {
  std::vector<float> v;
  for (int i : order) v.push_back(*d.input_of(i));
  return v;
}

TEST(PatternOrder, RedistributionInFileOrderIsTheVirtualSequence) {
  const PatternData d = classes();
  Drand48 r(1);
  PatternOrder order({}, r);
  EXPECT_EQ(inputs_in(d, order.next(d)), (std::vector<float>{1, 3, 2, 4, 1, 5}));
  EXPECT_EQ(draws_since(1, r), 0);
}

TEST(PatternOrder, RedistributionShuffledReshufflesTheChunkLists) {
  // Classes in name order: a's list (2 patterns, 2 places in an epoch) is
  // permuted once; b's (3 patterns, 4 places) is permuted for its partial
  // copy and then once more. The epoch's chunks b b a then take the lists'
  // entries in turn.
  const PatternData d = classes();
  for (int call = 0; call < 3; ++call) {
    Drand48 r(9 + call), check(9 + call);
    PatternOrder order({true, false}, r);
    const std::vector<float> got = inputs_in(d, order.next(d));
    auto permute = [&](std::vector<int>& v) {
      for (size_t i = 0; i < v.size(); ++i) std::swap(v[i], v[i + check.lrand48() % (v.size() - i)]);
    };
    std::vector<int> a{1, 4}, b{0, 2, 3};
    permute(a);
    permute(b);
    const int copied = b[0];
    permute(b);
    const std::vector<int> b_list{b[0], b[1], b[2], copied};
    const std::vector<int> epoch{b_list[0], b_list[1], a[0], b_list[2], b_list[3], a[1]};
    std::vector<float> expected;
    for (int p : epoch) expected.push_back(static_cast<float>(p + 1));
    EXPECT_EQ(got, expected);
    EXPECT_EQ(draws_since(9 + call, r), 8);
  }
}

}  // namespace

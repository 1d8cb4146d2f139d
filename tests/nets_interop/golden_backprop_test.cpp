// The backpropagation family against SNNS 4.3's own runs in
// shared/golden/train-ff, at library level: SSE/MSE/SSEPU of every cycle as
// batchman printed them, the saved nets and the result file.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "formats/result_file.h"
#include "lib/nets/backprop.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "lib/nets/random.h"
#include "lib/nets/training.h"
#include "support/test_support.h"

// Named: the suite is compiled as a unity build.
namespace golden_backprop {

using namespace nets;
using test_support::read_file;
using test_support::shared_path;
using test_support::without_timestamps;

std::vector<float> numbers(std::string list) {
  for (char& c : list)
    if (c == ',') c = ' ';
  std::istringstream in(list);
  std::vector<float> out;
  for (float v; in >> v;) out.push_back(v);
  return out;
}

std::string g(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::unique_ptr<LearningFunction> make(const std::string& name, const std::vector<float>& params) {
  if (name == "Std_Backpropagation") return make_backprop(params);
  if (name == "BackpropMomentum") return make_backprop_momentum(params);
  if (name == "BackpropWeightDecay") return make_backprop_weight_decay(params);
  if (name == "BackpropBatch") return make_backprop_batch(params);
  if (name == "BackpropChunk") return make_backprop_chunk(params);
  ADD_FAILURE() << "not a backprop function: " << name;
  return nullptr;
}

// The pattern order and the init functions belong to the session
// (PatternOrder, the init functions), built in parallel with these; this
// test restates SNNS's draws for them in a few lines so that it pins the
// learning functions alone. kr_np_order_pat_entries: the previous
// permutation shuffled again in place.
struct SnnsShuffle {
  Drand48& random;
  bool shuffle;
  std::vector<int> order;
  const std::vector<int>& next(int count) {
    if (static_cast<int>(order.size()) != count) {
      order.resize(static_cast<size_t>(count));
      for (int i = 0; i < count; ++i) order[i] = i;
    }
    for (int i = 0; shuffle && i < count; ++i)
      std::swap(order[i], order[i + static_cast<int>(random.lrand48() % (count - i))]);
    return order;
  }
};

// INIT_randomizeWeights and INIT_randomizeWeights_perc, float arithmetic.
void init_weights(const std::string& function, const std::vector<float>& p, Network& net, Drand48& random) {
  ASSERT_TRUE(function == "Randomize_Weights" || function == "Random_Weights_Perc") << function;
  const bool perc = function == "Random_Weights_Perc";
  for (int u = 0; u < net.unit_count; ++u) {
    const float ar = static_cast<float>(net.link_begin[u + 1] - net.link_begin[u]);
    net.bias[u] = perc ? 0.0f : static_cast<float>(random.drand48()) * (p[1] - p[0]) + p[0];
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l)
      net.weight[l] = perc ? static_cast<float>(random.drand48()) * (p[1] / ar - p[0] / ar) + (p[0] / ar)
                           : static_cast<float>(random.drand48()) * (p[1] - p[0]) + p[0];
  }
}

std::string result_text(const Network& net, const NetState& state, const PatternData& patterns) {
  JeOrderState after = je_order_continue(net, state);
  ResultOptions options;
  options.include_input = options.include_target = true;
  return without_timestamps(snns::write_result_file(result_file(net, after, patterns, options), "x"));
}

std::string errors_row(const std::string& first, float sse, const PatternData& patterns, const Network& net) {
  const Errors e = Errors::of(sse, patterns.count, static_cast<int>(net.outputs.size()));
  return first + "\t" + g(e.sse) + "\t" + g(e.mse) + "\t" + g(e.ssepu);
}

// Runs the case as its run.bat does and compares every printed row, every
// saved net and the result files.
void run_case(const std::string& name) {
  const std::string dir = shared_path("golden/train-ff/" + name);
  auto kv = test_support::read_case(dir);
  LoadedNet loaded = load_net(read_file(dir + "/start.net"), "start.net");
  PatternData patterns = load_patterns(read_file(dir + "/" + kv["train"]), kv["train"]);
  auto lf = make(kv["learn_func"], numbers(kv["learn_params"]));
  ASSERT_TRUE(lf);
  loaded.file.learning_function = lf->name();
  Network net = loaded.net;
  NetState state = net.loaded_state();
  Drand48 random(kv.count("seed") ? std::stol(kv["seed"]) : 0);
  if (kv.count("init_func")) {
    init_weights(kv["init_func"], numbers(kv["init_params"]), net, random);
    lf->network_initialised();
    EXPECT_EQ(without_timestamps(net_text(loaded, net, state)), without_timestamps(read_file(dir + "/init.net")));
  }
  SnnsShuffle order{random, kv["shuffle"] == "on", {}};

  std::istringstream golden(read_file(dir + "/errors.tsv"));
  std::string row;
  std::getline(golden, row);  // header
  std::istringstream saved(kv["saved_at"]);
  int next_save = 0;
  saved >> next_save;
  const int cycles = std::stoi(kv["cycles"]);
  for (int c = 1; c <= cycles; ++c) {
    const float sse = lf->train_cycle(net, state, patterns, order.next(patterns.count));
    ASSERT_TRUE(std::getline(golden, row));
    ASSERT_EQ(errors_row(std::to_string(c), sse, patterns, net), row) << "cycle " << c;
    if (c == next_save) {
      EXPECT_EQ(without_timestamps(net_text(loaded, net, state)),
                without_timestamps(read_file(dir + "/trained_" + std::to_string(c) + ".net")))
          << "trained_" << c;
      if (!(saved >> next_save)) next_save = 0;
    }
  }
  EXPECT_EQ(result_text(net, state, patterns), without_timestamps(read_file(dir + "/train.res")));
  if (kv.count("test")) {
    PatternData test = load_patterns(read_file(dir + "/" + kv["test"]), kv["test"]);
    const float sse = lf->test(net, state, test, order.next(test.count));
    ASSERT_TRUE(std::getline(golden, row));
    EXPECT_EQ(errors_row("test", sse, test, net), row);
    EXPECT_EQ(result_text(net, state, test), without_timestamps(read_file(dir + "/test.res")));
  }
  EXPECT_FALSE(std::getline(golden, row)) << "rows left: " << row;
}

TEST(GoldenBackprop, XorStdBackpropagation) {
  REQUIRE_SHARED();
  run_case("xor-bp");
}

TEST(GoldenBackprop, XorShuffledFromRandomizeWeights) {
  REQUIRE_SHARED();
  run_case("xor-bp-shuffle");
}

TEST(GoldenBackprop, EncoderMomentum) {
  REQUIRE_SHARED();
  run_case("encoder-momentum");
}

TEST(GoldenBackprop, LettersWeightDecayShuffled) {
  REQUIRE_SHARED();
  run_case("letters-wd");
}

TEST(GoldenBackprop, PatmatBackpropBatch) {
  REQUIRE_SHARED();
  run_case("patmat-batch");
}

// Shortcut links from the inputs to the outputs, Random_Weights_Perc and a
// test set (testNet with the order drawn after the last cycle's).
TEST(GoldenBackprop, ShortcutsWithTestSet) {
  REQUIRE_SHARED();
  run_case("short-perc");
}

}  // namespace golden_backprop

// The backpropagation family against SNNS 4.3's own runs in
// shared/golden/train-ff, at library level: SSE/MSE/SSEPU of every cycle as
// batchman printed them, the saved nets and the result file.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "formats/result_file.h"
#include "lib/nets/backprop.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "lib/nets/pattern_order.h"
#include "lib/nets/training.h"
#include "support/test_support.h"

// Named: the suite is compiled as a unity build.
namespace golden_backprop {

using namespace nets;
using test_support::read_file;
using test_support::shared_path;
using test_support::without_timestamps;

std::map<std::string, std::string> read_case(const std::string& dir) {
  std::map<std::string, std::string> kv;
  std::istringstream in(read_file(dir + "/case.txt"));
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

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

// Runs the case from `start` (its start.net, or init.net where SNNS ran
// initNet() first) and compares every printed row and saved file.
void run_case(const std::string& name, const std::string& start) {
  const std::string dir = shared_path("golden/train-ff/" + name);
  auto kv = read_case(dir);
  LoadedNet loaded = load_net(read_file(dir + "/" + start), start);
  PatternData patterns = load_patterns(read_file(dir + "/" + kv["train"]), kv["train"]);
  auto lf = make(kv["learn_func"], numbers(kv["learn_params"]));
  ASSERT_TRUE(lf);
  loaded.file.learning_function = lf->name();
  Network net = loaded.net;
  NetState state = net.loaded_state();
  Drand48 random(kv.count("seed") ? std::stol(kv["seed"]) : 0);
  PatternOrder order({kv["shuffle"] == "on", false}, random);

  std::istringstream golden(read_file(dir + "/errors.tsv"));
  std::string row;
  std::getline(golden, row);  // header
  std::istringstream saved(kv["saved_at"]);
  int next_save = 0;
  saved >> next_save;
  const int cycles = std::stoi(kv["cycles"]);
  for (int c = 1; c <= cycles; ++c) {
    const float sse = lf->train_cycle(net, state, patterns, order.next(patterns));
    const Errors e = Errors::of(sse, patterns.count, static_cast<int>(net.outputs.size()));
    ASSERT_TRUE(std::getline(golden, row));
    ASSERT_EQ(std::to_string(c) + "\t" + g(e.sse) + "\t" + g(e.mse) + "\t" + g(e.ssepu), row) << "cycle " << c;
    if (c == next_save) {
      EXPECT_EQ(without_timestamps(net_text(loaded, net, state)),
                without_timestamps(read_file(dir + "/trained_" + std::to_string(c) + ".net")))
          << "trained_" << c;
      if (!(saved >> next_save)) next_save = 0;
    }
  }
  JeOrderState after = je_order_continue(net, state);
  ResultOptions options;
  options.include_input = options.include_target = true;
  EXPECT_EQ(without_timestamps(snns::write_result_file(result_file(net, after, patterns, options), "x")),
            without_timestamps(read_file(dir + "/train.res")));
}

TEST(GoldenBackprop, XorStdBackpropagation) {
  REQUIRE_SHARED();
  run_case("xor-bp", "start.net");
}

TEST(GoldenBackprop, PatmatBackpropBatch) {
  REQUIRE_SHARED();
  run_case("patmat-batch", "start.net");
}

}  // namespace golden_backprop

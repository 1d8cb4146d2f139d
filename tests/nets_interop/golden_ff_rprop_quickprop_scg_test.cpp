// shared/golden/train-ff's Rprop, Quickprop and SCG cases through the
// library: start.net and train.pat loaded, one train_cycle per trainNet()
// in file order, every errors.tsv row, the saved nets and the result files
// against what SNNS 4.3 wrote.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

#include "formats/result_file.h"
#include "formats/timestamp.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "lib/nets/quickprop.h"
#include "lib/nets/rprop.h"
#include "lib/nets/scg.h"
#include "lib/nets/training.h"
#include "support/test_support.h"

namespace {

using namespace nets;
using test_support::read_file;
using test_support::shared_path;
using test_support::without_timestamps;

std::vector<std::vector<std::string>> ffrq_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, '\t');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

std::vector<float> ffrq_params(const std::string& list) {
  std::vector<float> p;
  std::istringstream in(list);
  for (std::string f; std::getline(in, f, ',');) p.push_back(std::stof(f));
  return p;
}

std::string ffrq_g(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::unique_ptr<LearningFunction> ffrq_function(const std::string& name, const std::vector<float>& p) {
  if (name == "Rprop") return make_rprop(p);
  if (name == "Quickprop") return make_quickprop(p);
  return make_scg(p);
}

std::string ffrq_result(const Network& net, const NetState& state, const PatternData& patterns) {
  JeOrderState order = je_order_continue(net, state);
  ResultOptions options;
  options.include_input = options.include_target = true;
  return snns::write_result_file(result_file(net, order, patterns, options), snns::generated_at_now());
}

std::vector<int> ffrq_file_order(const PatternData& patterns) {
  std::vector<int> order(static_cast<size_t>(patterns.count));
  std::iota(order.begin(), order.end(), 0);
  return order;
}

class GoldenFfRq : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenFfRq, LibraryReproducesSnns) {
  REQUIRE_SHARED();
  const std::string dir = shared_path("golden/train-ff/" + GetParam());
  auto kv = test_support::read_case(dir);
  LoadedNet loaded = load_net(read_file(dir + "/start.net"), "start.net");
  const PatternData train = load_patterns(read_file(dir + "/train.pat"), "train.pat");
  auto fn = ffrq_function(kv["learn_func"], ffrq_params(kv["learn_params"]));
  loaded.file.learning_function = fn->name();
  loaded.file.update_function = "Topological_Order";
  Network net = loaded.net;
  NetState state = net.loaded_state();
  const std::vector<int> order = ffrq_file_order(train);

  const auto golden = ffrq_rows(read_file(dir + "/errors.tsv"));
  const int cycles = std::stoi(kv["cycles"]);
  std::istringstream saved_at(kv["saved_at"]);
  std::vector<int> saved;
  for (int n; saved_at >> n;) saved.push_back(n);
  for (int c = 1; c <= cycles; ++c) {
    const Errors e = Errors::of(fn->train_cycle(net, state, train, order), train.count,
                                static_cast<int>(net.outputs.size()));
    ASSERT_LT(static_cast<size_t>(c), golden.size());
    EXPECT_EQ(golden[c][0], std::to_string(c));
    EXPECT_EQ(ffrq_g(e.sse), golden[c][1]) << "cycle " << c << " SSE";
    EXPECT_EQ(ffrq_g(e.mse), golden[c][2]) << "cycle " << c << " MSE";
    EXPECT_EQ(ffrq_g(e.ssepu), golden[c][3]) << "cycle " << c << " SSEPU";
    for (int n : saved)
      if (n == c) {
        EXPECT_EQ(without_timestamps(net_text(loaded, net, state)),
                  without_timestamps(read_file(dir + "/trained_" + std::to_string(n) + ".net")))
            << "trained_" << n;
      }
  }
  EXPECT_EQ(without_timestamps(ffrq_result(net, state, train)), without_timestamps(read_file(dir + "/train.res")));
  if (kv.count("test")) {
    const PatternData test = load_patterns(read_file(dir + "/" + kv["test"]), kv["test"]);
    const Errors e =
        Errors::of(fn->test(net, state, test, ffrq_file_order(test)), test.count, static_cast<int>(net.outputs.size()));
    ASSERT_EQ(golden.back()[0], "test");
    EXPECT_EQ(ffrq_g(e.sse), golden.back()[1]);
    EXPECT_EQ(ffrq_g(e.mse), golden.back()[2]);
    EXPECT_EQ(ffrq_g(e.ssepu), golden.back()[3]);
    EXPECT_EQ(without_timestamps(ffrq_result(net, state, test)), without_timestamps(read_file(dir + "/test.res")));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenFfRq,
                         ::testing::Values("letters-rprop", "mlp4-rprop", "encoder-quickprop", "xor-scg"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace

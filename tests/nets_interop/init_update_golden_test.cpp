// SNNS's init functions and its result files for feed-forward nets, against
// shared/golden/train-ff: init.net (the net right after initNet()) and
// train.res/test.res (saveResult with Topological_Order after the last cycle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "formats/result_file.h"
#include "lib/nets/files.h"
#include "lib/nets/init.h"
#include "lib/nets/order.h"
#include "lib/nets/random.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::shared_path;

std::vector<float> numbers(const std::string& list) {
  std::vector<float> out;
  std::string item;
  std::istringstream in(list);
  while (std::getline(in, item, ',')) out.push_back(std::stof(item));
  return out;
}

// Everything but line 2 (the timestamp).
std::string after_line_two(const std::string& text) {
  const size_t first = text.find('\n');
  const size_t second = text.find('\n', first + 1);
  return text.substr(0, first + 1) + text.substr(second + 1);
}

std::string last_word(const std::string& list) { return list.substr(list.find_last_of(' ') + 1); }

class GoldenInit : public ::testing::TestWithParam<std::string> {};

// Load start.net, seed with the case's seed (run.bat: setSeed right before
// setInitFunc/initNet, nothing drawn in between), initialise: SNNS's init.net.
TEST_P(GoldenInit, NetAfterInitNet) {
  REQUIRE_SHARED();
  const std::string dir = shared_path("golden/train-ff/" + GetParam());
  auto kv = test_support::read_case(dir);
  nets::LoadedNet loaded = nets::load_net(read_file(dir + "/start.net"), dir + "/start.net");
  nets::Network net = loaded.net;
  nets::NetState state = net.loaded_state();
  nets::Drand48 random(std::stol(kv.at("seed")));
  const auto spec = nets::InitSpec::from_snns(kv.at("init_func"), numbers(kv.at("init_params")));
  EXPECT_EQ(spec.name(), kv.at("init_func"));
  nets::initialise(spec, net, state, random);
  // saveNet names the learning function set (run.bat's setLearnFunc).
  loaded.file.learning_function = kv.at("learn_func");
  EXPECT_EQ(after_line_two(nets::net_text(loaded, net, state)), after_line_two(read_file(dir + "/init.net")));
}

INSTANTIATE_TEST_SUITE_P(TrainFf, GoldenInit, ::testing::Values("xor-bp-shuffle", "encoder-momentum", "short-perc"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<double> values(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

// The largest difference between the network outputs of two result files
// whose every other line (header, "#p.s", inputs, targets) is equal; -1 where
// the files differ anywhere else. `value_lines` is how many lines of inputs
// and targets follow each "#p.s".
double output_difference(const std::string& ours, const std::string& snns, size_t value_lines) {
  const auto a = split_lines(ours), b = split_lines(snns);
  if (a.size() != b.size()) return -1;
  double worst = 0;
  size_t since_block = 0;
  bool in_block = false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (i == 1) continue;  // the timestamp
    if (!a[i].empty() && a[i][0] == '#') in_block = true, since_block = 0;
    const bool output_line = in_block && since_block > value_lines;
    ++since_block;
    if (a[i] == b[i]) continue;
    if (!output_line) return -1;
    const auto x = values(a[i]), y = values(b[i]);
    if (x.size() != y.size()) return -1;
    for (size_t k = 0; k < x.size(); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
  }
  return worst;
}

class GoldenResult : public ::testing::TestWithParam<std::string> {};

// saveResult(FILE, 1, PAT, TRUE, TRUE) over the last saved net. The saved
// net's weights are rounded to 5 decimals (saveNet's %8.5f), so our outputs
// from it are SNNS's only where that rounding does not reach an output's
// 5th decimal: exactly so in xor-bp and xor-scg. Elsewhere every line but
// the outputs is exact and the outputs are near (measured: at most 1e-5
// off, 3e-5 in mlp4-rprop, whose Identity outputs sum large weights); the
// exact check of those files is training through the tool.
TEST_P(GoldenResult, ResultFileFromLastSavedNet) {
  REQUIRE_SHARED();
  const std::string dir = shared_path("golden/train-ff/" + GetParam());
  auto kv = test_support::read_case(dir);
  ASSERT_EQ(last_word(kv.at("saved_at")), kv.at("cycles"));
  const std::string net_path = dir + "/trained_" + kv.at("cycles") + ".net";
  nets::LoadedNet loaded = nets::load_net(read_file(net_path), net_path);
  const bool exact = GetParam() == "xor-bp" || GetParam() == "xor-scg";
  std::vector<std::pair<std::string, std::string>> sets{{"train", "train.res"}};
  if (kv.count("test")) sets.emplace_back("test", "test.res");
  for (const auto& [set, res] : sets) {
    const std::string pat_path = dir + "/" + kv.at(set);
    const nets::PatternData patterns = nets::load_patterns(read_file(pat_path), pat_path);
    nets::NetState state = loaded.net.loaded_state();
    nets::NetUpdate update(loaded.net, nets::UpdateFunction::from_snns(kv.at("update_func")));
    nets::Drand48 random(1);
    nets::ResultOptions options;
    options.include_input = options.include_target = true;
    const snns::ResultFile result = nets::result_file(loaded.net, update, state, patterns, options, random);
    const std::string ours = snns::write_result_file(result, "Sat Dec 19 02:43:21 2026");
    const std::string theirs = read_file(dir + "/" + res);
    if (exact) {
      EXPECT_EQ(after_line_two(ours), after_line_two(theirs)) << res;
    } else {
      const size_t value_lines = (patterns.inputs + 9) / 10 + (patterns.outputs + 9) / 10;
      const double worst = output_difference(ours, theirs, value_lines);
      EXPECT_GE(worst, 0.0) << res << ": differs outside the output values";
      EXPECT_LE(worst, 5e-5) << res << ": an output further off than the saved weights' rounding explains";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TrainFf, GoldenResult,
                         ::testing::Values("xor-bp", "xor-bp-shuffle", "encoder-momentum", "letters-rprop", "letters-wd",
                                           "encoder-quickprop", "patmat-batch", "xor-scg", "mlp4-rprop", "short-perc"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace

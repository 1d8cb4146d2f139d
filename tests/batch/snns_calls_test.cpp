// SnnsCalls on a small net made here: batchman's argument checks and
// messages, progress lines, system variables, pattern-set handling,
// jogWeights' draws and arithmetic, resetNet, setActFunc, refusals.
#include <gtest/gtest.h>

#include <cfloat>
#include <filesystem>

#include "formats/network_file.h"
#include "formats/pattern_file.h"
#include "lib/batch/snns_calls.h"
#include "lib/nets/files.h"
#include "lib/nets/random.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using batch::Value;

class Lines : public batch::Output {
 public:
  void print(std::string_view line) override { printed.emplace_back(line); }
  void progress(std::string_view line) override { progressed.emplace_back(line); }
  void warning(std::string_view line) override { warned.emplace_back(line); }
  std::vector<std::string> printed, progressed, warned;
};

Value s(const std::string& v) { return Value::string(v); }
Value i(long v) { return Value::integer(v); }
Value r(double v) { return Value::real(v); }
Value b(bool v) { return Value::boolean(v); }

// 2-2-1, logistic, with fixed weights; XOR's four patterns.
snns::NetworkFile xor_net() {
  snns::NetworkFile f;
  f.name = "xor";
  f.learning_function = "Std_Backpropagation";
  f.update_function = "Topological_Order";
  const snns::UnitRole roles[] = {snns::UnitRole::Input, snns::UnitRole::Input, snns::UnitRole::Hidden,
                                  snns::UnitRole::Hidden, snns::UnitRole::Output};
  for (int u = 0; u < 5; ++u) {
    snns::Unit unit;
    unit.role = roles[u];
    unit.act_func = "Act_Logistic";
    unit.out_func = "Out_Identity";
    unit.bias = 0.1f * static_cast<float>(u);
    unit.initial_act = unit.act = 0.25f;
    unit.x = static_cast<std::int16_t>(u);
    f.units.push_back(unit);
  }
  f.units[2].links = {{1, 0.5f}, {2, -0.4f}};
  f.units[3].links = {{1, -0.3f}, {2, 0.7f}};
  f.units[4].links = {{3, 0.9f}, {4, -0.8f}};
  return f;
}

std::string xor_patterns(int outputs = 1) {
  snns::PatternSet set;
  set.input_units = 2;
  set.output_units = outputs;
  for (int p = 0; p < 4; ++p) {
    snns::Pattern pat;
    pat.input = {static_cast<float>(p & 1), static_cast<float>((p >> 1) & 1)};
    pat.output.assign(outputs, static_cast<float>((p & 1) ^ ((p >> 1) & 1)));
    set.patterns.push_back(pat);
  }
  return snns::write_pattern_file(set, "Mon Jan  1 00:00:00 2001");
}

class CallsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::temp_dir();
    previous_ = fs::current_path();
    fs::current_path(dir_);
    test_support::write_file("xor.net", snns::write_network_file(xor_net(), "Mon Jan  1 00:00:00 2001"));
    for (const char* name : {"a.pat", "b.pat", "c.pat", "d.pat", "e.pat", "f.pat"})
      test_support::write_file(name, xor_patterns());
    test_support::write_file("two.pat", xor_patterns(2));
    vars.sse = vars.mse = vars.ssepu = FLT_MAX;
  }
  void TearDown() override { fs::current_path(previous_); }

  void call(const std::string& name, std::vector<Value> args = {}) { calls.call(name, args, vars, out); }
  // The message a call is refused with.
  std::string refusal(const std::string& name, std::vector<Value> args = {}) {
    try {
      call(name, std::move(args));
    } catch (const batch::CallError& e) {
      EXPECT_EQ(e.status(), 1);
      return e.what();
    }
    ADD_FAILURE() << name << " was not refused";
    return "";
  }

  batch::SnnsCalls calls;
  batch::SystemVariables vars;
  Lines out;
  fs::path dir_, previous_;
};

TEST_F(CallsTest, KnowsEveryBatchmanCall) {
  for (const char* name : {"loadNet", "saveNet", "loadPattern", "setPattern", "delPattern", "initNet", "resetNet",
                           "trainNet", "testNet", "saveResult", "setInitFunc", "setLearnFunc", "setUpdateFunc",
                           "setShuffle", "setSubShuffle", "setSubPattern", "setSeed", "setActFunc", "jogWeights",
                           "delCandUnits", "setPruningFunc", "pruneNet", "setRemapFunc", "setCascadeParams",
                           "setClassDistrib", "jogCorrWeights", "pruneTrainNet", "pruneNetNow", "setParallelMode"})
    EXPECT_TRUE(calls.knows(name)) << name;
  EXPECT_FALSE(calls.knows("print"));  // the language's own
  EXPECT_FALSE(calls.knows("loadnet"));
}

TEST_F(CallsTest, UnsupportedCallsStopWithOneMessageNamingThem) {
  EXPECT_EQ(refusal("setRemapFunc", {s("Binary")}), "setRemapFunc is not supported by snns-batch (pattern remapping)");
  EXPECT_EQ(refusal("pruneNet"), "pruneNet is not supported by snns-batch (pruning)");
  EXPECT_EQ(refusal("setCascadeParams"), "setCascadeParams is not supported by snns-batch (cascade correlation)");
  call("loadNet", {s("xor.net")});
  EXPECT_EQ(refusal("setLearnFunc", {s("CC")}).rfind("learning function not supported: CC", 0), 0u);
  EXPECT_EQ(refusal("setUpdateFunc", {s("Hopfield_Synchronous")}).rfind("update function not supported: Hopfield_Synchronous", 0), 0u);
  EXPECT_EQ(refusal("setInitFunc", {s("Hebb")}).rfind("init function not supported: Hebb", 0), 0u);
}

TEST_F(CallsTest, ArgumentTypesAreCheckedAsBatchmanDoes) {
  EXPECT_EQ(refusal("loadNet"), "Missing network filename");
  EXPECT_EQ(refusal("loadNet", {i(3)}), "String argument expected");
  EXPECT_EQ(refusal("loadNet", {Value()}), "String argument expected");
  EXPECT_EQ(refusal("loadPattern"), "Missing pattern filename");
  EXPECT_EQ(refusal("setLearnFunc"), "At least one argument expected");
  EXPECT_EQ(refusal("setLearnFunc", {s("NoSuchFunction")}), "Unknown learning function name");
  EXPECT_EQ(refusal("setLearnFunc", {s("Rprop"), s("0.1")}), "Real or INT value argument expected");
  EXPECT_EQ(refusal("setInitFunc", {s("Nope")}), "Unknown init function name");
  EXPECT_EQ(refusal("setUpdateFunc", {s("Nope")}), "Unknown update function name");
  EXPECT_EQ(refusal("setShuffle"), "Argument TRUE or FALSE expected");
  EXPECT_EQ(refusal("setShuffle", {i(1)}), "Boolean value argument expected");
  EXPECT_EQ(refusal("setSeed", {s("7")}), "Integer value argument expected");
  EXPECT_EQ(refusal("jogWeights", {i(1)}), "Real value argument expected");  // reals only
  EXPECT_EQ(refusal("setSubPattern"), "At least four arguments expected");
  EXPECT_EQ(refusal("setSubPattern", {i(1), i(1), i(1)}), "Number of arguments must match an integer multiple of 4");
  EXPECT_EQ(refusal("setActFunc", {i(0)}), "Not enough parameters!");
  EXPECT_EQ(refusal("setActFunc", {i(0), s("Act_Nope")}), "Unknown activation function name");
  EXPECT_EQ(refusal("saveResult"), "Missing result filename");
  EXPECT_EQ(refusal("setPattern", {s("a.pat")}), "Pattern file not yet loaded");
  EXPECT_EQ(refusal("loadNet", {s("missing.net")}), "SNNS-Kernel Error: Can't open file");
}

TEST_F(CallsTest, ProgressLinesAndWarnings) {
  call("loadNet", {s("xor.net")});
  call("setLearnFunc", {s("Std_Backpropagation")});
  call("setInitFunc", {s("Randomize_Weights"), r(0.5), i(-1), r(2.0)});
  call("setShuffle", {b(true), b(false)});
  const std::vector<std::string> progress = {
      "#  Net xor.net loaded",
      "#  Learning function is now Std_Backpropagation",
      "#  Parameters are: 0.2 ",  // none given: batchman's 0.2
      "#  Init function is now Randomize_Weights",
      "#  Parameters are: 0.5 -1 2 ",
      "#  Pattern shuffling enabled",
  };
  EXPECT_EQ(out.progressed, progress);
  EXPECT_EQ(out.warned, (std::vector<std::string>{"Found more arguments than expected; ignored"}));
  EXPECT_EQ(refusal("trainNet"), "SNNS-Kernel Error: No current pattern set defined");
  call("loadPattern", {s("a.pat")});
  call("trainNet", {i(1)});
  EXPECT_EQ(out.warned.back(), "No function arguments expected; ignored");
}

TEST_F(CallsTest, SystemVariables) {
  call("loadNet", {s("xor.net")});
  call("loadPattern", {s("a.pat")});
  EXPECT_EQ(vars.pat, 4);
  call("setLearnFunc", {s("Std_Backpropagation"), r(0.5)});
  for (int k = 0; k < 3; ++k) call("trainNet");
  EXPECT_EQ(vars.cycles, 3);
  // MSE and SSEPU are float quotients of the float SSE.
  const float sse = static_cast<float>(vars.sse);
  EXPECT_EQ(vars.sse, static_cast<double>(sse));
  EXPECT_EQ(vars.mse, static_cast<double>(sse / 4.0f));
  EXPECT_EQ(vars.ssepu, static_cast<double>(sse / 1.0f));
  call("testNet");
  EXPECT_EQ(vars.cycles, 3);
  call("initNet");
  EXPECT_EQ(out.warned, (std::vector<std::string>{"Init function and params not specified; using defaults"}));
  EXPECT_EQ(vars.cycles, 0);
  call("trainNet");
  call("resetNet");
  EXPECT_EQ(vars.cycles, 0);
  call("trainNet");
  call("loadNet", {s("xor.net")});
  EXPECT_EQ(vars.cycles, 0);
  EXPECT_EQ(vars.pat, 4);  // loadNet leaves the pattern sets
}

TEST_F(CallsTest, FivePatternSetsAndTheCurrentOne) {
  for (const char* name : {"a.pat", "b.pat", "c.pat", "d.pat", "e.pat"}) call("loadPattern", {s(name)});
  EXPECT_EQ(out.progressed.back(), "#  Patternset e.pat loaded; 5 patternset(s) in memory");
  EXPECT_EQ(refusal("loadPattern", {s("f.pat")}), "SNNS-Kernel Error: No more free pattern sets available");
  call("setPattern", {s("c.pat")});
  call("delPattern", {s("b.pat")});  // before the current one: c.pat stays current
  EXPECT_EQ(out.progressed[out.progressed.size() - 2], "#  Patternset b.pat deleted; 4 patternset(s) in memory");
  EXPECT_EQ(out.progressed.back(), "#  Patternset is now c.pat");
  call("delPattern", {s("c.pat")});  // the current one: the first becomes current
  EXPECT_EQ(out.progressed.back(), "#  Patternset is now a.pat");
  for (const char* name : {"a.pat", "d.pat", "e.pat"}) call("delPattern", {s(name)});
  EXPECT_EQ(out.progressed.back(), "#  No Patternset actually loaded.");
  EXPECT_EQ(vars.pat, 0);
  EXPECT_EQ(refusal("delPattern", {s("a.pat")}), "Pattern file not yet loaded");
}

TEST_F(CallsTest, PatternsThatDoNotFitTheNetAreRefused) {
  call("loadNet", {s("xor.net")});
  call("loadPattern", {s("two.pat")});
  EXPECT_FALSE(refusal("trainNet").empty());
  EXPECT_EQ(vars.cycles, 0);
}

TEST_F(CallsTest, JogWeightsDrawsOncePerLinkOfEachNonSpecialUnit) {
  call("loadNet", {s("xor.net")});
  call("setSeed", {i(5)});
  call("jogWeights", {r(-0.1), r(0.2)});
  EXPECT_EQ(out.progressed.back(), "#  weights jogged");
  call("saveNet", {s("jogged.net")});
  // The draws go to the links in the loaded net's memory order.
  const nets::Network before = nets::load_net(test_support::read_file("xor.net"), "xor.net").net;
  const nets::Network jogged = nets::load_net(test_support::read_file("jogged.net"), "jogged.net").net;
  nets::Drand48 random(5);
  const float range = 0.2f - -0.1f;
  ASSERT_EQ(before.link_count(), 6);
  for (int u = 0; u < before.unit_count; ++u) {
    const int first = before.link_begin[u], last = before.link_begin[u + 1] - 1;
    for (int l = first; l <= last; ++l) {
      float w = before.weight[l];
      w = w + w * (static_cast<float>(random.drand48()) * range + -0.1f);
      // saveNet writes memory order, which loading reverses; the file keeps 5 decimals.
      EXPECT_NEAR(jogged.weight[first + last - l], w, 5e-6f) << "unit " << u + 1 << " link " << l;
    }
  }
  // minus >= plus: SNNS refuses quietly, nothing changes, no draw.
  call("jogWeights", {r(0.2), r(0.1)});
  call("saveNet", {s("same.net")});
  EXPECT_EQ(test_support::without_timestamps(test_support::read_file("same.net")),
            test_support::without_timestamps(test_support::read_file("jogged.net")));
}

TEST_F(CallsTest, SaveNetCarriesTheFunctionsSet) {
  call("loadNet", {s("xor.net")});
  call("setLearnFunc", {s("Rprop"), r(0.1), r(50.0)});
  call("setUpdateFunc", {s("Serial_Order")});
  call("saveNet", {s("out.net")});
  const snns::NetworkFile saved = snns::read_network_file(test_support::read_file("out.net"), "out.net");
  EXPECT_EQ(saved.learning_function, "Rprop");
  EXPECT_EQ(saved.update_function, "Serial_Order");
  // loadNet takes the file's functions again.
  call("loadNet", {s("xor.net")});
  call("saveNet", {s("again.net")});
  EXPECT_EQ(snns::read_network_file(test_support::read_file("again.net"), "again.net").learning_function,
            "Std_Backpropagation");
}

TEST_F(CallsTest, ResetNetPutsEveryUnitBackToItsInitialActivation) {
  call("loadNet", {s("xor.net")});
  call("loadPattern", {s("a.pat")});
  call("trainNet");
  call("saveNet", {s("trained.net")});
  call("resetNet");
  EXPECT_EQ(out.progressed.back(), "#  Net has been reset");
  call("saveNet", {s("reset.net")});
  const snns::NetworkFile trained = snns::read_network_file(test_support::read_file("trained.net"), "t");
  const snns::NetworkFile reset = snns::read_network_file(test_support::read_file("reset.net"), "r");
  EXPECT_NE(trained.units[4].act, 0.25f);
  for (const snns::Unit& u : reset.units) EXPECT_EQ(u.act, 0.25f);
}

TEST_F(CallsTest, SetActFuncByUnitType) {
  call("loadNet", {s("xor.net")});
  call("setActFunc", {i(3), s("Act_TanH")});
  EXPECT_EQ(out.progressed.back(), "#  Activation function for all Units with Type HIDDEN is now Act_TanH");
  call("saveNet", {s("tanh.net")});
  const snns::NetworkFile f = snns::read_network_file(test_support::read_file("tanh.net"), "tanh.net");
  EXPECT_EQ(f.units[1].act_func, "Act_Logistic");
  EXPECT_EQ(f.units[2].act_func, "Act_TanH");
  EXPECT_EQ(f.units[3].act_func, "Act_TanH");
  EXPECT_EQ(f.units[4].act_func, "Act_Logistic");
  call("setActFunc", {i(0), s("Act_Identity")});
  EXPECT_EQ(out.progressed.back(), "#  Activation function for all Units is now Act_Identity");
}

TEST_F(CallsTest, NewParametersForAFunctionWithStateAreRefusedAfterItRan) {
  call("loadNet", {s("xor.net")});
  call("loadPattern", {s("a.pat")});
  call("setLearnFunc", {s("Rprop"), r(0.1)});
  call("setLearnFunc", {s("Rprop"), r(0.2)});  // nothing ran yet: fine
  call("trainNet");
  call("setLearnFunc", {s("Rprop"), r(0.2)});  // the same: fine
  EXPECT_NE(refusal("setLearnFunc", {s("Rprop"), r(0.3)}).find("not supported yet"), std::string::npos);
  // Std_Backpropagation keeps nothing between cycles.
  call("setLearnFunc", {s("Std_Backpropagation"), r(0.2)});
  call("trainNet");
  call("setLearnFunc", {s("Std_Backpropagation"), r(0.4)});
  call("trainNet");
}

TEST_F(CallsTest, SaveResultRangeAndModes) {
  call("loadNet", {s("xor.net")});
  call("loadPattern", {s("a.pat")});
  EXPECT_EQ(refusal("saveResult", {s("x.res"), i(3), i(2)}), "SNNS-Kernel Error: Invalid pattern number");
  EXPECT_EQ(refusal("saveResult", {s("x.res"), i(1), i(5)}), "SNNS-Kernel Error: Invalid pattern number");
  EXPECT_FALSE(fs::exists("x.res"));
  call("saveResult", {s("x.res")});  // 1 .. PAT, inputs, no teaching output
  const std::string one = test_support::read_file("x.res");
  EXPECT_NE(one.find("endpattern          : 4\ninput patterns included\n#1.1"), std::string::npos);
  call("saveResult", {s("x.res"), i(2), i(2), b(false), b(true), s("append")});
  const std::string two = test_support::read_file("x.res");
  EXPECT_EQ(two.rfind(one, 0), 0u);
  EXPECT_NE(two.find("startpattern        : 2\nendpattern          : 2\nteaching output included\n#2.1"),
            std::string::npos);
  call("saveResult", {s("x.res"), i(1), i(1), b(false), b(false), s("neither")});
  EXPECT_EQ(out.warned.back(), "Either \"create\" or \"append\" as file mode expected; using create");
  EXPECT_EQ(test_support::read_file("x.res").find("startpattern        : 1\nendpattern          : 1\n#1.1"),
            test_support::read_file("x.res").find("startpattern"));
}

}  // namespace

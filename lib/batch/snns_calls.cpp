#include "lib/batch/snns_calls.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "formats/number_text.h"
#include "formats/snns_functions.h"

namespace batch {
namespace {

// batchman's messages (tools/sources/error.h, ic_snns.c).
constexpr const char* kMoreArguments = "Found more arguments than expected; ignored";
constexpr const char* kNoArguments = "No function arguments expected; ignored";
constexpr const char* kAtLeastOne = "At least one argument expected";
constexpr const char* kMultipleOf4 = "Number of arguments must match an integer multiple of 4";
constexpr const char* kTrueOrFalse = "Argument TRUE or FALSE expected";
constexpr const char* kMissingPatterns = "Missing pattern filename";
constexpr const char* kRealOrInt = "Real or INT value argument expected";
constexpr const char* kInteger = "Integer value argument expected";

// The parameter arrays batchman keeps (NO_OF_LEARN_PARAMS and its kin).
constexpr size_t kMaxParams = 28;
// setSubPattern's dimensions (MAX_NO_OF_VAR_DIM).
constexpr size_t kMaxDimensions = 2;

[[noreturn]] void fail(const std::string& message) { throw CallError(message); }

const std::string& string_arg(const Value& v) {
  if (v.type() != Value::Type::String) fail("String argument expected");
  return v.as_string();
}

bool bool_arg(const Value& v) {
  if (v.type() != Value::Type::Bool) fail("Boolean value argument expected");
  return v.as_bool();
}

// Integers; reals truncated as C's (int) does.
long int_arg(const Value& v) {
  if (v.type() == Value::Type::Int) return v.as_int();
  if (v.type() == Value::Type::Float) return static_cast<int>(v.as_float());
  fail(kInteger);
}

float real_arg(const Value& v) {
  if (v.type() != Value::Type::Float) fail("Real value argument expected");
  return static_cast<float>(v.as_float());
}

// A function's parameters from args[first]: reals or integers, stored as
// floats, at most kMaxParams; whether more were given.
std::vector<float> params_from(const std::vector<Value>& args, size_t first, bool& more) {
  std::vector<float> params;
  size_t i = first;
  for (; i < args.size() && params.size() < kMaxParams; ++i) {
    if (!args[i].is_number()) fail(kRealOrInt);
    params.push_back(static_cast<float>(args[i].as_float()));
  }
  more = i < args.size();
  return params;
}

void print_parameters(Output& out, const std::vector<float>& params) {
  if (params.empty()) return;
  std::string line = "#  Parameters are: ";
  for (float p : params) line += snns::printf_text("%g", p) + " ";
  out.progress(line);
}

const char* type_name(long type) {
  switch (type) {
    case 1: return "INPUT";
    case 2: return "OUTPUT";
    case 3: return "HIDDEN";
    case 4: return "DUAL";
    case 5: return "SPECIAL";
    case 6: return "SPECIAL_I";
    case 7: return "SPECIAL_O";
    case 8: return "SPECIAL_H";
    case 9: return "SPECIAL_D";
    case 10: return "SPECIAL_X";
    case 11: return "N_SPECIAL_X";
    default: return nullptr;
  }
}

struct Refusal {
  const char* call;
  const char* why;
};

// batchman's calls we do not run, and why.
constexpr Refusal kRefused[] = {
    {"setPruningFunc", "pruning"},
    {"pruneNet", "pruning"},
    {"pruneTrainNet", "pruning"},
    {"pruneNetNow", "pruning"},
    {"setRemapFunc", "pattern remapping"},
    {"setCascadeParams", "cascade correlation"},
    {"jogCorrWeights", "cascade correlation's jogging of correlated hidden units"},
    {"setClassDistrib", "setting class distributions"},
    {"setParallelMode", "SNNS's parallel kernel"},
};

constexpr const char* kSignatures[] = {
    "loadNet(file)",
    "saveNet(file)",
    "loadPattern(file)                 (at most 5 sets in memory)",
    "setPattern(file)",
    "delPattern(file)",
    "setInitFunc(name [, p1, ...])     Randomize_Weights, Random_Weights_Perc, JE_Weights",
    "initNet()",
    "resetNet()",
    "setLearnFunc(name [, p1, ...])",
    "setUpdateFunc(name [, p1, ...])",
    "trainNet()",
    "testNet()",
    "saveResult(file [, start [, end [, inclIn [, inclOut [, \"create\"|\"append\"]]]]])   defaults 1, PAT, TRUE, FALSE, \"create\"",
    "setShuffle(TRUE|FALSE)",
    "setSubShuffle(TRUE|FALSE)",
    "setSubPattern(inSize, inStep, outSize, outStep [, ... for a second dimension])",
    "setSeed([seed])                   (no seed: the clock)",
    "setActFunc(unitType, name)        (unitType 0: every unit)",
    "jogWeights([minus [, plus]])      (reals; defaults -0.001, 0.001)",
    "delCandUnits()                    (ignored, as in batchman)",
};

}  // namespace

std::vector<std::string> SnnsCalls::signatures() { return {std::begin(kSignatures), std::end(kSignatures)}; }

std::vector<std::string> SnnsCalls::refused() {
  std::vector<std::string> lines;
  for (const Refusal& r : kRefused) lines.push_back(std::string(r.call) + " (" + r.why + ")");
  return lines;
}

bool SnnsCalls::knows(const std::string& name) const {
  static const char* const calls[] = {"setInitFunc", "setLearnFunc", "setUpdateFunc", "setSubPattern",
                                      "setShuffle",  "setSubShuffle", "initNet",      "resetNet",
                                      "loadNet",     "saveNet",       "saveResult",   "trainNet",
                                      "testNet",     "setActFunc",    "delCandUnits", "loadPattern",
                                      "setPattern",  "delPattern",    "setSeed",      "jogWeights"};
  if (std::find(std::begin(calls), std::end(calls), name) != std::end(calls)) return true;
  return std::any_of(std::begin(kRefused), std::end(kRefused), [&](const Refusal& r) { return name == r.call; });
}

void SnnsCalls::call(const std::string& name, const std::vector<Value>& args, SystemVariables& vars, Output& out) {
  for (const Refusal& r : kRefused)
    if (name == r.call) fail(name + " is not supported by snns-batch (" + r.why + ")");
  const bool none = args.empty();
  auto more_than = [&](size_t n) {
    if (args.size() > n) out.warning(kMoreArguments);
  };
  auto set_errors = [&](const nets::Errors& e) {
    vars.sse = e.sse;
    vars.mse = e.mse;
    vars.ssepu = e.ssepu;
  };
  try {
    if (name == "setInitFunc" || name == "setLearnFunc" || name == "setUpdateFunc") {
      if (none) fail(kAtLeastOne);
      const std::string& function = string_arg(args[0]);
      bool more = false;
      if (name == "setInitFunc") {
        if (!is_snns_init_function(function)) fail("Unknown init function name");
        std::vector<float> params = params_from(args, 1, more);
        session_.set_init_function(function, params);
        out.progress("#  Init function is now " + function);
        print_parameters(out, params);
      } else if (name == "setLearnFunc") {
        if (!snns::is_snns_function(snns::FunctionKind::Learning, function)) fail("Unknown learning function name");
        std::vector<float> params = params_from(args, 1, more);
        if (params.empty()) params.push_back(0.2f);  // batchman's first default; at least one is passed
        session_.set_learning_function(function, params);
        out.progress("#  Learning function is now " + function);
        print_parameters(out, params);
      } else {
        if (!snns::is_snns_function(snns::FunctionKind::Update, function)) fail("Unknown update function name");
        std::vector<float> params = params_from(args, 1, more);  // none of ours takes any
        session_.set_update_function(function);
        out.progress("#  Update function is now " + function);
        print_parameters(out, params);
      }
      if (more) out.warning(kMoreArguments);
    } else if (name == "setSubPattern") {
      if (none) fail("At least four arguments expected");
      std::vector<int> values;
      size_t i = 0;
      for (size_t d = 0; d < kMaxDimensions && i < args.size(); ++d)
        for (int k = 0; k < 4; ++k, ++i) {
          if (i >= args.size()) fail(kMultipleOf4);
          values.push_back(static_cast<int>(int_arg(args[i])));
        }
      if (i < args.size()) fail(kMultipleOf4);
      session_.set_sub_patterns(values);
      out.progress("#  Subpattern shifting scheme (re)defined");
      std::string line = "#  Parameters are: ";
      for (int v : values) line += std::to_string(v) + " ";
      out.progress(line);
    } else if (name == "setShuffle" || name == "setSubShuffle") {
      if (none) fail(kTrueOrFalse);
      const bool on = bool_arg(args[0]);
      if (name == "setShuffle")
        session_.set_shuffle(on);
      else
        session_.set_sub_shuffle(on);
      out.progress(std::string(name == "setShuffle" ? "#  Pattern" : "#  Subpattern") + " shuffling " +
                   (on ? "en" : "dis") + "abled");
      more_than(1);
    } else if (name == "initNet") {
      if (!session_.init_function_set()) out.warning("Init function and params not specified; using defaults");
      if (!none) out.warning(kNoArguments);
      session_.init_net();
      out.progress("#  Net initialized");
      vars.cycles = 0;
    } else if (name == "resetNet") {
      session_.reset_net();
      out.progress("#  Net has been reset");
      vars.cycles = 0;
    } else if (name == "loadNet" || name == "saveNet") {
      if (none) fail("Missing network filename");
      const std::string& file = string_arg(args[0]);
      if (name == "loadNet") {
        session_.load_net(file);
        out.progress("#  Net " + file + " loaded");
      } else {
        session_.save_net(file);
        out.progress("#  Network file " + file + " written");
      }
      more_than(1);
      if (name == "loadNet") vars.cycles = 0;
    } else if (name == "saveResult") {
      if (none) fail("Missing result filename");
      const std::string& file = string_arg(args[0]);
      ResultRequest request;
      if (args.size() > 1) request.start = static_cast<int>(int_arg(args[1]));
      if (args.size() > 2) request.end = static_cast<int>(int_arg(args[2]));
      if (args.size() > 3) request.include_input = bool_arg(args[3]);
      if (args.size() > 4) request.include_output = bool_arg(args[4]);
      if (args.size() > 5) {
        const std::string& mode = string_arg(args[5]);
        if (mode == "append")
          request.append = true;
        else if (mode != "create")
          out.warning("Either \"create\" or \"append\" as file mode expected; using create");
      }
      session_.save_result(file, request);
      out.progress("#  Result file " + file + " written");
      more_than(6);
    } else if (name == "trainNet" || name == "testNet") {
      if (!none) out.warning(kNoArguments);
      if (name == "trainNet") {
        set_errors(session_.train());
        ++vars.cycles;
      } else {
        set_errors(session_.test());
      }
    } else if (name == "setActFunc") {
      long type = 0;
      if (!none) type = int_arg(args[0]);
      if (args.size() < 2) fail("Not enough parameters!");
      const std::string& function = string_arg(args[1]);
      if (!snns::is_snns_function(snns::FunctionKind::Activation, function)) fail("Unknown activation function name");
      session_.set_activation_function(static_cast<int>(type), function);
      // batchman prints this line only under -q (its test is inverted); here
      // it is a progress line like the others.
      if (type == 0) {
        out.progress("#  Activation function for all Units is now " + function);
      } else {
        const char* t = type_name(type);
        out.progress("#  Activation function for all Units with Type " + (t ? std::string(t) : std::to_string(type)) +
                     " is now " + function);
      }
      more_than(2);
    } else if (name == "delCandUnits") {
      out.progress("#  Old call to delCandUnits ignored");
    } else if (name == "loadPattern" || name == "setPattern" || name == "delPattern") {
      if (none) fail(kMissingPatterns);
      const std::string& file = string_arg(args[0]);
      if (name == "loadPattern") {
        const int sets = session_.load_patterns(file);
        out.progress("#  Patternset " + file + " loaded; " + std::to_string(sets) + " patternset(s) in memory");
      } else if (name == "setPattern") {
        session_.set_patterns(file);
        out.progress("#  Patternset is now " + file);
      } else {
        const int sets = session_.delete_patterns(file);
        out.progress("#  Patternset " + file + " deleted; " + std::to_string(sets) + " patternset(s) in memory");
        if (sets != 0)
          out.progress("#  Patternset is now " + session_.current_patterns());
        else
          out.progress("#  No Patternset actually loaded.");
      }
      more_than(1);
      vars.pat = session_.pattern_count();
    } else if (name == "setSeed") {
      if (none) {
        session_.set_seed(std::nullopt);
      } else {
        session_.set_seed(int_arg(args[0]));
        more_than(1);
      }
    } else if (name == "jogWeights") {
      float minus = -0.001f, plus = 0.001f;
      if (args.size() > 0) minus = real_arg(args[0]);
      if (args.size() > 1) plus = real_arg(args[1]);
      session_.jog_weights(minus, plus);
      out.progress("#  weights jogged");
      more_than(2);
    } else {
      throw std::logic_error("SnnsCalls: unknown call " + name);
    }
  } catch (const CallError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw CallError(e.what());
  }
}

}  // namespace batch

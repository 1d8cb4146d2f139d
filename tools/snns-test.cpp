// snns-test (also built as elman-test): SNNS's testNet() and saveResult()
// for any net we support (feed-forward, Elman, Jordan).
#include <ctime>
#include <iostream>
#include <optional>

#include "formats/number_text.h"
#include "formats/result_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "lib/nets/learning_function.h"
#include "lib/nets/pattern_order.h"

namespace {

using namespace nets;
namespace po = cli::po;

void run(const po::variables_map& vm) {
  if (vm.count("res") && vm.count("outputs") && vm["res"].as<std::string>() == vm["outputs"].as<std::string>())
    throw cli::UsageError("--res and --outputs name the same file");
  cli::InputText net_input = cli::read_input(vm["net"].as<std::string>());
  LoadedNet loaded = load_net(net_input.text, net_input.name);
  cli::InputText pattern_input = cli::read_input(vm["patterns"].as<std::string>());
  SubPatternOptions sub_patterns;
  if (vm.count("sub-pattern")) sub_patterns = SubPatternOptions::from_snns(vm["sub-pattern"].as<std::vector<int>>());
  PatternData patterns = load_patterns(pattern_input.text, pattern_input.name, sub_patterns);
  check_fits(loaded.net, patterns, pattern_input.name);
  Network net = loaded.net;
  if (vm.count("context-act"))
    for (int c : net.contexts) net.initial_act[c] = vm["context-act"].as<float>();

  // testNet() with the test function of the learning function (the file's
  // unless one is set): its error tolerance is what matters.
  std::unique_ptr<LearningFunction> tester = learning_function_for(
      loaded, vm.count("learn-func") ? vm["learn-func"].as<std::string>() : "", vm["learn-params"].as<std::vector<float>>());
  tester->check(net, patterns);
  NetUpdate update(net, update_function_for(loaded, vm.count("update-func") ? vm["update-func"].as<std::string>() : ""));
  Drand48 random(vm.count("seed") ? vm["seed"].as<long>() : static_cast<long>(std::time(nullptr)));
  PatternOrderOptions order_options;
  order_options.shuffle = vm.count("shuffle") != 0;
  order_options.sub_shuffle = vm.count("sub-shuffle") != 0;
  PatternOrder order(order_options, random);
  NetState state = net.loaded_state();
  Errors e = Errors::of(tester->test(net, state, patterns, order.next(patterns)), patterns.count,
                        static_cast<int>(net.outputs.size()));
  if (vm.count("res") || vm.count("outputs")) {
    // saveResult continues from the file's state, or from the state the test left.
    if (!vm.count("res-after-test")) state = net.loaded_state();
    ResultOptions options;
    options.start = vm["start"].as<int>();
    options.end = vm.count("end") ? vm["end"].as<int>() : 0;  // 0: the last pattern
    options.include_input = vm.count("include-input") != 0;
    options.include_target = vm.count("include-target") != 0;
    order.next(patterns);  // saveResult prepares an order it does not use (drawing where shuffling)
    const snns::ResultFile result = result_file(net, update, state, patterns, options, random);
    if (vm.count("res")) {
      std::string text = snns::write_result_file(result, snns::generated_at_now());
      if (vm.count("append")) cli::append_output(vm["res"].as<std::string>(), text);
      else cli::write_output(vm["res"].as<std::string>(), text);
    }
    if (vm.count("outputs")) cli::write_output(vm["outputs"].as<std::string>(), outputs_tsv(result));
  }
  // The errors go to stderr when a result or outputs file takes stdout.
  const bool file_on_stdout = (vm.count("res") && vm["res"].as<std::string>() == "-") ||
                              (vm.count("outputs") && vm["outputs"].as<std::string>() == "-");
  (file_on_stdout ? std::cerr : std::cout) << snns::printf_text("%g", e.sse) << ' ' << snns::printf_text("%g", e.mse)
                                          << ' ' << snns::printf_text("%g", e.ssepu) << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("net", po::value<std::string>()->required(), "the net (.net, '-' for stdin)")
      ("patterns", po::value<std::string>()->required(), "patterns (.pat, '-' for stdin)")
      ("res", po::value<std::string>(), "write a result file, as saveResult ('-' for stdout)")
      ("res-after-test", "the result file continues from the state the test left (batchman: testNet then saveResult)")
      ("include-input", "result file: include the input values")
      ("include-target", "result file: include the teaching outputs")
      ("start", po::value<int>()->default_value(1), "result file: first pattern (1-based)")
      ("end", po::value<int>(), "result file: last pattern (default: the last)")
      ("outputs", po::value<std::string>(), "write the output units' values as TSV, one row per pattern of the "
       "result file's range, %.9g ('-' for stdout)")
      ("append", "append to the result file (with a new header, as SNNS)")
      ("context-act", po::value<float>(), "reset contexts to this activation instead of the file's act column")
      ("learn-func", po::value<std::string>(), "use the test function of this learning function (default: the net file's)")
      ("learn-params", po::value<std::vector<float>>()->multitoken()->composing()->default_value({}, ""),
       "its parameters (the tolerance matters: e.g. JE_BP p2, JE_BP_Momentum/JE_Quickprop p4)")
      ("shuffle", "test in a random pattern order, as after setShuffle(TRUE) (the order of the error sum)")
      ("sub-shuffle", "the sub-patterns of each pattern likewise, as setSubShuffle(TRUE)")
      ("sub-pattern", po::value<std::vector<int>>()->multitoken()->composing(),
       "how variable-size patterns are cut, as setSubPattern (see snns-train --help)")
      ("update-func", po::value<std::string>(), "update function for the result file, SNNS's name (default: the net "
       "file's; JE_Order for Elman and Jordan nets)")
      ("seed", po::value<long>(), "random seed for --shuffle, as setSeed(S) (default: the clock)");
  // One program under two names (elman-test is its earlier one).
  const std::string name = cli::program_name(argv[0], "snns-test");
  const std::string usage = name + " --net FILE --patterns FILE [--res FILE|-] [options]";
  cli::ToolInfo info{
      name.c_str(), usage.c_str(),
      "Tests an SNNS net (feed-forward, Elman or Jordan) as SNNS's testNet() does (for Elman and Jordan nets: "
      "contexts reset to their initial activation, the act column of the file unless --context-act, teacher "
      "forcing) and prints SSE MSE SSEPU as batchman's print does. With --res it writes the result file as "
      "saveResult does: the net's update function once per pattern, continuing from the file's state (or, "
      "with --res-after-test, from the state the test left)."};
  return cli::run_tool(info, argc, argv, options, {}, run);
}

// elman-test: SNNS's testNet() and saveResult() for an Elman/Jordan net.
#include <iostream>
#include <optional>

#include "formats/number_text.h"
#include "formats/result_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "lib/nets/training.h"

namespace {

using namespace nets;
namespace po = cli::po;

void run(const po::variables_map& vm) {
  if (vm.count("res") && vm.count("outputs") && vm["res"].as<std::string>() == vm["outputs"].as<std::string>())
    throw cli::UsageError("--res and --outputs name the same file");
  cli::InputText net_input = cli::read_input(vm["net"].as<std::string>());
  LoadedNet loaded = load_net(net_input.text, net_input.name);
  cli::InputText pattern_input = cli::read_input(vm["patterns"].as<std::string>());
  PatternData patterns = load_patterns(pattern_input.text, pattern_input.name);
  check_fits(loaded.net, patterns, pattern_input.name);
  Network net = loaded.net;
  if (vm.count("context-act"))
    for (int c : net.contexts) net.initial_act[c] = vm["context-act"].as<float>();

  // testNet() with the test function of a JE_ learning function: only its
  // error tolerance matters (none for JE_Rprop).
  LearnSpec spec = LearnSpec::from_snns(vm["learn-func"].as<std::string>(), vm["learn-params"].as<std::vector<float>>());
  Trainer tester(spec);
  NetState state = net.loaded_state();
  Errors e = Errors::of(tester.test(net, state, patterns), patterns.count, static_cast<int>(net.outputs.size()));
  if (vm.count("res") || vm.count("outputs")) {
    // saveResult continues from the file's state, or from the state the test left.
    if (!vm.count("res-after-test")) state = net.loaded_state();
    ResultOptions options;
    options.start = vm["start"].as<int>();
    options.end = vm.count("end") ? vm["end"].as<int>() : patterns.count;
    options.include_input = vm.count("include-input") != 0;
    options.include_target = vm.count("include-target") != 0;
    JeOrderState order = je_order_continue(net, state);
    const snns::ResultFile result = result_file(net, order, patterns, options);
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
      ("learn-func", po::value<std::string>()->default_value("JE_Rprop"), "use the test function of this JE_ function")
      ("learn-params", po::value<std::vector<float>>()->multitoken()->composing()->default_value({}, ""),
       "its parameters (the tolerance matters: JE_BP p2, JE_BP_Momentum/JE_Quickprop p4)");
  cli::ToolInfo info{
      "elman-test", "elman-test --net FILE --patterns FILE [--res FILE|-] [options]",
      "Tests an Elman or Jordan net as SNNS's testNet() does (contexts reset to their initial activation, the "
      "act column of the file unless --context-act, teacher forcing) and prints SSE MSE SSEPU as batchman's "
      "print does. With --res it writes the result file as saveResult does: JE_Order once per pattern, "
      "continuing from the file's context state (or, with --res-after-test, from the state the test left)."};
  return cli::run_tool(info, argc, argv, options, {}, run);
}

// snns-train (also built as elman-train): trains any net we support (feed-
// forward, Elman, Jordan) with SNNS's learning functions, as a batchman
// script of loadNet, setLearnFunc, setShuffle, setSeed, [initNet], trainNet()
// per cycle, testNet() on a validation set would.
#include <unistd.h>

#include <cstdio>
#include <ctime>

#include "lib/cli/interrupt.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/nets/files.h"
#include "lib/nets/learning_function.h"
#include "lib/nets/training_run.h"
#include "tools/train/training_hooks.h"

namespace {

using namespace nets;
namespace po = cli::po;

void run(const po::variables_map& vm) {
  const int cycles = vm["cycles"].as<int>();
  if (cycles < 0) throw cli::UsageError("--cycles must not be negative");
  const bool has_test = vm.count("test") != 0;
  const int test_interval = vm["test-interval"].as<int>();
  if (test_interval < 1) throw cli::UsageError("--test-interval must be at least 1");
  const std::string keep = vm["keep"].as<std::string>();
  if (keep != "last" && keep != "best") throw cli::UsageError("--keep is last or best");
  if (keep == "best" && !has_test) throw cli::UsageError("--keep best needs --test");
  if (vm.count("test-res") && !has_test) throw cli::UsageError("--test-res needs --test");
  const int save_every = vm["save-every"].as<int>();
  if (save_every < 0) throw cli::UsageError("--save-every must not be negative");
  if (save_every > 0 && !vm.count("save-pattern")) throw cli::UsageError("--save-every needs --save-pattern");
  if (vm.count("init-params") && !vm.count("init-func")) throw cli::UsageError("--init-params needs --init-func");
  if (vm.count("init-net") && !vm.count("init-func")) throw cli::UsageError("--init-net needs --init-func");
  if (vm.count("seed") && !vm.count("init-func") && !vm.count("shuffle") && !vm.count("sub-shuffle"))
    throw cli::UsageError("--seed needs --init-func, --shuffle or --sub-shuffle");

  // The trained net goes to stdout unless -o says otherwise or another
  // output (log, result files) already uses stdout.
  int to_stdout = 0;
  for (const char* o : {"output", "log", "res", "test-res"})
    if (vm.count(o) && vm[o].as<std::string>() == "-") ++to_stdout;
  if (to_stdout > 1) throw cli::UsageError("only one of -o, --log, --res, --test-res can be '-' (stdout)");
  const std::string output = vm.count("output") ? vm["output"].as<std::string>() : (to_stdout ? "" : "-");

  // Everything is read and checked before anything is written.
  TrainingRunOptions o;
  if (vm.count("learn-func")) o.learn_func = vm["learn-func"].as<std::string>();
  o.learn_params = vm["learn-params"].as<std::vector<float>>();
  o.setup.fast = vm.count("fast") != 0;
  if (vm.count("update-func")) o.update_func = vm["update-func"].as<std::string>();
  o.shuffle = vm.count("shuffle") != 0;
  o.sub_shuffle = vm.count("sub-shuffle") != 0;
  SubPatternOptions sub_patterns;
  if (vm.count("sub-pattern")) sub_patterns = SubPatternOptions::from_snns(vm["sub-pattern"].as<std::vector<int>>());
  // Without a seed SNNS seeds from the clock.
  o.seed = vm.count("seed") ? vm["seed"].as<long>() : static_cast<long>(std::time(nullptr));
  if (vm.count("init-func"))
    o.init = InitSpec::from_snns(vm["init-func"].as<std::string>(), vm.count("init-params")
                                                                       ? vm["init-params"].as<std::vector<float>>()
                                                                       : std::vector<float>{});
  o.session.cycles = cycles;
  o.session.test_interval = test_interval;
  o.session.keep_best = keep == "best";
  o.session.save_every = save_every;
  o.train_result = vm.count("res") != 0;
  o.test_result = vm.count("test-res") != 0;
  TrainingRunInputs in;
  cli::InputText net_input = cli::read_input(vm["net"].as<std::string>());
  in.net = load_net(net_input.text, net_input.name);
  cli::InputText pattern_input = cli::read_input(vm["patterns"].as<std::string>());
  in.train = load_patterns(pattern_input.text, pattern_input.name, sub_patterns);
  in.train_name = pattern_input.name;
  if (has_test) {
    cli::InputText test_input = cli::read_input(vm["test"].as<std::string>());
    in.test = load_patterns(test_input.text, test_input.name, sub_patterns);
    in.test_name = test_input.name;
  }
  TrainingRun run(std::move(in), o);

  // Files written before the end, named if training is interrupted.
  std::vector<std::string> kept;
  if (o.init && vm.count("init-net")) {
    kept.push_back(vm["init-net"].as<std::string>());
    cli::write_output(kept.back(), run.net_text(run.start().net, run.start().state));
  }
  int stop_signal = 0;
  const TrainingRunOutcome outcome = [&] {  // interrupts stop cleanly during training only
    SessionHooks hooks(run, vm.count("save-pattern") ? vm["save-pattern"].as<std::string>() : "", kept,
                       isatty(2) && !vm.count("quiet"), cycles);
    TrainingRunOutcome r = run.train(hooks);
    hooks.clear_progress();
    stop_signal = hooks.stop.signal_number();
    return r;
  }();
  const TrainingOutcome& t = outcome.training;
  if (t.stopped) throw cli::Interrupted(stop_signal, stopped_message(stop_signal, t.cycles_done, cycles, kept));

  if (outcome.test_result) cli::write_output(vm["test-res"].as<std::string>(), *outcome.test_result);
  if (outcome.train_result) cli::write_output(vm["res"].as<std::string>(), *outcome.train_result);
  if (vm.count("log")) cli::write_output(vm["log"].as<std::string>(), t.log);
  if (!output.empty()) {
    if (keep == "best" && !t.best)
      throw std::runtime_error("--keep best: no tested cycle had a finite test SSE; no net written");
    const NetSnapshot& kept_net = keep == "best" ? *t.best : t.final;
    cli::write_output(output, run.net_text(kept_net.net, kept_net.state));
  }
  if (!vm.count("quiet") && cycles > 0)
    std::fprintf(stderr, "cycle %d: SSE %g MSE %g SSEPU %g\n", cycles, t.last.sse, t.last.mse, t.last.ssepu);
}

}  // namespace

int main(int argc, char** argv) {
  // One program under two names: elman-train is what the Elman tools were
  // called before they trained every net; its command lines stay valid.
  const std::string name = cli::program_name(argv[0], "snns-train");
  const std::string learn_help = "learning function, SNNS's name (default: the net file's): " + [] {
    std::string list;
    for (const std::string& n : learning_function_names()) list += (list.empty() ? "" : ", ") + n;
    return list;
  }();
  const std::string init_help = "initialise before training, as initNet() (else the file's weights): " + [] {
    std::string list;
    for (const std::string& n : init_function_names()) list += (list.empty() ? "" : ", ") + n;
    return list;
  }();
  po::options_description options("Options");
  options.add_options()
      ("net", po::value<std::string>()->required(), "the net to train (.net, '-' for stdin)")
      ("patterns", po::value<std::string>()->required(), "training patterns (.pat, '-' for stdin)")
      ("test", po::value<std::string>(), "validation patterns, tested as SNNS's testNet()")
      ("test-interval", po::value<int>()->default_value(1), "test every K cycles (and after the last)")
      ("keep", po::value<std::string>()->default_value("last"), "net to write with -o: last, or best (lowest test SSE)")
      ("learn-func", po::value<std::string>(), learn_help.c_str())
      ("learn-params", po::value<std::vector<float>>()->multitoken()->composing()->default_value({}, ""),
       "SNNS's positional parameters (unset ones are 0, as in batchman)")
      ("update-func", po::value<std::string>(), "update function for result files, SNNS's name (default: the net "
       "file's; JE_Order for Elman and Jordan nets)")
      ("shuffle", "present the patterns in a new random order every cycle, as setShuffle(TRUE)")
      ("sub-shuffle", "the sub-patterns of each pattern likewise, as setSubShuffle(TRUE)")
      ("sub-pattern", po::value<std::vector<int>>()->multitoken()->composing(),
       "how variable-size patterns are cut, as setSubPattern: input size, input step, output size, output step "
       "per variable dimension (default: output windows of one position, input windows as much larger as the "
       "first pattern's input is larger than its output, shifted by one)")
      ("init-func", po::value<std::string>(), init_help.c_str())
      ("init-params", po::value<std::vector<float>>()->multitoken()->composing(),
       "its parameters, e.g. JE_Weights' 5: min max self other act; Randomize_Weights' 2: min max")
      ("seed", po::value<long>(), "random seed, as setSeed(S), for the init function and the shuffled order (default: the clock)")
      ("init-net", po::value<std::string>(), "write the net right after initialisation")
      ("cycles", po::value<int>()->required(), "number of trainNet() cycles")
      ("fast", "faster, not bit-identical to SNNS (see below)")
      ("output,o", po::value<std::string>(), "write the trained net here (default '-', stdout, unless another output uses stdout)")
      ("log", po::value<std::string>(), "per-cycle errors as TSV ('-' for stdout)")
      ("save-every", po::value<int>()->default_value(0), "write the net every K cycles")
      ("save-pattern", po::value<std::string>(), "file name for --save-every, e.g. ckpt_%04d.net")
      ("res", po::value<std::string>(), "after training, the training set's result file (as saveResult)")
      ("test-res", po::value<std::string>(), "after the final test, the test set's result file")
      ("quiet", "no summary or progress on stderr");
  const std::string usage = name + " --net FILE --patterns FILE [--learn-func NAME] --cycles N [options]";
  cli::ToolInfo info{
      name.c_str(), usage.c_str(),
      "Trains an SNNS net (feed-forward, Elman or Jordan) with SNNS 4.3's learning functions, reproducing "
      "SNNS's per-cycle errors and weights bit for bit. Without --init-func training starts from the file's "
      "weights, as SNNS after loadNet without initNet.",
      "The log has the columns cycle SSE MSE SSEPU (and test_SSE test_MSE test_SSEPU on tested cycles), values\n"
      "as %.9g. Result files include inputs and teaching outputs, as saveResult(FILE, 1, PAT, TRUE, TRUE).\n"
      "--res continues from the state the last cycle left, --test-res from the state the final test left,\n"
      "as SNNS's saveResult does.\n"
      "--fast gives up bit-identity with SNNS: sums are reordered and use fused multiply-adds, and on CPUs\n"
      "with AVX-512 a hidden Act_TanH layer uses a rational approximation of tanh (error under 1e-6), so\n"
      "errors and weights differ in the last bits and trajectories drift apart slowly (final errors stay\n"
      "close: on the paper's workload, 1000 cycles, within 0.1%). It applies to JE_Rprop and JE_Quickprop on\n"
      "Elman nets; the other functions and Jordan nets always run exact.\n"
      "The exact mode is bit-identical to SNNS and already runs batched over a second thread.\n"
      "SIGINT or SIGTERM stops training after the current cycle: the checkpoints and --init-net already\n"
      "written are kept (and named on stderr), the other outputs are not written, and the tool ends by the\n"
      "signal; a second interrupt ends it at once.\n"};
  return cli::run_tool(info, argc, argv, options, {}, run);
}

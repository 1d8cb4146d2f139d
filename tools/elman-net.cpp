// elman-net: creates an untrained Elman or Jordan net exactly as SNNS's
// BigNet panels do, optionally initialised with JE_Weights.
#include <sstream>

#include "formats/network_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/nets/bignet.h"
#include "lib/nets/init.h"
#include "lib/nets/network.h"

namespace {

namespace po = cli::po;

std::vector<int> int_list(const std::string& text, const char* option) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw cli::UsageError(std::string("--") + option + ": not a list of integers: " + text);
    values.push_back(v);
  }
  return values;
}

void run(const po::variables_map& vm) {
  nets::BignetOptions o;
  o.jordan = vm.count("jordan") != 0;
  o.output_context = vm.count("output-context") != 0;
  o.units.push_back(vm["inputs"].as<int>());
  for (int h : int_list(vm["hidden"].as<std::string>(), "hidden")) o.units.push_back(h);
  o.units.push_back(vm["outputs"].as<int>());
  if (vm.count("columns")) {
    o.columns = int_list(vm["columns"].as<std::string>(), "columns");
    if (o.columns.size() != o.units.size())
      throw cli::UsageError("--columns needs one value per layer (" + std::to_string(o.units.size()) + ")");
  }
  o.hidden_act = vm["hidden-act"].as<std::string>();
  o.output_act = vm["output-act"].as<std::string>();
  nets::parse_act_func(o.hidden_act);
  nets::parse_act_func(o.output_act);
  if (vm.count("name")) o.name = vm["name"].as<std::string>();
  snns::NetworkFile file = nets::make_bignet(o);
  if (vm.count("init-func")) {
    if (vm["init-func"].as<std::string>() != "JE_Weights")
      throw std::runtime_error("init function not supported: " + vm["init-func"].as<std::string>() + " (JE_Weights is)");
    if (!vm.count("seed")) throw cli::UsageError("--init-func needs --seed");
    auto init = nets::JeWeightsOptions::from_snns(
        vm.count("init-params") ? vm["init-params"].as<std::vector<float>>() : std::vector<float>{});
    nets::Network net = nets::Network::from_file(file, "elman-net");
    nets::NetState state = net.loaded_state();
    nets::Drand48 random(vm["seed"].as<long>());
    nets::je_weights(net, state, init, random);
    net.store(state, file);
  } else if (vm.count("init-params") || vm.count("seed")) {
    throw cli::UsageError("--init-params and --seed need --init-func");
  }
  cli::write_output(vm["output"].as<std::string>(), snns::write_network_file(file, snns::generated_at_now()));
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("inputs", po::value<int>()->required(), "number of input units")
      ("hidden", po::value<std::string>()->required(), "hidden layer sizes, e.g. 10 or 8,6 (Elman: 1 to 8 layers)")
      ("outputs", po::value<int>()->required(), "number of output units")
      ("columns", po::value<std::string>(), "columns per layer, input first, e.g. 1,2,1 (default 1 each)")
      ("output-context", "Elman: give the output layer a context layer too")
      ("jordan", "Jordan layout: one context unit per output unit")
      ("hidden-act", po::value<std::string>()->default_value("Act_Logistic"), "activation function of hidden units")
      ("output-act", po::value<std::string>()->default_value("Act_Logistic"), "activation function of output units")
      ("name", po::value<std::string>(), "network name (default: UNTITLED)")
      ("init-func", po::value<std::string>(), "JE_Weights: initialise the new net")
      ("init-params", po::value<std::vector<float>>()->multitoken()->composing(), "JE_Weights' 5 parameters: min max self other act")
      ("seed", po::value<long>(), "random seed for --init-func, as setSeed(S)")
      ("output,o", po::value<std::string>()->default_value("-"), "where to write the net ('-' for stdout)");
  cli::ToolInfo info{
      "elman-net", "elman-net --inputs I --hidden H[,H2...] --outputs O [options]",
      "Writes an Elman or Jordan net laid out exactly as SNNS 4.3's BigNet panels create it (learning function "
      "JE_BP, update function JE_Order, all values 0 unless --init-func)."};
  return cli::run_tool(info, argc, argv, options, {}, run);
}

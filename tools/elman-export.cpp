// elman-export: a trained net as C source or as an ONNX model.
#include <stdexcept>

#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/nets/files.h"
#include "lib/export/exporter.h"

namespace {

namespace po = cli::po;

void run(const po::variables_map& vm) {
  const std::string name = vm["name"].as<std::string>();
  std::unique_ptr<netexport::Exporter> exporter;
  try {
    netexport::check_name(name);
    exporter = netexport::exporter_for(vm["format"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  cli::InputText input = cli::read_input(vm["net"].as<std::string>());
  const nets::LoadedNet loaded = nets::load_net(input.text, input.name);
  // Everything is made before anything is written.
  const std::vector<netexport::ExportedFile> files = exporter->files(loaded, name);
  const std::string folder = vm["output"].as<std::string>();
  for (const netexport::ExportedFile& f : files) cli::write_output(folder + "/" + f.file_name, f.content);
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("net", po::value<std::string>()->required(), "the trained net (.net, '-' for stdin)")
      ("format", po::value<std::string>()->required(), "c (NAME.h and NAME.c) or onnx (NAME.onnx)")
      ("name", po::value<std::string>()->required(), "C identifier: prefix of the C API, file name, ONNX graph name")
      ("output,o", po::value<std::string>()->required(), "folder the files are written into (it must exist)");
  const char* details =
      "C: dependency-free C99 (libm only), reentrant (one NAME_state per sequence, no\n"
      "globals that change, no allocation): NAME_reset(&s) puts the contexts to the\n"
      ".net file's activations, NAME_step(&s, in, out) applies the net once as\n"
      "elman-test and ode-runner do (SNNS's JE_Order). Compiled with\n"
      "-std=c99 -O2 -ffp-contract=off (no FMA contraction, no fast-math, SSE or\n"
      "AArch64 float), its outputs are bit for bit ours; NAME.h explains.\n"
      "NAME_entry is a table for hosts that dlopen the compiled net\n"
      "(ode-runner --controller plugin --plugin NAME.so).\n"
      "ONNX: one step as an opset-13 graph, float32: inputs input [1,I] and state_in\n"
      "[1,C], outputs output [1,O] and state_out [1,C] (feed it back as state_in).\n"
      "The first step's state_in, the .net file's context outputs, is the metadata\n"
      "entry initial_state (space-separated). The model passes ONNX's checker.\n";
  cli::ToolInfo info{"elman-export", "elman-export --net FILE --format c|onnx --name NAME -o FOLDER",
                     "Exports a trained Elman or Jordan net (any number of hidden layers and contexts; Act_Logistic, "
                     "Act_TanH, Act_Identity, Act_IdentityPlusBias) as C source or as an ONNX model, starting "
                     "from the context activations of the file.",
                     details};
  return cli::run_tool(info, argc, argv, options, {}, run);
}

// sweep-merge: one table from the parts of a sweep (samples/robustness.sh's
// jobs, run by GNU parallel, over ssh or as a Slurm array), whichever machine
// ran them and in whatever order they finished.
#include <filesystem>
#include <optional>
#include <string>

#include "formats/error.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/stats/sweep_merge.h"

namespace {

namespace po = cli::po;

const char* const kDetails =
    "SWEEP_DIR holds parts.tsv, the manifest: a header whose first column is\n"
    "\"part\", then one row per job naming its result file (relative to\n"
    "SWEEP_DIR) and the labels its rows get (the manifest's other columns).\n"
    "OUT gets the parts' header once, plus the label columns, then every\n"
    "part's rows in the manifest's order. The column wall_seconds (how long a\n"
    "walk took on its machine) is left out, so that the same jobs give the same\n"
    "table, byte for byte, on any machine. A missing part or one with another\n"
    "header is one line \"file:line: what is wrong\", and OUT is not written.\n";

void run(const po::variables_map& vm) {
  const std::string sweep = vm["sweep"].as<std::string>();
  const std::string manifest_path = sweep + "/parts.tsv";
  if (!std::filesystem::exists(manifest_path)) throw std::runtime_error(manifest_path + ": no such file");
  const cli::InputText manifest = cli::read_input(manifest_path);
  try {
    const std::string merged =
        stats::merge_sweep(stats::Table(manifest.text, manifest.name), [&sweep](const std::string& part) {
          const std::string path = sweep + "/" + part;
          return std::filesystem::is_regular_file(path) ? std::optional<std::string>(cli::read_input(path).text)
                                                        : std::nullopt;
        });
    cli::write_output(vm["output"].as<std::string>(), merged);
  } catch (const stats::TableError& e) {
    const std::string file = e.file() == manifest.name ? e.file() : sweep + "/" + e.file();
    throw snns::FileError(file, e.line(), e.message(), e.near());
  }
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("sweep", po::value<std::string>()->required()->value_name("SWEEP_DIR"), "the sweep's folder")
      ("output,o", po::value<std::string>()->required()->value_name("OUT"), "the merged table ('-': stdout)");
  po::positional_options_description positional;
  positional.add("sweep", 1).add("output", 1);
  const cli::ToolInfo info{"sweep-merge", "sweep-merge SWEEP_DIR OUT",
                           "Builds one table from the parts of a sweep, whichever machine or engine ran its jobs "
                           "and in whatever order they finished.",
                           kDetails};
  return cli::run_tool(info, argc, argv, options, positional, run);
}

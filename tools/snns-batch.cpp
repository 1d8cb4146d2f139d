// snns-batch: runs SNNS batch programs (batchman's language) over this
// toolchain's engine, with batchman's command line.
#include <string>

#include "lib/batch/help.h"
#include "lib/batch/run.h"
#include "lib/batch/snns_calls.h"
#include "lib/cli/tool.h"

int main(int argc, char** argv) {
  namespace po = cli::po;
  po::options_description options("Options (batchman's)");
  options.add_options()
      ("file,f", po::value<std::string>()->value_name("FILE"), "read the program from FILE (standard input without it)")
      ("log,l", po::value<std::string>()->value_name("FILE"), "write a copy of the output to FILE")
      ("parse-only,p", "check the program's syntax only; run nothing")
      ("quiet,q", "no progress lines (\"#  ...\"), no warnings, no \"Exiting with status\" line")
      ("silent,s", "no warnings");
  const std::string details =
      batch::help_text(batch::SnnsCalls::signatures(), batch::SnnsCalls::refused());
  const cli::ToolInfo info{
      "snns-batch", "snns-batch [-f FILE] [-l FILE] [-p] [-q] [-s]",
      "Runs an SNNS batch program (a batchman .bat file) unchanged: its language, its SNNS calls over "
      "this toolchain's nets, its output (progress lines included) and exit status as SNNS 4.3's batchman "
      "gives them.",
      details.c_str()};
  int status = 0;
  const int rc = cli::run_tool(info, argc, argv, options, {}, [&](const po::variables_map& vm) {
    batch::RunOptions run;
    if (vm.count("file")) run.program = vm["file"].as<std::string>();
    if (vm.count("log")) run.log = vm["log"].as<std::string>();
    run.parse_only = vm.count("parse-only") > 0;
    run.quiet = vm.count("quiet") > 0;
    run.silent = vm.count("silent") > 0;
    batch::SnnsCalls calls;
    status = batch::run_batch(run, calls);
  });
  return rc != 0 ? rc : status;
}

#include "lib/cli/tool.h"

#include <iostream>

#include "formats/error.h"
#include "project_version.h"

namespace cli {

int run_tool(const ToolInfo& info, int argc, char** argv, po::options_description options,
             const po::positional_options_description& positional,
             const std::function<void(const po::variables_map&)>& body) {
  options.add_options()
      ("help,h", "print this help and exit")
      ("version", "print the version and exit");
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << info.usage << "\n\n" << info.summary << "\n\n" << options;
      if (*info.details) std::cout << "\n" << info.details;
      return 0;
    }
    if (vm.count("version")) {
      std::cout << info.name << " " << PROJECT_VERSION_STRING << "\n";
      return 0;
    }
    po::notify(vm);
    body(vm);
    return 0;
  } catch (const po::error& e) {
    std::cerr << info.name << ": " << e.what() << " (see " << info.name << " --help)\n";
  } catch (const UsageError& e) {
    std::cerr << info.name << ": " << e.what() << " (see " << info.name << " --help)\n";
  } catch (const snns::FileError& e) {
    std::cerr << e.what() << "\n";  // already "file:line: what is wrong"
  } catch (const std::exception& e) {
    std::cerr << info.name << ": " << e.what() << "\n";
  }
  return 1;
}

}  // namespace cli

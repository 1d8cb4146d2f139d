#pragma once
// The frame every tool's main runs in: --help and --version, option errors,
// and one line on stderr with exit status 1 for any failure (for a file
// error that line is followed by the offending line and a caret).
#include <boost/program_options.hpp>
#include <functional>
#include <string>

namespace cli {

namespace po = boost::program_options;

struct ToolInfo {
  const char* name;     // e.g. "snns-fmt"
  const char* usage;    // e.g. "snns-fmt [options] [FILE|-]..."
  const char* summary;  // one paragraph for --help, after the usage line
  const char* details = "";  // text printed after the options in --help
};

// Parses the command line against `options` (to which --help and --version
// are added) and `positional`, then calls `body`. Composing multi-token
// options take negative numbers ("--init-params 1 -1 0.3 1 0.5"). Returns the exit status:
// 0 on success, 1 on bad usage, bad input or output that could not be written
// (stdout included; message on stderr), 0 after --help/--version. SIGINT and
// SIGTERM end the tool by the signal, after removing temporary files (see
// interrupt.h).
int run_tool(const ToolInfo& info, int argc, char** argv, po::options_description options,
             const po::positional_options_description& positional,
             const std::function<void(const po::variables_map&)>& body);

// The name the program was started by (argv[0] without its folder), or
// `fallback` where argv[0] is empty.
std::string program_name(const char* argv0, const std::string& fallback);

// A whole finite number, or cli::UsageError "OPTION: not a number (near "text")".
double parse_number(const std::string& text, const std::string& option);

// Thrown by tools for a bad combination of options; printed as
// "NAME: message".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cli

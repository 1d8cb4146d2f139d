#include "lib/cli/tool.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "formats/error.h"
#include "lib/cli/interrupt.h"
#include "lib/cli/io.h"
#include "project_version.h"

namespace cli {
namespace {

bool is_number(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return *end == '\0';
}

// Boost.Program_options reads "-1" as an option, so a list option could not
// take negative numbers ("--init-params 1 -1 0.3 1 0.5"): every number after
// a composing multi-token option becomes its own "--option=value" argument.
std::vector<std::string> number_lists_attached(int argc, char** argv, const po::options_description& options) {
  std::vector<std::string> lists;
  for (const auto& option : options.options())
    if (option->semantic()->max_tokens() > 1 && option->semantic()->is_composing())
      lists.push_back(option->long_name());
  std::vector<std::string> args;
  std::string current;  // the list option being read, if any
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!current.empty() && is_number(arg)) {
      args.push_back("--" + current + "=" + arg);
      continue;
    }
    current.clear();
    for (const std::string& name : lists)
      if (arg == "--" + name) current = name;
    if (current.empty()) args.push_back(arg);
  }
  return args;
}

po::variables_map parse(const std::vector<std::string>& args, const po::options_description& options,
                        const po::positional_options_description& positional) {
  po::variables_map vm;
  po::store(po::command_line_parser(std::vector<std::string>(args.begin() + 1, args.end()))
                .options(options)
                .positional(positional)
                .run(),
            vm);
  return vm;
}

// Boost reads "nan" and "inf" as numbers; no option of the tools means them.
void require_finite(const po::variables_map& vm) {
  for (const auto& [name, entry] : vm) {
    const boost::any& value = entry.value();
    std::vector<double> numbers;
    if (const auto* d = boost::any_cast<double>(&value)) numbers = {*d};
    if (const auto* f = boost::any_cast<float>(&value)) numbers = {*f};
    if (const auto* list = boost::any_cast<std::vector<float>>(&value)) numbers.assign(list->begin(), list->end());
    if (const auto* list = boost::any_cast<std::vector<double>>(&value)) numbers = *list;
    for (double x : numbers)
      if (!std::isfinite(x)) throw UsageError("--" + name + ": not a finite number");
  }
}

// Boost.Program_options loops forever building the message of an error whose
// offending text holds one of its placeholders ("--cycles=%value%"), so such
// an error is described from the arguments with every '%' shown as '?'.
std::string parse_error_text(const po::error& error, std::vector<std::string> args,
                             const po::options_description& options,
                             const po::positional_options_description& positional) {
  bool percent = false;
  for (std::string& a : args)
    if (a.find('%') != std::string::npos) {
      percent = true;
      std::replace(a.begin(), a.end(), '%', '?');
    }
  if (!percent) return error.what();
  try {
    po::variables_map vm = parse(args, options, positional);
    po::notify(vm);
  } catch (const po::error& again) {
    return again.what();
  }
  return "bad command line";
}

}  // namespace

double parse_number(const std::string& text, const std::string& option) {
  // strtod, not std::stod: a value too small for a double (1e-310) is still
  // the number it rounds to, where stod throws.
  char* end = nullptr;
  const double value = text.empty() ? 0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw UsageError(option + ": not a number (near \"" + text + "\")");
  return value;
}

int run_tool(const ToolInfo& info, int argc, char** argv, po::options_description options,
             const po::positional_options_description& positional,
             const std::function<void(const po::variables_map&)>& body) {
  options.add_options()
      ("help,h", "print this help and exit")
      ("version", "print the version and exit");
  install_interrupt_handlers();
  StdoutCapture capture;
  const std::vector<std::string> args = number_lists_attached(argc, argv, options);
  try {
    po::variables_map vm = parse(args, options, positional);
    require_finite(vm);
    if (vm.count("help")) {
      std::cout << "Usage: " << info.usage << "\n\n" << info.summary << "\n\n" << options;
      if (*info.details) std::cout << "\n" << info.details;
    } else if (vm.count("version")) {
      std::cout << info.name << " " << PROJECT_VERSION_STRING << "\n";
    } else {
      po::notify(vm);
      body(vm);
    }
    flush_stdout();
    return 0;
  } catch (const Interrupted& e) {
    std::cerr << info.name << ": " << e.what() << "\n";
    die_by_signal(e.signal_number());
  } catch (const po::error& e) {
    std::cerr << info.name << ": " << parse_error_text(e, args, options, positional) << " (see " << info.name
              << " --help)\n";
  } catch (const UsageError& e) {
    std::cerr << info.name << ": " << e.what() << " (see " << info.name << " --help)\n";
  } catch (const snns::FileError& e) {
    std::cerr << snns::diagnostic(e);  // "file:line:col: what is wrong", the line, a caret
  } catch (const std::exception& e) {
    std::cerr << info.name << ": " << e.what() << "\n";
  }
  return 1;
}

std::string program_name(const char* argv0, const std::string& fallback) {
  const std::string path = argv0 ? argv0 : "";
  const std::string base = path.substr(path.find_last_of('/') + 1);
  return base.empty() ? fallback : base;
}

}  // namespace cli

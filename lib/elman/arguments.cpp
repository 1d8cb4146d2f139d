#include "lib/elman/arguments.h"

#include <cstdlib>

namespace elman {
namespace {

bool is_number(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return *end == '\0';
}

}  // namespace

NumberArguments::NumberArguments(int argc, char** argv, const std::vector<std::string>& options) {
  std::string current;  // the list option being read, if any
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (!current.empty() && is_number(arg)) {
      args_.push_back("--" + current + "=" + arg);
      continue;
    }
    current.clear();
    for (const std::string& o : options)
      if (arg == "--" + o) current = o;
    if (current.empty()) args_.push_back(arg);
  }
  for (std::string& a : args_) pointers_.push_back(a.data());
  pointers_.push_back(nullptr);
}

}  // namespace elman

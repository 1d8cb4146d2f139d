#pragma once
// Lets list options take negative numbers ("--init-params 1 -1 0.3 1 0.5"),
// which Boost.Program_options would read as options: every number after
// one of `options` becomes its own "--option=value" argument (the options
// must be declared composing).
#include <string>
#include <vector>

namespace elman {

class NumberArguments {
 public:
  NumberArguments(int argc, char** argv, const std::vector<std::string>& options);
  int argc() const { return static_cast<int>(pointers_.size()) - 1; }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> args_;
  std::vector<char*> pointers_;
};

}  // namespace elman

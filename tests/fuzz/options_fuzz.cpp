// libFuzzer target for the tools' command lines: cli::parse_number on the
// raw bytes, and cli::run_tool with options like the tools' (composing
// multi-token number lists as elman-train's --learn-params and
// --init-params, int, double and string options, a switch, positional
// files) on an argv split from the bytes at NUL bytes. Whatever the input:
// no crash, no sanitizer report, exit status 0 or 1, and parse_number
// accepts exactly the whole finite numbers strtod reads.
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include "lib/cli/tool.h"

namespace {

namespace po = cli::po;

class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// Silences the tool frame for one call: --help and every error message
// would otherwise flood the fuzzer's log. std::cout and std::cerr get a null
// buffer; file descriptor 1 goes to /dev/null too, because run_tool may write
// stdout through its own buffer straight to the descriptor. Descriptor 2
// stays, so sanitizer reports still show.
class Silence {
 public:
  Silence() : out_(std::cout.rdbuf(&null_)), err_(std::cerr.rdbuf(&null_)) {
    std::fflush(stdout);
    saved_stdout_ = dup(STDOUT_FILENO);
    static const int dev_null = open("/dev/null", O_WRONLY);
    dup2(dev_null, STDOUT_FILENO);
  }
  ~Silence() {
    std::cout.flush();
    std::fflush(stdout);
    dup2(saved_stdout_, STDOUT_FILENO);
    close(saved_stdout_);
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  Silence(const Silence&) = delete;
  Silence& operator=(const Silence&) = delete;

 private:
  NullBuffer null_;
  std::streambuf* out_;
  std::streambuf* err_;
  int saved_stdout_ = -1;
};

// parse_number's contract, checked against strtod: a value only for a text
// strtod reads whole (no NUL inside), and then strtod's finite value, also
// where it underflows (1e-310, 1e-400).
void check_parse_number(const std::string& text) {
  char* end = nullptr;
  const double expected = std::strtod(text.c_str(), &end);
  const bool whole = !text.empty() && end == text.c_str() + text.size() && std::isfinite(expected);
  try {
    const double value = cli::parse_number(text, "--rate");
    if (!whole || value != expected) std::abort();
  } catch (const cli::UsageError&) {
    if (whole) std::abort();
  }
}

po::options_description tool_options() {
  po::options_description options("options");
  options.add_options()
      ("learn-params", po::value<std::vector<float>>()->multitoken()->composing()->default_value({}, ""), "numbers")
      ("init-params", po::value<std::vector<float>>()->multitoken()->composing(), "numbers")
      ("cycles", po::value<int>()->default_value(1), "an int")
      ("seed", po::value<long>(), "a long")
      ("rate", po::value<double>(), "a double")
      ("learn-func", po::value<std::string>(), "a string")
      ("output,o", po::value<std::string>()->default_value("-"), "a string with a short name")
      ("quiet", po::bool_switch(), "a switch")
      ("file", po::value<std::vector<std::string>>(), "positional files");
  return options;
}

// What a tool body does with its strings: numbers given as text (as the
// tools' comma lists and --columns) go through parse_number; the last one
// unchecked, so a UsageError leaves the body as in the tools.
void body(const po::variables_map& vm) {
  std::vector<std::string> texts;
  if (vm.count("learn-func")) texts.push_back(vm["learn-func"].as<std::string>());
  texts.push_back(vm["output"].as<std::string>());
  if (vm.count("file"))
    for (const std::string& f : vm["file"].as<std::vector<std::string>>()) texts.push_back(f);
  for (const std::string& t : texts) check_parse_number(t);
  if (vm["cycles"].as<int>() < 0) throw cli::UsageError("--cycles: must not be negative");
  cli::parse_number(texts.front(), "--learn-func");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  check_parse_number(bytes);

  std::vector<std::string> args{"options_fuzz"};
  size_t start = 0;
  for (size_t i = 0; i <= size; ++i)
    if (i == size || bytes[i] == '\0') {
      args.push_back(bytes.substr(start, i - start));
      start = i + 1;
    }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  po::positional_options_description positional;
  positional.add("file", -1);
  const cli::ToolInfo info{"options_fuzz", "options_fuzz [options] [FILE]...", "Fuzzed options."};
  int status = 0;
  {
    Silence silence;
    status = cli::run_tool(info, static_cast<int>(args.size()), argv.data(), tool_options(), positional, body);
  }
  if (status != 0 && status != 1) std::abort();
  return 0;
}

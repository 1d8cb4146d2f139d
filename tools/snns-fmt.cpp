// snns-fmt: load SNNS network and pattern files and print them as SNNS 4.3
// saves them after loading (or only check them).
#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include "formats/error.h"
#include "formats/network_file.h"
#include "formats/pattern_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"

namespace {

enum class Kind { Network, Pattern, Result, Unknown };

Kind kind_of(const std::string& text) {
  size_t p = 0;
  // The readers skip blank and '#' lines before the first line.
  for (;;) {
    while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
    if (p < text.size() && text[p] == '#') {
      while (p < text.size() && text[p] != '\n') ++p;
      continue;
    }
    break;
  }
  std::string_view rest(text.data() + p, text.size() - p);
  if (rest.rfind("SNNS network definition file", 0) == 0) return Kind::Network;
  if (rest.rfind("SNNS pattern definition file", 0) == 0) return Kind::Pattern;
  if (rest.rfind("SNNS result file", 0) == 0) return Kind::Result;
  return Kind::Unknown;
}

struct Options {
  bool check = false;       // validate only, print nothing
  bool keep_order = false;  // write .net lists in file order (not SNNS's behaviour)
  bool concat = false;      // the patterns of all files as one file
  std::string output;       // empty: stdout
};

std::string format_file(const cli::InputText& input, const Options& options) {
  switch (kind_of(input.text)) {
    case Kind::Network: {
      snns::NetworkFile net = snns::read_network_file(input.text, input.name);
      if (options.keep_order) snns::reverse_list_order(net);
      return snns::write_network_file(net, snns::generated_at_now());
    }
    case Kind::Pattern:
      return snns::write_pattern_file(snns::read_pattern_file(input.text, input.name), snns::generated_at_now());
    case Kind::Result:
      throw snns::FileError(input.name, 1, "SNNS result file: SNNS has no reader for result files, so there is no "
                                           "\"as SNNS would save it\" to print");
    case Kind::Unknown: break;
  }
  throw snns::FileError(input.name, 1,
                        "not an SNNS file: the first line must start with \"SNNS network definition file\" or "
                        "\"SNNS pattern definition file\"");
}

const char* kDetails =
    "Each FILE (\"-\" or none: standard input) is recognised by its first line:\n"
    "  \"SNNS network definition file\"  a .net, loaded and saved as SNNS 4.3 does\n"
    "  \"SNNS pattern definition file\"  a .pat, saved as V4.2 as SNNS 4.3 does\n"
    "  \"SNNS result file\"              refused: SNNS cannot read result files\n"
    "The output is what SNNS writes after loading the file, with the current time\n"
    "on the \"generated at\" line (SOURCE_DATE_EPOCH, if set, replaces the clock).\n"
    "\n"
    "Note: SNNS keeps links, site and type tables and site lists in reverse file\n"
    "order, so a .net load->save reverses those lists, as SNNS does. Formatting\n"
    "SNNS's own output once more therefore gives back the original SNNS-written\n"
    "file, not the first output. --keep-order writes the lists in the order they\n"
    "were read instead: a canonical layout that snns-fmt --keep-order leaves\n"
    "unchanged, but not what SNNS writes.\n"
    "\n"
    "A file SNNS would refuse is refused with \"file:line:col: reason\" on stderr,\n"
    "then the line and a caret under the spot, and exit status 1; nothing is\n"
    "written for it. With -o a regular output file is replaced atomically, or\n"
    "left as it was on any error; a device, a FIFO or /dev/fd/N is written in\n"
    "place.\n";

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<std::string> files;
  cli::po::options_description desc("options");
  desc.add_options()
      ("check", cli::po::bool_switch(&options.check), "only validate: print nothing, exit 1 at the first bad file")
      ("keep-order", cli::po::bool_switch(&options.keep_order),
       "write .net lists in file order instead of reversing them (not what SNNS does)")
      ("concat", cli::po::bool_switch(&options.concat),
       "pattern files only: write the patterns of all FILEs, in order, as one pattern file (same unit counts)")
      ("output,o", cli::po::value(&options.output), "write to FILE instead of stdout; one input only, or --concat")
      ("file", cli::po::value(&files), "input files");
  cli::po::positional_options_description positional;
  positional.add("file", -1);
  const cli::ToolInfo info{"snns-fmt", "snns-fmt [options] [FILE|-]...",
                           "Reads SNNS network (.net) and pattern (.pat) files and prints each as SNNS 4.3 "
                           "would save it after loading it.",
                           kDetails};
  return cli::run_tool(info, argc, argv, desc, positional, [&](const cli::po::variables_map&) {
    if (files.empty()) files.push_back("-");
    if (options.concat) {
      std::vector<snns::PatternSet> sets;
      std::vector<std::string> names;
      for (const std::string& path : files) {
        const cli::InputText input = cli::read_input(path);
        if (kind_of(input.text) != Kind::Pattern)
          throw snns::FileError(input.name, 1, "--concat: not an SNNS pattern file");
        sets.push_back(snns::read_pattern_file(input.text, input.name));
        names.push_back(input.name);
      }
      const std::string text = snns::write_pattern_file(snns::concatenate(sets, names), snns::generated_at_now());
      if (options.check) return;
      if (options.output.empty()) std::cout << text << std::flush;
      else cli::write_output(options.output, text);
      return;
    }
    if (!options.output.empty() && files.size() != 1)
      throw cli::UsageError("-o needs exactly one input file (or --concat)");
    std::string all;
    for (const std::string& path : files) {
      std::string text = format_file(cli::read_input(path), options);
      if (!options.check) all += text;
    }
    if (options.check) return;
    if (options.output.empty()) std::cout << all << std::flush;
    else cli::write_output(options.output, all);
  });
}

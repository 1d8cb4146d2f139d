// survival-table: survival counts, Wilson intervals and Fisher exact tests
// of a merged walk sweep, per method and disturbance.
#include <string>
#include <vector>

#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/stats/survival_table.h"

namespace {

namespace po = cli::po;

const char* kDetails =
    "Input: one merged walk TSV (FILE, \"-\" or none: standard input), such as\n"
    "samples/sweep-merge.sh writes: a header row, then one row per walk in any\n"
    "order. It needs the columns condition (the disturbance, e.g. \"push 7 N s\"),\n"
    "column (the method), fell (0/1), walks (0/1) and distance_m; others are\n"
    "ignored. A walk survived when fell is 0 and walked when walks is 1.\n"
    "\n"
    "--tsv: one row per method and disturbance with walks, columns method,\n"
    "disturbance, trials, survived, walked, mean_distance_m (%.3f); methods in\n"
    "the order of --methods (default: of first appearance), disturbances in the\n"
    "order of first appearance. --methods also leaves out the methods it does\n"
    "not name.\n"
    "\n"
    "--md: Markdown. Table 1, a row per disturbance and a column per method:\n"
    "\"S/N (lo\u2013hi %), W walk, D m\": S of N walks survived, the 95 % Wilson\n"
    "score interval of the survival rate in whole percent, W walks walked, the\n"
    "mean distance D. Table 2, a column per method but the baseline: the\n"
    "p-value (%.3g; bold below 0.05) of the one-sided Fisher exact test of \"the\n"
    "method survives more often than the baseline\" (the upper tail of the\n"
    "hypergeometric distribution given the 2x2 table's margins). Each\n"
    "--also-against NAME adds such a table against NAME. A method without walks\n"
    "in a disturbance gets \"\u2014\".\n"
    "\n"
    "--goal \"D1,D2\" adds a section Goal judging each method but the baseline and\n"
    "the --also-against methods. A method meets the goal when every part holds:\n"
    "its survival rate is at least the baseline's in each disturbance (a part\n"
    "each), the one-sided Fisher p-value is below 0.05 in each of D1, D2, ... (a\n"
    "part each), and its mean distance in disturbance \"none\" is at least 0.9 x\n"
    "the baseline's (one part). A disturbance without walks of the method or the\n"
    "baseline is not checked and is named as such. One line per method names the\n"
    "parts it misses with their numbers; a last line names the method closest\n"
    "to the goal: fewest parts missed, then the smallest largest p-value in the\n"
    "goal's disturbances.\n"
    "\n"
    "Bad input is one line \"FILE:LINE: what is wrong (near \"text\")\" on stderr\n"
    "(a missing column, fell or walks not 0/1, distance_m not a number, a row\n"
    "with another number of fields than the header) and exit status 1; nothing\n"
    "is written then. An output file is replaced atomically (\"-\": stdout).\n";

std::vector<std::string> strings(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::vector<std::string>>() : std::vector<std::string>{};
}

void run(const po::variables_map& vm) {
  const std::string tsv = vm.count("tsv") ? vm["tsv"].as<std::string>() : "";
  const std::string md = vm.count("md") ? vm["md"].as<std::string>() : "";
  if (tsv.empty() && md.empty()) throw cli::UsageError("nothing to write: give --tsv FILE, --md FILE or both");
  if (tsv == md) throw cli::UsageError("--tsv and --md name the same file");
  if (vm.count("goal") && md.empty()) throw cli::UsageError("--goal is a section of the Markdown: give --md FILE");
  stats::TableOptions options;
  if (vm.count("methods")) options.methods = stats::parse_list(vm["methods"].as<std::string>(), "--methods");
  for (const std::string& text : strings(vm, "label")) options.labels.insert(stats::parse_label(text));
  options.baseline = vm["baseline"].as<std::string>();
  options.also_against = strings(vm, "also-against");
  if (vm.count("goal")) options.goal = stats::parse_list(vm["goal"].as<std::string>(), "--goal");

  const cli::InputText input = cli::read_input(vm["file"].as<std::string>());
  const stats::Walks walks = stats::read_walks(input.text, input.name);
  // Both texts first, so that an error leaves no file written.
  const std::string tsv_text = tsv.empty() ? "" : stats::survival_tsv(walks, options);
  const std::string md_text = md.empty() ? "" : stats::survival_markdown(walks, options);
  if (!tsv.empty()) cli::write_output(tsv, tsv_text);
  if (!md.empty()) cli::write_output(md, md_text);
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("tsv", po::value<std::string>()->value_name("FILE"),
       "write the counts per method and disturbance as TSV ('-': stdout)")
      ("md", po::value<std::string>()->value_name("FILE"), "write the Markdown tables ('-': stdout)")
      ("methods", po::value<std::string>()->value_name("LIST"),
       "the methods shown (\"a,b,c\"), in this order (default: all, in order of first appearance)")
      ("label", po::value<std::vector<std::string>>()->composing()->value_name("NAME=TEXT"),
       "Markdown name of method NAME (repeatable; default NAME)")
      ("baseline", po::value<std::string>()->default_value("teacher")->value_name("NAME"),
       "the method the others are tested against")
      ("also-against", po::value<std::vector<std::string>>()->composing()->value_name("NAME"),
       "one more Fisher table, every other method against NAME (repeatable)")
      ("goal", po::value<std::string>()->value_name("LIST"),
       "add the Goal section, its Fisher part in these disturbances (\"D1,D2\")")
      ("file", po::value<std::string>()->default_value("-")->value_name("FILE"), "the merged walk TSV");
  po::positional_options_description positional;
  positional.add("file", 1);
  const cli::ToolInfo info{"survival-table", "survival-table [options] --tsv FILE|--md FILE [FILE|-]",
                           "Counts the walks of a merged sweep that survived (no fall) and walked, per method "
                           "and disturbance, and compares the methods' survival with a baseline: Wilson score "
                           "intervals and one-sided Fisher exact tests.",
                           kDetails};
  return cli::run_tool(info, argc, argv, options, positional, run);
}

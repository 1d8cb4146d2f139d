// survival-table: survival counts, Wilson intervals and Fisher exact tests
// of a merged walk sweep, per method and disturbance.
#include <string>
#include <vector>

#include <stdexcept>

#include "formats/error.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/stats/survival_table.h"

namespace {

namespace po = cli::po;

const char* kDetails =
    "Input: merged walk TSVs (FILE..., \"-\" or none: standard input; several are\n"
    "pooled), such as sweep-merge writes: a header row, then one row\n"
    "per walk in any order. It needs the columns condition (the disturbance, e.g. \"push 7 N s\"),\n"
    "column (the method), fell (0/1), walks (0/1) and distance_m; others are\n"
    "ignored. A walk survived when fell is 0 and walked when walks is 1. An\n"
    "optional column crossed (1, 0, or NA on a terrain without stairs or a\n"
    "ramp) counts the walks that crossed their flight.\n"
    "\n"
    "--tsv: one row per method and disturbance with walks, columns method,\n"
    "disturbance, trials, survived, walked, mean_distance_m (%.3f), and when\n"
    "some walks have a flight crossed (the count; NA where they have none); methods in\n"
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
    "in a disturbance gets \"\u2014\". Where walks have a flight, a section\n"
    "Crossing the flight follows: \"C/N (lo\u2013hi %)\" crossed per method and\n"
    "disturbance with a flight, and the same Fisher tables of crossing.\n"
    "\n"
    "--counts-md: Table 1's counts alone, \"S/N (W/N), D m\", under a caption\n"
    "naming --duration and --trials and over an optional --note.\n"
    "\n"
    "--agreement A,B: --tsv gets, per disturbance, condition, A (\"S/N\"), A_m\n"
    "(mean distance, %.2f), B, B_m and fisher_p, the two-sided Fisher exact test\n"
    "(as R's fisher.test; %.3f); NA where one of them has no walks.\n"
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
    "The goal as requirements instead (not with --goal), judging the same methods:\n"
    "  --require \"crossed:stairs 4 cm>=36\"  at least 36 walks crossed there\n"
    "      (\"survived:D>=N\": survived; repeatable, a requirement each);\n"
    "  --at-least-as NAME  survived at least as often as NAME in every\n"
    "      disturbance, and crossed at least as often where there is a flight;\n"
    "  --significant N --significant-in \"D1,D2,...\"  one-sided Fisher p < 0.05\n"
    "      against the baseline and every --also-against method (all of them)\n"
    "      in at least N of the disturbances, by crossed where there is a flight,\n"
    "      else by survived;\n"
    "  --pace F  mean distance in \"none\" at least F x the baseline's.\n"
    "The section Goal lists per method each requirement met or missed with its\n"
    "numbers, and names the best method: the most requirements met, then the\n"
    "fewest falls over all disturbances.\n"
    "\n"
    "Bad input is one line \"FILE:LINE: what is wrong (near \"text\")\" on stderr\n"
    "(a missing column, fell or walks not 0/1, crossed not 0/1/NA, distance_m\n"
    "not a number, a row\n"
    "with another number of fields than the header) and exit status 1; nothing\n"
    "is written then. An output file is replaced atomically (\"-\": stdout).\n";

std::vector<std::string> strings(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::vector<std::string>>() : std::vector<std::string>{};
}

std::string text(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::string>() : "";
}

// The library's words for a bad value, with the option that gave it.
template <class F>
auto option_value(const char* option, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--") + option + ": " + e.what());
  }
}

void run(const po::variables_map& vm) {
  const std::string tsv = text(vm, "tsv"), md = text(vm, "md"), counts = text(vm, "counts-md");
  if (tsv.empty() && md.empty() && counts.empty())
    throw cli::UsageError("nothing to write: give --tsv FILE, --md FILE or --counts-md FILE");
  if ((!tsv.empty() && (tsv == md || tsv == counts)) || (!md.empty() && md == counts))
    throw cli::UsageError("two outputs name the same file");
  for (const char* goal : {"goal", "require", "at-least-as", "significant", "pace"})
    if (vm.count(goal) && md.empty())
      throw cli::UsageError(std::string("--") + goal + " is a part of the Markdown's Goal section: give --md FILE");
  if (vm.count("significant") != vm.count("significant-in"))
    throw cli::UsageError("--significant N and --significant-in LIST come together");
  if (!counts.empty() && !(vm.count("duration") && vm.count("trials")))
    throw cli::UsageError("--counts-md needs --duration and --trials for its caption");
  stats::TableOptions options;
  if (vm.count("methods")) options.methods = option_value("methods", [&] { return stats::parse_list(text(vm, "methods")); });
  for (const std::string& label : strings(vm, "label"))
    options.labels.insert(option_value("label", [&] { return stats::parse_label(label); }));
  options.baseline = vm["baseline"].as<std::string>();
  options.also_against = strings(vm, "also-against");
  if (vm.count("goal")) options.goal = option_value("goal", [&] { return stats::parse_list(text(vm, "goal")); });
  stats::GoalOptions& goal = options.requirements;
  for (const std::string& r : strings(vm, "require"))
    goal.require.push_back(option_value("require", [&] { return stats::parse_requirement(r); }));
  goal.at_least_as = text(vm, "at-least-as");
  if (vm.count("significant")) {
    goal.significant = vm["significant"].as<int>();
    if (goal.significant < 1) throw cli::UsageError("--significant: at least 1 disturbance");
    goal.significant_in = option_value("significant-in", [&] { return stats::parse_list(text(vm, "significant-in")); });
  }
  if (vm.count("pace")) {
    goal.pace = vm["pace"].as<double>();
    if (!(*goal.pace > 0 && *goal.pace <= 1)) throw cli::UsageError("--pace: a share of the baseline's distance, in (0, 1]");
  }
  std::vector<std::string> agreement;
  if (vm.count("agreement")) agreement = option_value("agreement", [&] { return stats::parse_list(text(vm, "agreement")); });
  if (vm.count("agreement") && (agreement.size() != 2 || tsv.empty()))
    throw cli::UsageError("--agreement names two methods, A,B, and writes --tsv FILE");

  stats::Walks walks;
  std::vector<std::string> files = strings(vm, "file");
  if (files.empty()) files = {"-"};
  for (const std::string& file : files) {
    const cli::InputText input = cli::read_input(file);
    try {
      stats::add_walks(stats::Table(input.text, input.name), walks);
    } catch (const stats::TableError& e) {
      throw snns::FileError(e.file(), e.line(), e.message(), e.near());
    }
  }
  // Every text first, so that an error leaves no file written.
  const std::string tsv_text = tsv.empty()         ? ""
                               : agreement.empty() ? stats::survival_tsv(walks, options)
                                                   : stats::agreement_tsv(walks, agreement[0], agreement[1]);
  const std::string md_text = md.empty() ? "" : stats::survival_markdown(walks, options);
  const stats::CountsCaption caption{vm.count("duration") ? vm["duration"].as<double>() : 0,
                                     vm.count("trials") ? vm["trials"].as<int>() : 0, text(vm, "note")};
  const std::string counts_text = counts.empty() ? "" : stats::counts_markdown(walks, options, caption);
  if (!tsv.empty()) cli::write_output(tsv, tsv_text);
  if (!md.empty()) cli::write_output(md, md_text);
  if (!counts.empty()) cli::write_output(counts, counts_text);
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
      ("require", po::value<std::vector<std::string>>()->composing()->value_name("MEASURE:D>=N"),
       "a goal requirement: at least N walks survived (or crossed) in disturbance D (repeatable)")
      ("at-least-as", po::value<std::string>()->value_name("NAME"),
       "a goal requirement: survive (and cross) at least as often as NAME in every disturbance")
      ("significant", po::value<int>()->value_name("N"),
       "a goal requirement: p < 0.05 against the baseline and the --also-against methods in N of --significant-in")
      ("significant-in", po::value<std::string>()->value_name("LIST"), "--significant's disturbances (\"D1,D2\")")
      ("pace", po::value<double>()->value_name("F"),
       "a goal requirement: undisturbed mean distance at least F x the baseline's")
      ("counts-md", po::value<std::string>()->value_name("FILE"),
       "write the counts alone as one Markdown table (robustness.sh's; '-': stdout)")
      ("duration", po::value<double>()->value_name("S"), "--counts-md's caption: the walks' gait seconds")
      ("trials", po::value<int>()->value_name("N"), "--counts-md's caption: the fewest trials per column")
      ("note", po::value<std::string>()->value_name("TEXT"), "--counts-md: a line after the table")
      ("agreement", po::value<std::string>()->value_name("A,B"),
       "--tsv compares methods A and B instead: survival and mean distance of both and the two-sided Fisher "
       "exact test per disturbance")
      ("file", po::value<std::vector<std::string>>()->value_name("FILE"), "merged walk TSVs (pooled; default -)");
  po::positional_options_description positional;
  positional.add("file", -1);
  const cli::ToolInfo info{"survival-table", "survival-table [options] --tsv FILE|--md FILE|--counts-md FILE [FILE|-]...",
                           "Counts the walks of a merged sweep that survived (no fall) and walked, per method "
                           "and disturbance, and compares the methods' survival with a baseline: Wilson score "
                           "intervals and one-sided Fisher exact tests.",
                           kDetails};
  return cli::run_tool(info, argc, argv, options, positional, run);
}

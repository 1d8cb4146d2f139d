// tsv-select: cells of a TSV table found by column name, the rows picked by
// value or by the smallest number, or their mean, SD and t interval; printed
// as TSV or through a printf-like format. Scripts read tables with it
// instead of parsing them.
#include <iostream>
#include <string>
#include <vector>

#include "formats/error.h"
#include "lib/cli/io.h"
#include "lib/cli/tool.h"
#include "lib/stats/survival_table.h"
#include "lib/stats/table.h"
#include "lib/stats/table_format.h"

namespace {

namespace po = cli::po;

const char* const kDetails =
    "The steps, in this order: --where NAME=VALUE keeps the rows whose column\n"
    "NAME is VALUE (repeatable: all must hold); --min NAME keeps the row with\n"
    "the smallest number in NAME (the first of equals; empty cells left out);\n"
    "--stats A,B replaces the rows by one: n, df (n - 1), then for each column\n"
    "A_mean, A_sd (sample SD), A_ci_lo, A_ci_hi (the 95 % Student-t interval of\n"
    "the mean); --columns A,B keeps those columns in that order; then --numbers\n"
    "and --increasing NAME check what is left.\n"
    "Output: TSV with its header (--no-header: without), or each row through\n"
    "--format FMT: %s takes the next cell as text, %d %i %f %e %g (flags, width,\n"
    "precision as printf) as a number, \\t is a tab; a line per row.\n"
    "Bad input is one line \"FILE:LINE: what is wrong (near \"text\")\" and exit 1.\n";

void run(const po::variables_map& vm) {
  const cli::InputText input = cli::read_input(vm["file"].as<std::string>());
  try {
    stats::Table table(input.text, input.name);
    if (vm.count("where"))
      for (const std::string& test : vm["where"].as<std::vector<std::string>>()) {
        const std::size_t equals = test.find('=');
        if (equals == std::string::npos || equals == 0)
          throw cli::UsageError("--where wants NAME=VALUE (near \"" + test + "\")");
        table = stats::where(table, test.substr(0, equals), test.substr(equals + 1));
      }
    if (vm.count("min")) table = stats::smallest(table, vm["min"].as<std::string>());
    if (vm.count("stats")) table = stats::summary(table, stats::parse_list(vm["stats"].as<std::string>()));
    if (vm.count("columns")) table = stats::columns(table, stats::parse_list(vm["columns"].as<std::string>()));
    if (vm.count("numbers")) stats::check_numbers(table);
    if (vm.count("increasing")) stats::check_increasing(table, vm["increasing"].as<std::string>());
    std::string out;
    if (vm.count("format")) {
      out = stats::format_rows(table, vm["format"].as<std::string>());
    } else {
      auto line = [&out](const std::vector<std::string>& cells) {
        for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "\t" : "") + cells[i];
        out += "\n";
      };
      if (!vm.count("no-header")) line(table.header());
      for (std::size_t r = 0; r < table.rows(); ++r) line(table.row(r));
    }
    std::cout << out;
  } catch (const stats::TableError& e) {
    throw snns::FileError(e.file(), e.line(), e.message(), e.near());
  }
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()
      ("where", po::value<std::vector<std::string>>()->composing()->value_name("NAME=VALUE"),
       "keep the rows whose column NAME is VALUE (repeatable)")
      ("min", po::value<std::string>()->value_name("NAME"), "keep the row with the smallest number in NAME")
      ("stats", po::value<std::string>()->value_name("LIST"), "one row: n, df and each column's mean, SD and 95 % t interval")
      ("columns", po::value<std::string>()->value_name("LIST"), "the columns printed, in this order")
      ("format", po::value<std::string>()->value_name("FMT"), "print each row through FMT (printf-like)")
      ("numbers", "refuse a table (of the columns kept) with a cell that is not a number")
      ("increasing", po::value<std::string>()->value_name("NAME"), "refuse a table whose column NAME does not increase")
      ("no-header", "TSV without its header row")
      ("file", po::value<std::string>()->default_value("-")->value_name("FILE"), "the TSV table");
  po::positional_options_description positional;
  positional.add("file", 1);
  const cli::ToolInfo info{"tsv-select", "tsv-select [options] [FILE|-]",
                           "Prints cells of a TSV table (a header row, then rows) found by column name: the rows "
                           "picked by value or by the smallest number, or their mean, SD and t interval.",
                           kDetails};
  return cli::run_tool(info, argc, argv, options, positional, run);
}

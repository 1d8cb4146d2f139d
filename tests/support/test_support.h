#pragma once
// Helpers shared by the test suites: where ../shared is, running a tool,
// reading files, comparing SNNS files except their timestamp line.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace test_support {

// Path below ../shared, or "" when ../shared is absent.
std::string shared_path(const std::string& relative);
bool shared_available();

std::string tool_path(const std::string& tool);
std::string data_path(const std::string& relative);  // tests/data/...
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& content);
std::string temp_dir();  // a fresh folder per call

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs a shell command line, optionally feeding `input` on stdin.
RunResult run(const std::string& command, const std::string& input = {});

// samples/SCRIPT on this build in its reduced form (--reduced), writing into
// out_dir, with SOURCE_DATE_EPOCH=0 and GNU parallel's state beside out_dir.
RunResult run_reduced_sample(const std::string& script, const std::string& out_dir);

// A golden case's settings: DIR/case.txt's key=value lines.
std::map<std::string, std::string> read_case(const std::string& dir);

// A TSV text's lines split at tabs, header first.
std::vector<std::vector<std::string>> tsv_rows(const std::string& text);
// Column `name` (by the header) of every data row.
std::vector<std::string> tsv_column(const std::string& text, const std::string& name);

// Drops every line that starts with "generated at " (SNNS's timestamps).
std::string without_timestamps(const std::string& text);

}  // namespace test_support

// Skips the current test, visibly, when ../shared is not there.
#define REQUIRE_SHARED()                                                       \
  do {                                                                         \
    if (!test_support::shared_available())                                     \
      GTEST_SKIP() << "../shared is absent: interop test skipped";             \
  } while (0)

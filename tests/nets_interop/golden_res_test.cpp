// shared/golden/res: the result files SNNS 4.3 wrote for a variable-size
// pattern set (sub-pattern shifting) and a set with classes, written by
// elman-test and by the library's result_file.
#include <gtest/gtest.h>

#include <string>

#include "formats/result_file.h"
#include "lib/nets/files.h"
#include "lib/nets/order.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::shared_path;
using test_support::tool_path;
using test_support::without_timestamps;

std::string corpus(const std::string& file) { return shared_path("snns-corpus/" + file); }

// elman-test's result file for NET and PAT, with `extra` options.
std::string tool_result(const std::string& net, const std::string& pat, const std::string& extra) {
  const std::string out = test_support::temp_dir() + "/out.res";
  const test_support::RunResult r = run(tool_path("elman-test") + " --net " + corpus(net) + " --patterns " +
                                        corpus(pat) + " --res " + out + " --include-input --include-target " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_file(out);
}

// result_file with its defaults (all patterns) from the net file's state.
std::string library_result(const std::string& net, const std::string& pat) {
  const nets::LoadedNet loaded = nets::load_net(read_file(corpus(net)), net);
  const nets::PatternData patterns = nets::load_patterns(read_file(corpus(pat)), pat);
  nets::check_fits(loaded.net, patterns, pat);
  nets::JeOrderState state = nets::je_order_start(loaded.net);
  nets::ResultOptions options;
  options.include_input = options.include_target = true;
  return snns::write_result_file(nets::result_file(loaded.net, state, patterns, options), "now");
}

TEST(GoldenRes, LettersWithClassesRedistributedIntoChunks) {
  REQUIRE_SHARED();
  const std::string golden = without_timestamps(read_file(shared_path("golden/res/letters__letters_with_classes.res")));
  EXPECT_EQ(without_timestamps(tool_result("letters.net", "letters_with_classes.pat", "")), golden);
  EXPECT_EQ(without_timestamps(library_result("letters.net", "letters_with_classes.pat")), golden);
}

TEST(GoldenRes, WatchSubPatternsShiftedByOne) {
  REQUIRE_SHARED();
  const std::string golden = without_timestamps(read_file(shared_path("golden/res/watch__watch.res")));
  EXPECT_EQ(without_timestamps(library_result("watch.net", "watch.pat")), golden);
  // elman-test's default end is the sub-pattern count; watch.pat has 1 pattern.
  EXPECT_EQ(without_timestamps(tool_result("watch.net", "watch.pat", "--end 1")), golden);
}

}  // namespace

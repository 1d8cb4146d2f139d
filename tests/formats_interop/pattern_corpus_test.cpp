// .pat files against SNNS 4.3's own output (shared/golden, FORMATS.md §5):
// every corpus file resaves as SNNS resaved it, resaving is idempotent, and
// every hand-made variant is accepted (and written) or refused as SNNS did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/error.h"
#include "formats/pattern_file.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kPatternDate = "Tue Jan  2 03:04:05 2024";
const std::string kAbsent = "shared_absent";

// Names of the files in shared/<dir> ending in `suffix`, sorted; a single
// placeholder when shared is absent, so that the test shows up as skipped.
std::vector<std::string> shared_files(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> names;
  const std::string path = test_support::shared_path(dir);
  if (path.empty() || !fs::is_directory(path)) return {kAbsent};
  for (const fs::directory_entry& e : fs::directory_iterator(path)) {
    std::string name = e.path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// The text without its second line, after checking that line 2 is the
// timestamp line.
std::string pattern_without_line2(const std::string& text) {
  size_t first = text.find('\n');
  if (first == std::string::npos) return text;
  size_t second = text.find('\n', first + 1);
  std::string line2 = text.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
  EXPECT_EQ(line2.rfind("generated at ", 0), 0u) << "line 2 is not a timestamp: " << line2;
  return text.substr(0, first + 1) + (second == std::string::npos ? "" : text.substr(second + 1));
}

std::string resave_pattern(const std::string& text, const std::string& name) {
  return snns::write_pattern_file(snns::read_pattern_file(text, name), kPatternDate);
}

class PatternCorpus : public testing::TestWithParam<std::string> {};

TEST_P(PatternCorpus, ResavesLikeSnnsAndIdempotently) {
  REQUIRE_SHARED();
  const std::string path = test_support::shared_path("snns-corpus/" + GetParam());
  const std::string golden = test_support::read_file(test_support::shared_path("golden/resave-pat/" + GetParam()));
  const std::string once = resave_pattern(test_support::read_file(path), path);
  EXPECT_TRUE(pattern_without_line2(once) == pattern_without_line2(golden)) << "differs from SNNS's resave of " << path;
  EXPECT_TRUE(resave_pattern(once, "resaved.pat") == once) << "second resave differs for " << path;
}

INSTANTIATE_TEST_SUITE_P(Corpus, PatternCorpus, testing::ValuesIn(shared_files("snns-corpus", ".pat")),
                         test_name);

TEST(PatternCorpusList, HasAllThirtySevenFiles) {
  REQUIRE_SHARED();
  EXPECT_EQ(shared_files("snns-corpus", ".pat").size(), 37u);
}

class PatternVariant : public testing::TestWithParam<std::string> {};

TEST_P(PatternVariant, BehavesAsSnnsDid) {
  REQUIRE_SHARED();
  const std::string path = test_support::shared_path("golden/variants/pat/" + GetParam());
  const std::string text = test_support::read_file(path);
  const std::string out_path = path + ".out";
  if (fs::exists(out_path)) {
    const std::string expected = test_support::read_file(out_path);
    EXPECT_TRUE(pattern_without_line2(resave_pattern(text, path)) == pattern_without_line2(expected)) << "differs from " << out_path;
    return;
  }
  try {
    snns::read_pattern_file(text, path);
    ADD_FAILURE() << "SNNS refused " << path << " but we accepted it";
  } catch (const snns::FileError& e) {
    const std::string what = e.what();
    const std::string prefix = path + ":" + std::to_string(e.line()) + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_GE(e.line(), 1);
    EXPECT_GT(what.size(), prefix.size()) << "no reason given";
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, PatternVariant,
                         testing::ValuesIn(shared_files("golden/variants/pat", ".pat")), test_name);

}  // namespace

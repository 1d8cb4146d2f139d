// Sub-pattern windows, their numbering and class redistribution, on small
// sets whose values name their position.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/nets/pattern_data.h"

namespace {

using nets::PatternData;
using nets::SubPatternOptions;

PatternData cut(const std::string& text, const SubPatternOptions& options = {}) {
  return PatternData::from_set(snns::read_pattern_file(text, "t.pat"), "t.pat", options);
}

std::vector<float> input_of(const PatternData& d, int i) { return {d.input_of(i), d.input_of(i) + d.inputs}; }
std::vector<float> target_of(const PatternData& d, int i) { return {d.target_of(i), d.target_of(i) + d.outputs}; }

std::string error_of(const std::string& text, const SubPatternOptions& options = {}) {
  try {
    cut(text, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Two input values per position (10·x + c), one output value per position
// (100 + y); pattern 1 has 7 input and 5 output positions, pattern 2 has 4 and 2.
const char* kOneDim =
    "SNNS pattern definition file V4.2\ngenerated at now\n\n"
    "No. of patterns : 2\nNo. of input units : 2\nNo. of output units : 1\n"
    "No. of variable input dimensions : 1\nMaximum input dimensions : [ 7 ]\n"
    "No. of variable output dimensions : 1\nMaximum output dimensions : [ 5 ]\n"
    "[ 7 ] 0 1 10 11 20 21 30 31 40 41 50 51 60 61\n[ 5 ] 100 101 102 103 104\n"
    "[ 4 ] 0 1 10 11 20 21 30 31\n[ 2 ] 100 101\n";

TEST(SubPatterns, OneDimensionStepTwoWithOutputWindowsOfAnotherSize) {
  // setSubPattern(3, 2, 2, 1): input windows at 0, 2, 4 (pattern 2: only 0);
  // output window k is output position k.
  const PatternData d = cut(kOneDim, SubPatternOptions::from_snns({3, 2, 2, 1}));
  EXPECT_EQ(d.inputs, 6);
  EXPECT_EQ(d.outputs, 2);
  EXPECT_EQ(d.count, 4);
  EXPECT_EQ(d.patterns, 2);
  EXPECT_EQ(d.pattern_begin, (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(d.pattern_no, (std::vector<int>{1, 1, 1, 2}));
  EXPECT_EQ(d.sub_no, (std::vector<int>{1, 2, 3, 1}));
  EXPECT_EQ(input_of(d, 0), (std::vector<float>{0, 1, 10, 11, 20, 21}));
  EXPECT_EQ(input_of(d, 1), (std::vector<float>{20, 21, 30, 31, 40, 41}));
  EXPECT_EQ(input_of(d, 2), (std::vector<float>{40, 41, 50, 51, 60, 61}));
  EXPECT_EQ(input_of(d, 3), (std::vector<float>{0, 1, 10, 11, 20, 21}));
  EXPECT_EQ(target_of(d, 0), (std::vector<float>{100, 101}));
  EXPECT_EQ(target_of(d, 1), (std::vector<float>{101, 102}));
  EXPECT_EQ(target_of(d, 2), (std::vector<float>{102, 103}));
  EXPECT_EQ(target_of(d, 3), (std::vector<float>{100, 101}));
}

TEST(SubPatterns, TwoDimensionsLastFastestAndOutputWrapsAround) {
  // Input v(r, c) = 10·r + c on [3 4], windows [2 2] stepped [1 2]: 2 × 2
  // positions. Output 100 + r on [2 1], windows [1 1]: 2 positions, so
  // sub-pattern k takes output position k mod 2 (SNNS's wraparound).
  const char* text =
      "SNNS pattern definition file V4.2\ngenerated at now\n\n"
      "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : 1\n"
      "No. of variable input dimensions : 2\nMaximum input dimensions : [ 3 4 ]\n"
      "No. of variable output dimensions : 2\nMaximum output dimensions : [ 2 1 ]\n"
      "[ 3 4 ] 0 1 2 3 10 11 12 13 20 21 22 23\n[ 2 1 ] 100 101\n";
  const PatternData d = cut(text, SubPatternOptions::from_snns({2, 1, 1, 1, 2, 2, 1, 1}));
  ASSERT_EQ(d.count, 4);
  EXPECT_EQ(d.inputs, 4);
  EXPECT_EQ(d.outputs, 1);
  EXPECT_EQ(input_of(d, 0), (std::vector<float>{0, 1, 10, 11}));
  EXPECT_EQ(input_of(d, 1), (std::vector<float>{2, 3, 12, 13}));
  EXPECT_EQ(input_of(d, 2), (std::vector<float>{10, 11, 20, 21}));
  EXPECT_EQ(input_of(d, 3), (std::vector<float>{12, 13, 22, 23}));
  EXPECT_EQ(d.target, (std::vector<float>{100, 101, 100, 101}));
  EXPECT_EQ(d.sub_no, (std::vector<int>{1, 2, 3, 4}));
}

TEST(SubPatterns, DefaultPairsEachOutputPositionWithAnInputNeighbourhood) {
  // Like watch.pat: input [4 5], output [2 3] gives 3 × 3 input windows and
  // 1 × 1 output windows, shifted by one: 2 · 3 sub-patterns.
  std::string text =
      "SNNS pattern definition file V4.2\ngenerated at now\n\n"
      "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : 1\n"
      "No. of variable input dimensions : 2\nMaximum input dimensions : [ 4 5 ]\n"
      "No. of variable output dimensions : 2\nMaximum output dimensions : [ 2 3 ]\n[ 4 5 ]";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) text += " " + std::to_string(10 * r + c);
  text += "\n[ 2 3 ] 100 101 102 110 111 112\n";
  const PatternData d = cut(text);
  ASSERT_EQ(d.count, 6);
  EXPECT_EQ(d.inputs, 9);
  EXPECT_EQ(d.outputs, 1);
  EXPECT_EQ(input_of(d, 4), (std::vector<float>{11, 12, 13, 21, 22, 23, 31, 32, 33}));
  EXPECT_EQ(d.target, (std::vector<float>{100, 101, 102, 110, 111, 112}));
  // The same as setSubPattern(3, 1, 1, 1, 3, 1, 1, 1).
  const PatternData given = cut(text, SubPatternOptions::from_snns({3, 1, 1, 1, 3, 1, 1, 1}));
  EXPECT_EQ(given.input, d.input);
  EXPECT_EQ(given.target, d.target);
}

TEST(SubPatterns, FixedSizeSetsHaveOneSubPatternPerPattern) {
  const char* text =
      "SNNS pattern definition file V3.2\ngenerated at now\n\n"
      "No. of patterns : 3\nNo. of input units : 2\nNo. of output units : 1\n"
      "0 0 0\n0 1 1\n1 0 1\n";
  const PatternData d = cut(text);
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.patterns, 3);
  EXPECT_EQ(d.pattern_no, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(d.sub_no, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(d.input, (std::vector<float>{0, 0, 0, 1, 1, 0}));
  EXPECT_EQ(d.target, (std::vector<float>{0, 1, 1}));
  EXPECT_FALSE(d.redistribution);
}

TEST(SubPatterns, ImpossibleSchemesAreOneClearError) {
  EXPECT_EQ(error_of(kOneDim, SubPatternOptions::from_snns({5, 1, 1, 1})),
            "t.pat: pattern 2: input window [ 5 ] larger than the pattern [ 4 ]");
  EXPECT_EQ(error_of(kOneDim, SubPatternOptions::from_snns({3, 1, 6, 1})),
            "t.pat: pattern 1: output window [ 6 ] larger than the pattern [ 5 ]");
  EXPECT_EQ(error_of(kOneDim, SubPatternOptions::from_snns({3, 0, 1, 1})),
            "t.pat: sub-pattern sizes and steps must be at least 1 (dimension 1)");
  EXPECT_EQ(error_of(kOneDim, SubPatternOptions::from_snns({3, 1, 1, 1, 3, 1, 1, 1})),
            "t.pat: the sub-pattern scheme has 2 dimensions, the patterns have 1 variable dimensions");
  EXPECT_THROW(SubPatternOptions::from_snns({3, 1, 1}), std::runtime_error);
  const char* input_only =
      "SNNS pattern definition file V4.2\ngenerated at now\n\n"
      "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : 1\n"
      "No. of variable input dimensions : 1\nMaximum input dimensions : [ 3 ]\n[ 3 ] 1 2 3\n0.5\n";
  EXPECT_EQ(error_of(input_only),
            "t.pat: variable-size input without variable-size output needs a sub-pattern scheme");
  EXPECT_EQ(cut(input_only, SubPatternOptions::from_snns({2, 1, 1, 1})).target, (std::vector<float>{0.5f, 0.5f}));
}

// Classes b a b b a; redistribution [ 1 2 ] means a = 1, b = 2 per chunk
// (classes sorted by name).
const char* kClasses =
    "SNNS pattern definition file V4.2\ngenerated at now\n\n"
    "No. of patterns : 5\nNo. of input units : 1\nNo. of output units : 1\n"
    "No. of classes : 2\nClass redistribution : [ 1 2 ]\n"
    "1 0 b\n2 0 a\n3 0 b\n4 0 b\n5 0 a\n";

TEST(PatternClasses, RedistributionMakesTheVirtualSequence) {
  // a's share of a 3-pattern chunk is every third visit, b's every visit:
  // each chunk is b b a, and an epoch needs 2 chunks for b's 3 patterns.
  const PatternData d = cut(kClasses);
  EXPECT_TRUE(d.redistribution);
  EXPECT_EQ(d.global_chunks, 2);
  EXPECT_EQ(d.patterns, 6);
  EXPECT_EQ(d.count, 6);
  EXPECT_EQ(d.pattern_no, (std::vector<int>{1, 3, 2, 4, 1, 5}));
  EXPECT_EQ(d.input, (std::vector<float>{1, 3, 2, 4, 1, 5}));
  EXPECT_EQ(d.first_virtual, (std::vector<int>{0, 2, 1, 3, 5}));
  ASSERT_EQ(d.classes.size(), 2u);
  EXPECT_EQ(d.classes[0].name, "a");
  EXPECT_EQ(d.classes[0].members, (std::vector<int>{1, 4}));
  EXPECT_EQ(d.classes[1].chunk_amount, 2);
}

TEST(PatternClasses, WithoutRedistributionClassesChangeNothing) {
  std::string text = kClasses;
  const std::string line = "Class redistribution : [ 1 2 ]\n";
  text.erase(text.find(line), line.size());
  const PatternData d = cut(text);
  EXPECT_FALSE(d.redistribution);
  EXPECT_EQ(d.patterns, 5);
  EXPECT_EQ(d.pattern_no, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(d.input, (std::vector<float>{1, 2, 3, 4, 5}));
}

TEST(PatternClasses, RemapFunctionsAreRefused) {
  const char* text =
      "SNNS pattern definition file V4.2\ngenerated at now\n\n"
      "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : 1\n"
      "Remap function : Binary\n1 0.7\n";
  EXPECT_EQ(error_of(text), "t.pat: remap function Binary is not supported");
}

}  // namespace

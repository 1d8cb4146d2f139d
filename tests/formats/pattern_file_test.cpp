// The .pat rules of shared/snns/FORMATS.md §1, one by one, on small files
// written here.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "formats/error.h"
#include "formats/pattern_file.h"

namespace {

const std::string kPatternDate = "Tue Jan  2 03:04:05 2024";

snns::PatternSet read_patterns(const std::string& text) { return snns::read_pattern_file(text, "t.pat"); }

std::string resave_patterns(const std::string& text) { return snns::write_pattern_file(read_patterns(text), kPatternDate); }

// A header up to the input units line; `rest` follows.
std::string file(const std::string& rest, int patterns = 1, int inputs = 2) {
  return "SNNS pattern definition file V3.2\ngenerated at now\n\nNo. of patterns : " +
         std::to_string(patterns) + "\nNo. of input units : " + std::to_string(inputs) + "\n" +
         rest;
}

// Expects the reader to refuse `text` with "t.pat:<line>: <message>...".
void expect_error(const std::string& text, int line, const std::string& message) {
  try {
    read_patterns(text);
    ADD_FAILURE() << "accepted, expected: " << message;
  } catch (const snns::FileError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.message().rfind(message, 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("t.pat:" + std::to_string(line) + ": " + message, 0), 0u)
        << e.what();
  }
}

// What SNNS writes before the first pattern for a plain set.
std::string written_header(int patterns, int inputs, int outputs) {
  std::string h = "SNNS pattern definition file V4.2\ngenerated at " + kPatternDate +
                  "\n\n\nNo. of patterns : " + std::to_string(patterns) +
                  "\nNo. of input units : " + std::to_string(inputs) + "\n";
  if (outputs != 0) h += "No. of output units : " + std::to_string(outputs) + "\n";
  return h;
}

TEST(PatternFile, WritesTheClassExampleOfSection1_1) {
  const std::string in =
      "SNNS pattern definition file V4.2\ngenerated at now\n\nNo. of patterns : 3\n"
      "No. of input units : 2\nNo. of output units : 1\nNo. of classes : 2\n"
      "Class redistribution : [ 3 -1 ]\n0 0 0 b\n0 1 1 a\n1 0 1 b\n";
  const std::string expected =
      written_header(3, 2, 1) +
      "No. of classes : 2\nClass redistribution : [ 3 1 ]\n\n"
      "# Input pattern 1:\n0 0 \n# Output pattern 1:\n0 \n# Class:\nb\n"
      "# Input pattern 2:\n0 1 \n# Output pattern 2:\n1 \n# Class:\na\n"
      "# Input pattern 3:\n1 0 \n# Output pattern 3:\n1 \n# Class:\nb\n";
  EXPECT_EQ(resave_patterns(in), expected);
}

TEST(PatternFile, WritesTheVariableDimensionExampleOfSection1_6) {
  const std::string in =
      "SNNS pattern definition file V4.2\ngenerated at now\nNo. of patterns : 2\n"
      "No. of input units : 1\nNo. of output units : 1\n"
      "No. of variable input dimensions : 2\nMaximum input dimensions : [ 3 4 ]\n"
      "No. of variable output dimensions : 1\nMaximum output dimensions : [ 4 ]\n"
      "[ 2 3 ] 1 2 3 4 5 6 [ 2 ] 8 9\n[ 1 1 ] 7 [ 3 ] 1 2 3\n";
  const std::string expected =
      written_header(2, 1, 1) +
      "No. of variable input dimensions : 2\nMaximum input dimensions : [ 2 3 ]\n"
      "No. of variable output dimensions : 1\nMaximum output dimensions : [ 3 ]\n\n"
      "# Input pattern 1:\n[ 2 3 ]\n1 2 3 4 5 6 \n# Output pattern 1:\n[ 2 ]\n8 9 \n"
      "# Input pattern 2:\n[ 1 1 ]\n7 \n# Output pattern 2:\n[ 3 ]\n1 2 3 \n";
  EXPECT_EQ(resave_patterns(in), expected);
  snns::PatternSet set = read_patterns(in);
  EXPECT_EQ(set.max_input_dims, (std::vector<int>{3, 4}));  // declared, as read
  EXPECT_EQ(set.patterns[0].input_dims, (std::vector<int>{2, 3}));
  EXPECT_EQ(set.patterns[1].output.size(), 3u);
}

TEST(PatternFile, PrintsFloat32ValuesWithPercentG) {
  const std::string out = resave_patterns(file("0.3333335 123456789 1.0 0.00000 -0.00000 1e3\n", 1, 6));
  EXPECT_EQ(out, written_header(1, 6, 0) + "\n# Input pattern 1:\n0.333333 1.23457e+08 1 0 -0 1000 \n");
}

TEST(PatternFile, ReadsEveryNumberFormOfTheScanner) {
  snns::PatternSet set = read_patterns(file("1e3 1E-2 .5 5. +1 -0 -.5 +2.5e+2\n", 1, 8));
  EXPECT_EQ(set.patterns[0].input,
            (std::vector<float>{1000.0f, 0.01f, 0.5f, 5.0f, 1.0f, -0.0f, -0.5f, 250.0f}));
  EXPECT_TRUE(std::signbit(set.patterns[0].input[5]));
}

TEST(PatternFile, WrapsValueLinesAfterEveryTenthValue) {
  std::string values;
  for (int i = 1; i <= 35; ++i) values += std::to_string(i) + " ";
  const std::string out = resave_patterns(file(values + "\n", 1, 35));
  EXPECT_EQ(out, written_header(1, 35, 0) +
                     "\n# Input pattern 1:\n1 2 3 4 5 6 7 8 9 10 \n11 12 13 14 15 16 17 18 19 20 \n"
                     "21 22 23 24 25 26 27 28 29 30 \n31 32 33 34 35 \n");
  // Exactly ten values: one line break, not two.
  EXPECT_EQ(resave_patterns(file("1 2 3 4 5 6 7 8 9 10\n", 1, 10)),
            written_header(1, 10, 0) + "\n# Input pattern 1:\n1 2 3 4 5 6 7 8 9 10 \n");
}

TEST(PatternFile, SortsClassNamesByByteOrder) {
  snns::PatternSet set = read_patterns(
      "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 5\n"
      "No. of input units : 1\nNo. of classes : 5\n"
      "Class redistribution : [ 1 2 3 4 5 ]\n1 b 2 a 3 B 4 10 5 2\n");
  EXPECT_EQ(set.class_names(), (std::vector<std::string>{"10", "2", "B", "a", "b"}));
  // Redistribution entries belong to the sorted classes, in file order.
  EXPECT_EQ(set.class_redistribution, (std::vector<int>{1, 2, 3, 4, 5}));
  // The patterns keep their own order and spelling.
  EXPECT_EQ(set.patterns[0].class_name, "b");
  EXPECT_EQ(set.patterns[3].class_name, "10");
}

TEST(PatternFile, MakesRedistributionAbsoluteAndTruncated) {
  const std::string out = resave_patterns(
      "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 2\n"
      "No. of input units : 1\nNo. of classes : 2\nClass redistribution : [ 3.7 -2.2 ]\n"
      "1 x 2 y\n");
  EXPECT_NE(out.find("No. of classes : 2\nClass redistribution : [ 3 2 ]\n\n"), std::string::npos)
      << out;
}

TEST(PatternFile, KeepsTheSpellingOfNumericClassNames) {
  const std::string out = resave_patterns(
      "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 2\n"
      "No. of input units : 1\nNo. of classes : 2\n1 -0.50 2 1e3\n");
  EXPECT_EQ(out, written_header(2, 1, 0) +
                     "No. of classes : 2\n\n# Input pattern 1:\n1 \n# Class:\n-0.50\n"
                     "# Input pattern 2:\n2 \n# Class:\n1e3\n");
}

TEST(PatternFile, ReadsClassesWithoutOutputsAfterTheInputPart) {
  snns::PatternSet set = read_patterns(
      "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 2\n"
      "No. of input units : 2\nNo. of output units : 0\nNo. of classes : 1\n1 2 c 3 4 c\n");
  EXPECT_EQ(set.output_units, 0);
  EXPECT_EQ(set.patterns[1].input, (std::vector<float>{3, 4}));
  EXPECT_EQ(set.patterns[1].class_name, "c");
}

TEST(PatternFile, RefusesCrLfAfterATokenButNotAfterABlank) {
  // CR right after a token makes one longer error token.
  expect_error("SNNS pattern definition file V3.2\r\ngenerated at x\r\n", 1, "syntax error");
  expect_error(file("No. of output units : 1\n0 1\r\n1\n"), 7, "to little values in pattern");
  // CR after a blank, or on an empty line, is a line break.
  snns::PatternSet set = read_patterns(
      "SNNS pattern definition file V3.2 \r\ngenerated at x\r\n\r\nNo. of patterns : 1 \r\n"
      "No. of input units : 2 \r\n0 1 \r\n");
  EXPECT_EQ(set.patterns[0].input, (std::vector<float>{0, 1}));
  // A comment with a space ends before the CR; one without swallows it.
  EXPECT_NO_THROW(read_patterns(file("# a comment\r\n0 1\n")));
  expect_error(file("#----\r\n0 1\n"), 6, "syntax error");
}

TEST(PatternFile, AcceptsCommentsWhereverATokenMayStart) {
  snns::PatternSet set = read_patterns(
      "# before the header\nSNNS pattern definition file V3.2 # c\ngenerated at x\n"
      "No. of patterns : # between keyword and number\n 1\nNo. of input units : 2\n"
      "0 # mid\n 1 #end");
  EXPECT_EQ(set.patterns[0].input, (std::vector<float>{0, 1}));
  // A '#' glued to a number is not a comment.
  expect_error(file("0 1#attached\n"), 6, "to little values in pattern");
}

TEST(PatternFile, ToleratesOnlyBlanksBeforeTheKeywordColon) {
  EXPECT_EQ(read_patterns("SNNS pattern definition file V3.2\ngenerated at x\nNo. of patterns:1\n"
                 "No. of input units\t:2\nNo. of output units   :1\n0 1 1\n")
                .output_units,
            1);
  for (const std::string bad :
       {"No.  of patterns : 1\n", "no. of patterns : 1\n", "No. of Patterns : 1\n",
        "No. of patterns 1\n"}) {
    expect_error("SNNS pattern definition file V3.2\ngenerated at x\n" + bad +
                     "No. of input units : 1\n1\n",
                 3, "syntax error");
  }
  expect_error("SNNS  pattern definition file V3.2\ngenerated at x\n", 1, "syntax error");
}

TEST(PatternFile, RequiresTheHeaderItemsInOrder) {
  expect_error(
      "SNNS pattern definition file V3.2\ngenerated at x\nNo. of patterns : 1\n"
      "No. of output units : 1\nNo. of input units : 2\n0 1 1\n",
      4, "syntax error");
  expect_error("SNNS pattern definition file V3.2\nNo. of patterns : 1\n", 2, "syntax error");
  // "generated at" may share the version's line.
  EXPECT_NO_THROW(read_patterns("SNNS pattern definition file V3.2 generated at whenever\n"
                       "No. of patterns : 1\nNo. of input units : 1\n5\n"));
}

TEST(PatternFile, AcceptsVersionsUpTo4_2) {
  for (const std::string v : {"V1.0", "v2.0", "V3.0", "V3.2", "V4.0", "V4.2", "V3.2-beta test"}) {
    std::string text = file("0 1\n");
    text.replace(text.find("V3.2"), 4, v);
    EXPECT_NO_THROW(read_patterns(text)) << v;
  }
  for (const std::string v : {"V4.3", "V5.0", "V10.1"}) {
    std::string text = file("0 1\n");
    text.replace(text.find("V3.2"), 4, v);
    expect_error(text, 1, "version of pattern file not supported");
  }
  std::string no_v = file("0 1\n");
  no_v.replace(no_v.find("V3.2"), 4, "3.2");
  expect_error(no_v, 1, "syntax error");
}

TEST(PatternFile, LetsAVersionSuffixSwallowTheRestOfTheLine) {
  expect_error("SNNS pattern definition file V3.2-foo generated at x\nNo. of patterns : 1\n", 2,
               "syntax error");
  EXPECT_NO_THROW(read_patterns("SNNS pattern definition file V3.2-foo\ngenerated at x\n"
                       "No. of patterns : 1\nNo. of input units : 1\n1\n"));
}

TEST(PatternFile, SeparatesTokensByBlanksTabsAndLineBreaks) {
  EXPECT_EQ(read_patterns(file("1\t2\n")).patterns[0].input, (std::vector<float>{1, 2}));
  EXPECT_EQ(read_patterns(file("1\n\n\n2")).patterns[0].input, (std::vector<float>{1, 2}));
  // An empty dimension list is allowed before a fixed-size part.
  EXPECT_EQ(read_patterns(file("[ ] 1 2\n")).patterns[0].input, (std::vector<float>{1, 2}));
}

TEST(PatternFile, TruncatesHeaderNumbers) {
  snns::PatternSet set = read_patterns(
      "SNNS pattern definition file V3.2\ngenerated at x\nNo. of patterns : 2.9\n"
      "No. of input units : 1.99\n1 2\n");
  EXPECT_EQ(set.patterns.size(), 2u);
  EXPECT_EQ(set.input_units, 1);
}

TEST(PatternFile, DropsAnExplicitZeroOutputLine) {
  EXPECT_EQ(resave_patterns(file("No. of output units : 0\n0 1\n")),
            written_header(1, 2, 0) + "\n# Input pattern 1:\n0 1 \n");
}

TEST(PatternFile, TreatsBracketsAsTokensOnlyWhenSeparated) {
  const std::string head = "No. of output units : 1\nNo. of variable input dimensions : 1\n";
  EXPECT_NO_THROW(read_patterns(file(head + "Maximum input dimensions : [ 15 ]\n[ 1 ] 1 2 3\n")));
  expect_error(file(head + "Maximum input dimensions : [15 ]\n"), 8, "syntax error");
  expect_error(file(head + "Maximum input dimensions : [ 15]\n"), 8, "syntax error");
}

TEST(PatternFile, StopsAtCtrlZ) {
  EXPECT_EQ(read_patterns(file("0 1\n\x1a garbage [ ]\n")).patterns.size(), 1u);
}

TEST(PatternFile, StoresAndWritesTheRemapFunction) {
  const std::string text =
      "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 1\n"
      "No. of input units : 1\nNo. of output units : 2\nRemap function : Threshold\n"
      "Remap parameters : [ 0.5 0.5 0 1 ]\n1 0.2 0.7\n";
  snns::PatternSet set = read_patterns(text);
  EXPECT_EQ(set.remap_function, "Threshold");
  EXPECT_EQ(set.remap_parameters, (std::vector<float>{0.5f, 0.5f, 0.0f, 1.0f}));
  EXPECT_EQ(set.patterns[0].output, (std::vector<float>{0.2f, 0.7f}));  // stored raw
  EXPECT_EQ(snns::write_pattern_file(set, kPatternDate),
            written_header(1, 1, 2) +
                "Remap function : Threshold\nRemap parameters : [ 0.5 0.5 0 1 ]\n\n"
                "# Input pattern 1:\n1 \n# Output pattern 1:\n0.2 0.7 \n");
  for (const std::string ok : {"None", "Binary", "Inverse", "Norm"}) {
    EXPECT_NO_THROW(read_patterns(file("No. of output units : 1\nRemap function : " + ok + "\n1 2 3\n")));
  }
  for (const std::string two : {"Clip", "LinearScale"}) {
    EXPECT_NO_THROW(read_patterns(file("No. of output units : 1\nRemap function : " + two +
                              "\nRemap parameters : [ 0 1 ]\n1 2 3\n")));
  }
}

TEST(PatternFile, ReportsEachHeaderErrorWithSnnsWording) {
  const std::string v = "SNNS pattern definition file V4.2\ngenerated at x\n";
  expect_error(v + "No. of patterns : 0\n", 3, "illegal number of pattern");
  expect_error(v + "No. of patterns : 1\nNo. of input units : -1\n", 4,
               "illegal number of input units");
  expect_error(v + "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : -2\n", 5,
               "illegal number of output units");
  const std::string io = v + "No. of patterns : 1\nNo. of input units : 1\nNo. of output units : 1\n";
  expect_error(io + "No. of variable input dimensions : 3\nMaximum input dimensions : [ 2 2 ]\n",
               7, "illegal variable input dimensions");
  expect_error(io + "No. of variable input dimensions : 3\nMaximum input dimensions : [ 2 2 2 ]\n",
               7, "to many entries in dimension list");
  expect_error(io + "No. of variable input dimensions : 2\nMaximum input dimensions : [ 2 ]\n", 7,
               "illegal number of entries in dimension list");
  expect_error(io + "No. of variable input dimensions : 1\nMaximum input dimensions : [ 0 ]\n", 7,
               "illegal size of dimension");
  expect_error(io + "No. of variable input dimensions : 0\nMaximum input dimensions : [ ]\n"
                    "No. of variable output dimensions : 1\nMaximum output dimensions :\n[ 2 ]\n"
                    "[ ] 1 [ 3 ] 1 2 3\n",
               11, "variable dimension overflow");
  expect_error(v + "No. of patterns : 1\nNo. of input units : 1\n"
                   "No. of variable output dimensions : 1\nMaximum output dimensions : [ 2 ]\n",
               6, "illegal variable output dimensions");
  expect_error(io + "No. of classes : 2\nClass redistribution : [ 3 ]\n", 7,
               "contradictory definition of class redistribution and number of classes");
  expect_error(io + "Remap function : Clip\nRemap parameters : [ 1 2 3 4 5 6 ]\n", 7,
               "to many parameters for remap function");
  expect_error(io + "Remap function : Bogus\n1 1\n", 6, "Invalid pattern remap function");
  expect_error(io + "Remap function : Clip\n1 1\n", 6, "Invalid parameters");
  expect_error(io + "Remap function : Clip\nRemap parameters : [ 1 ]\n1 1\n", 6,
               "Invalid parameters");
}

TEST(PatternFile, ReportsEachBodyErrorWithSnnsWording) {
  const std::string io = "No. of output units : 1\n";
  expect_error(file(io + "0\n\n"), 8, "to little values in pattern");  // EOF mid-part
  expect_error(file(io + "0 1\n\n"), 8, "unexpected end of file");  // output part missing
  expect_error(file(io + "0 x 1\n"), 7, "to little values in pattern");
  expect_error(file(io + "0 1 1 2\n"), 7, "to many patterns");
  expect_error(file(io + "0 1 1\n# trailing comment\n0\n"), 9, "to many patterns");
  expect_error(file(io + "0 1 1 0 1\n", 2), 7, "unexpected end of file");
  expect_error(file("1 2\n", 1, 0), 6, "to many values in pattern");
  expect_error(file(io + "x 1 1\n"), 7, "syntax error");
  expect_error(file(io + "1a 1 1\n"), 7, "syntax error");
  expect_error(file(io + "nan 1 1\n"), 7, "syntax error");
  expect_error(file(io), 6, "syntax error");  // header only
  expect_error(file(io + "[ 2 ] 0 1 1\n"), 7, "illegal number of entries in dimension list");
  // Classes: missing name, name without header, wrong count, version-like name.
  const std::string cl = "No. of classes : 2\n";
  expect_error(file(io + cl + "0 1 1 a\n0 1 1\n", 2), 9, "syntax error");
  expect_error(file(io + "0 1 1 a\n", 2), 7, "syntax error");
  expect_error(file(io + cl + "0 1 1 a\n0 1 1 a\n", 2), 9,
               "real number of classes does not match pattern file header");
  expect_error(file(io + cl + "0 1 1 V1.0\n0 1 1 b\n", 2), 8, "syntax error");
}

TEST(PatternFile, PutsFileAndLineFirstInTheMessage) {
  try {
    snns::read_pattern_file(file("0 1\n3\n"), "dir/x.pat");
    FAIL();
  } catch (const snns::FileError& e) {
    EXPECT_STREQ(e.what(), "dir/x.pat:7: to many patterns (near \"3\")");
  }
}

TEST(PatternFile, RefusesCompressedFileNames) {
  for (const std::string name : {"x.pat.gz", "x.pat.Z"}) {
    try {
      snns::read_pattern_file(file("0 1\n"), name);
      FAIL() << name;
    } catch (const snns::FileError& e) {
      EXPECT_NE(std::string(e.what()).find("compressed"), std::string::npos) << e.what();
    }
  }
}

TEST(PatternFile, RefusesNulBytesInNames) {
  // SNNS would cut "V1.0<NUL>x" to "V1.0" and write a file it cannot read.
  std::string text = "SNNS pattern definition file V4.2\ngenerated at x\nNo. of patterns : 2\n"
                     "No. of input units : 1\nNo. of classes : 2\n1 V1.0";
  text += '\0';
  text += "x 2 b\n";
  expect_error(text, 6, "name contains a NUL byte");
  // Elsewhere (in a comment) a NUL byte is harmless.
  std::string comment = file("# a");
  comment += '\0';
  comment += "b\n0 1\n";
  EXPECT_NO_THROW(read_patterns(comment));
}

TEST(PatternFile, WritesValuesBeyondFloatRangeAsInf) {
  EXPECT_EQ(resave_patterns(file("1e39 -1e39\n")), written_header(1, 2, 0) + "\n# Input pattern 1:\ninf -inf \n");
}

TEST(PatternFile, RecomputesMaximumDimensionsFromTheData) {
  const std::string out = resave_patterns(file(
      "No. of variable input dimensions : 1\nMaximum input dimensions : [ 20 ]\n[ 3 ] 1 2 3 4 5 6\n"
      "[ 1 ] 7 8\n",
      2));
  EXPECT_NE(out.find("Maximum input dimensions : [ 3 ]\n"), std::string::npos) << out;
}

TEST(PatternFile, RefusesToWriteAnEmptySet) {
  EXPECT_THROW(snns::write_pattern_file(snns::PatternSet{}, kPatternDate), std::invalid_argument);
}

TEST(PatternFile, WritingIsIdempotent) {
  const std::string once = resave_patterns(file("0.1 0.3333335 1e-45 3.4e38\n", 1, 4));
  EXPECT_EQ(resave_patterns(once), once);
}

TEST(PatternFile, ConcatenationKeepsEverySetsPatternsInOrder) {
  const snns::PatternSet a = read_patterns(file("1 2\n3 4\n", 2)), b = read_patterns(file("5 6\n", 1));
  const snns::PatternSet ab = snns::concatenate({a, b}, {"a.pat", "b.pat"});
  EXPECT_EQ(ab.input_units, 2);
  ASSERT_EQ(ab.patterns.size(), 3u);
  EXPECT_EQ(ab.patterns[0].input, a.patterns[0].input);
  EXPECT_EQ(ab.patterns[1].input, a.patterns[1].input);
  EXPECT_EQ(ab.patterns[2].input, b.patterns[0].input);
  try {
    snns::concatenate({a, read_patterns(file("1 2 3\n", 1, 3))}, {"a.pat", "c.pat"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "c.pat: 3 inputs and 0 outputs, but a.pat has 2 and 0");
  }
  EXPECT_THROW(snns::concatenate({a}, {}), std::invalid_argument);
}

}  // namespace

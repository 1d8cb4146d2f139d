// Number formatting and parsing of shared/snns/FORMATS.md §0.1 and §3.3.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "formats/number_text.h"

namespace {

TEST(NumberText, PatternNumbersRoundThroughFloat32) {
  // The float of 0.3333335 prints 0.333333; the double would print 0.333334.
  EXPECT_EQ(snns::g_text(snns::pattern_number("0.3333335")), "0.333333");
  EXPECT_EQ(snns::printf_text("%g", 0.3333335), "0.333334");
  EXPECT_EQ(snns::g_text(snns::pattern_number("123456789")), "1.23457e+08");
  EXPECT_EQ(snns::g_text(snns::pattern_number("16777217")), "1.67772e+07");
  EXPECT_EQ(snns::pattern_number("16777217"), 16777216.0f);
}

TEST(NumberText, PatternNumbersAcceptTheScannerForms) {
  EXPECT_EQ(snns::pattern_number("+2.5e+2"), 250.0f);
  EXPECT_EQ(snns::pattern_number("-.5"), -0.5f);
  EXPECT_EQ(snns::pattern_number("5."), 5.0f);
  EXPECT_EQ(snns::pattern_number("1E-2"), 0.01f);
  EXPECT_TRUE(std::signbit(snns::pattern_number("-0")));
  EXPECT_TRUE(std::isinf(snns::pattern_number("1e39")));
  // Long tokens take the slow path and give the same value.
  EXPECT_EQ(snns::pattern_number("0." + std::string(80, '0') + "1e81"), 1.0f);
}

TEST(NumberText, GTextPrintsTheFloat) {
  EXPECT_EQ(snns::g_text(1.0f), "1");
  EXPECT_EQ(snns::g_text(-0.0f), "-0");
  EXPECT_EQ(snns::g_text(1000.0f), "1000");
  EXPECT_EQ(snns::g_text(std::numeric_limits<float>::infinity()), "inf");
}

TEST(NumberText, FixedTextRoundsTheFloat) {
  // Weight text 2.000005: the float is 2.0000050068, SNNS writes 2.00001.
  EXPECT_EQ(snns::fixed_text(2.000005f), " 2.00001");
  EXPECT_EQ(snns::printf_text("%8.5f", 2.000005), " 2.00000");
}

TEST(NumberText, ResultTextFollowsTheTableOfSection3_3) {
  EXPECT_EQ(snns::result_text(0.0f), "0");
  EXPECT_EQ(snns::result_text(1.0f), "1");
  EXPECT_EQ(snns::result_text(0.5f), "0.5");
  EXPECT_EQ(snns::result_text(0.0400017f), "0.04");
  EXPECT_EQ(snns::result_text(-0.15714286f), "-0.15714");
  EXPECT_EQ(snns::result_text(-0.000001f), "-0");
  EXPECT_EQ(snns::result_text(12.34f), "12.34");
  EXPECT_EQ(snns::result_text(100000.0f), "100000");
  EXPECT_EQ(snns::result_text(0.11254f), "0.11254");
}

}  // namespace

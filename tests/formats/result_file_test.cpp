// The .res layout of shared/snns/FORMATS.md §3.
#include <gtest/gtest.h>

#include <string>

#include "formats/result_file.h"

namespace {

const std::string kResultDate = "Tue Jan  2 03:04:05 2024";

TEST(ResultFile, WritesTheXorExampleOfSection3_1) {
  snns::ResultFile r;
  r.input_units = 2;
  r.output_units = 1;
  r.start_pattern = 1;
  r.end_pattern = 4;
  r.include_input = true;
  r.include_target = true;
  r.blocks = {{1, 1, {0, 0}, {0}, {0.11254f}},
              {2, 1, {0, 1}, {1}, {0.88014f}},
              {3, 1, {1, 0}, {1}, {0.91424f}},
              {4, 1, {1, 1}, {0}, {0.10377f}}};
  EXPECT_EQ(snns::write_result_file(r, kResultDate),
            "SNNS result file V1.4-3D\n"
            "generated at Tue Jan  2 03:04:05 2024\n\n"
            "No. of patterns     : 4\n"
            "No. of input units  : 2\n"
            "No. of output units : 1\n"
            "startpattern        : 1\n"
            "endpattern          : 4\n"
            "input patterns included\n"
            "teaching output included\n"
            "#1.1\n0 0\n0\n0.11254 \n"
            "#2.1\n0 1\n1\n0.88014 \n"
            "#3.1\n1 0\n1\n0.91424 \n"
            "#4.1\n1 1\n0\n0.10377 \n");
}

std::vector<float> counting(int n) {
  std::vector<float> v;
  for (int i = 1; i <= n; ++i) v.push_back(static_cast<float>(i));
  return v;
}

std::string body_of(const snns::ResultFile& r) {
  std::string text = snns::write_result_file(r, kResultDate);
  return text.substr(text.find("#"));
}

TEST(ResultFile, BreaksInputLinesAfterTenValuesWithoutTrailingSpace) {
  snns::ResultFile r;
  r.include_input = true;
  r.blocks = {{1, 1, counting(12), {}, {}}};
  EXPECT_EQ(body_of(r), "#1.1\n1 2 3 4 5 6 7 8 9 10\n11 12\n\n");
  r.blocks = {{1, 1, counting(10), {}, {}}};
  EXPECT_EQ(body_of(r), "#1.1\n1 2 3 4 5 6 7 8 9 10\n\n");
}

TEST(ResultFile, BreaksTeachingLinesLikeInputLines) {
  snns::ResultFile r;
  r.include_target = true;
  r.blocks = {{2, 3, {}, counting(11), {0.5f}}};
  EXPECT_EQ(body_of(r), "#2.3\n1 2 3 4 5 6 7 8 9 10\n11\n0.5 \n");
}

TEST(ResultFile, EndsNetworkOutputLinesWithASpace) {
  snns::ResultFile r;
  r.blocks = {{1, 1, {}, {}, counting(12)}};
  EXPECT_EQ(body_of(r), "#1.1\n1 2 3 4 5 6 7 8 9 10\n11 12 \n");
}

TEST(ResultFile, AddsAnEmptyLineWhenOutputsAreAMultipleOfTen) {
  snns::ResultFile r;
  r.blocks = {{1, 1, {}, {}, counting(10)}, {2, 1, {}, {}, counting(20)}};
  EXPECT_EQ(body_of(r),
            "#1.1\n1 2 3 4 5 6 7 8 9 10\n\n"
            "#2.1\n1 2 3 4 5 6 7 8 9 10\n11 12 13 14 15 16 17 18 19 20\n\n");
}

TEST(ResultFile, PrintsValuesWithFiveDecimalsStripped) {
  snns::ResultFile r;
  r.include_input = true;
  r.blocks = {{1, 1, {-0.15714286f, 0.0400017f, -0.000001f, 12.34f}, {}, {0.5f}}};
  EXPECT_EQ(body_of(r), "#1.1\n-0.15714 0.04 -0 12.34\n0.5 \n");
}

TEST(ResultFile, OmitsTheInclusionLinesWhenNotIncluded) {
  snns::ResultFile r;
  r.input_units = 35;
  r.output_units = 26;
  r.start_pattern = 2;
  r.end_pattern = 3;
  r.blocks = {{2, 1, {}, {}, {1}}, {3, 1, {}, {}, {0}}};
  EXPECT_EQ(snns::write_result_file(r, kResultDate),
            "SNNS result file V1.4-3D\ngenerated at Tue Jan  2 03:04:05 2024\n\n"
            "No. of patterns     : 2\nNo. of input units  : 35\nNo. of output units : 26\n"
            "startpattern        : 2\nendpattern          : 3\n#2.1\n1 \n#3.1\n0 \n");
}

TEST(ResultFile, CanAnnounceBlocksItDoesNotContain) {
  // SNNS writes the header, then fails when teaching output is missing.
  snns::ResultFile r;
  r.start_pattern = 1;
  r.end_pattern = 4;
  r.include_target = true;
  r.header_block_count = 4;
  const std::string text = snns::write_result_file(r, kResultDate);
  EXPECT_NE(text.find("No. of patterns     : 4\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 25), "teaching output included\n");
}

}  // namespace

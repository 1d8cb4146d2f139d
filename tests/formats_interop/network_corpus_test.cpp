// The .net reader and writer against SNNS 4.3's own output (../shared):
// corpus resaves, double round trips and the hand-made variants.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "formats/error.h"
#include "formats/network_file.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::shared_path;

const char* kDate = "Thu Jan  1 00:00:00 1970";

// Everything but line 2, after checking that line 2 is a timestamp line.
std::string without_line2(const std::string& text) {
  size_t a = text.find('\n');
  size_t b = text.find('\n', a + 1);
  EXPECT_EQ(text.compare(a + 1, 13, "generated at "), 0) << text.substr(0, 80);
  return text.substr(0, a + 1) + text.substr(b + 1);
}

std::string resave(const std::string& path) {
  return snns::write_network_file(snns::read_network_file(read_file(path), path), kDate);
}

std::vector<std::string> names(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  std::string path = shared_path(dir);
  if (path.empty() || !fs::is_directory(path)) return {"none"};
  for (const auto& e : fs::directory_iterator(path))
    if (e.path().extension() == ext) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class CorpusNet : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusNet, ResavesLikeSnnsAndRoundTripsTwice) {
  REQUIRE_SHARED();
  const std::string name = GetParam();
  const std::string corpus = shared_path("snns-corpus/" + name);
  if (name == "nettalk_thr.net") {
    try {
      snns::read_network_file(read_file(corpus), corpus);
      FAIL() << "SNNS 4.3 refuses nettalk_thr.net";
    } catch (const snns::FileError& e) {
      EXPECT_EQ(e.line(), 13);
      EXPECT_EQ(e.message().rfind("Invalid learning function: Backprop_threaded", 0), 0u) << e.what();
    }
    return;
  }
  const std::string golden = shared_path("golden/resave/" + name);
  EXPECT_EQ(without_line2(resave(corpus)), without_line2(read_file(golden)));
  EXPECT_EQ(without_line2(resave(golden)), without_line2(read_file(corpus)));
}

INSTANTIATE_TEST_SUITE_P(Nets, CorpusNet, ::testing::ValuesIn(names("snns-corpus", ".net")),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

class VariantNet : public ::testing::TestWithParam<std::string> {};

TEST_P(VariantNet, BehavesAsSnnsDid) {
  REQUIRE_SHARED();
  const std::string path = shared_path("golden/variants/net/" + GetParam());
  const std::string out = path + ".out";
  if (fs::exists(out)) {
    std::string expected = without_line2(read_file(out));
    if (GetParam() == "longname_250.net") {
      // SNNS's save failed on the 250-character row limit and left the file
      // truncated; we refuse to write, but stop at the same point.
      snns::NetworkFile net = snns::read_network_file(read_file(path), path);
      try {
        snns::write_network_file(net, kDate);
        FAIL() << "saved a net SNNS cannot save";
      } catch (const snns::NetworkSaveError& e) {
        EXPECT_EQ(without_line2(e.partial_text()), expected);
      }
      return;
    }
    EXPECT_EQ(without_line2(resave(path)), expected);
    return;
  }
  try {
    snns::read_network_file(read_file(path), path);
    FAIL() << "SNNS refused " << GetParam();
  } catch (const snns::FileError& e) {
    std::string what = e.what();
    std::string prefix = path + ":" + std::to_string(e.line()) + ": ";
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, VariantNet, ::testing::ValuesIn(names("golden/variants/net", ".net")),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

}  // namespace

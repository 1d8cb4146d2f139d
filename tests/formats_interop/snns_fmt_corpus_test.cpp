// snns-fmt on corpus files: prints what SNNS 4.3 wrote (../shared/golden).
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::shared_path;
using test_support::without_timestamps;

std::string fmt() { return test_support::tool_path("snns-fmt"); }

TEST(SnnsFmtCorpus, NetsResaveLikeSnns) {
  REQUIRE_SHARED();
  for (const char* name : {"xor.net", "eight_elman.net", "art1_letters.net", "letters3D.net", "bdg_TDNN.net"}) {
    auto r = run(fmt() + " " + shared_path(std::string("snns-corpus/") + name));
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(without_timestamps(r.out), without_timestamps(test_support::read_file(shared_path(std::string("golden/resave/") + name))))
        << name;
    // Formatting SNNS's resave gives the corpus file back (P1).
    auto back = run(fmt() + " -", r.out);
    EXPECT_EQ(without_timestamps(back.out), without_timestamps(test_support::read_file(shared_path(std::string("snns-corpus/") + name))))
        << name;
  }
}

TEST(SnnsFmtCorpus, PatternsResaveLikeSnns) {
  REQUIRE_SHARED();
  for (const char* name : {"xor.pat", "letters_with_classes.pat", "spirals.pat"}) {
    auto r = run(fmt() + " " + shared_path(std::string("snns-corpus/") + name));
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(without_timestamps(r.out),
              without_timestamps(test_support::read_file(shared_path(std::string("golden/resave-pat/") + name))))
        << name;
  }
}

TEST(SnnsFmtCorpus, RefusesWhatSnnsRefuses) {
  REQUIRE_SHARED();
  std::string path = shared_path("snns-corpus/nettalk_thr.net");
  auto r = run(fmt() + " --check " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind(path + ":13: Invalid learning function: Backprop_threaded", 0), 0u) << r.err;
  auto res = run(fmt() + " " + shared_path("snns-corpus/letters.res"));
  EXPECT_EQ(res.exit_code, 1);
  EXPECT_TRUE(res.out.empty());
}

}  // namespace

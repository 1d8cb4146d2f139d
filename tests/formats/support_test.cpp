#include "support/test_support.h"

TEST(TestSupport, DropsTimestampLines) {
  EXPECT_EQ(test_support::without_timestamps("a\ngenerated at x\nb\n"), "a\nb\n");
}

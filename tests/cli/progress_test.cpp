// The terminal progress line: its text on a pseudo-terminal, and silence on
// anything that is not a terminal.
#include "lib/cli/progress.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <string>

namespace {

// Everything written to the terminal so far, read from the master side.
std::string drain(int master) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(master, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

class PseudoTerminal : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
    // Raw: the terminal passes \r through as it is (no \r\n translation).
    termios raw{};
    ASSERT_EQ(::tcgetattr(slave, &raw), 0);
    ::cfmakeraw(&raw);
    ASSERT_EQ(::tcsetattr(slave, TCSANOW, &raw), 0);
    ASSERT_EQ(::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK), 0);
  }
  void TearDown() override {
    ::close(master);
    ::close(slave);
  }
  int master = -1, slave = -1;
};

TEST_F(PseudoTerminal, ShowsCountAndTimeLeftInPlaceAndClearsAtTheEnd) {
  double now = 100;
  {
    cli::TerminalProgress progress(slave, "walks", 4, [&now] { return now; });
    EXPECT_TRUE(progress.active());
    now = 110;  // 10 s for the first walk: 30 s for the three left
    progress.update(1);
    now = 200;  // 50 s a walk: 100 s for the two left
    progress.update(2);
    progress.update(4);
  }
  EXPECT_EQ(drain(master),
            "\rwalks 0/4"
            "\rwalks 1/4, about 30 s left"
            "\rwalks 2/4, about 1 min 40 s left"
            "\rwalks 4/4" + std::string(23, ' ') + "\rwalks 4/4"
            "\r" + std::string(9, ' ') + "\r");
}

TEST_F(PseudoTerminal, ClearsOnlyOnce) {
  cli::TerminalProgress progress(slave, "walks", 2, [] { return 0.0; });
  progress.clear();
  progress.update(1);
  progress.clear();
  EXPECT_EQ(drain(master), "\rwalks 0/2\r" + std::string(9, ' ') + "\r");
}

TEST(TerminalProgress, WritesNothingWhenNotATerminal) {
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  {
    cli::TerminalProgress progress(pipe_ends[1], "walks", 3);
    EXPECT_FALSE(progress.active());
    progress.update(1);
    progress.update(3);
  }
  ::close(pipe_ends[1]);
  EXPECT_EQ(drain(pipe_ends[0]), "");
  ::close(pipe_ends[0]);
}

TEST(TerminalProgress, DurationText) {
  EXPECT_EQ(cli::duration_text(0), "0 s");
  EXPECT_EQ(cli::duration_text(0.2), "1 s");
  EXPECT_EQ(cli::duration_text(59.5), "1 min 00 s");
  EXPECT_EQ(cli::duration_text(125), "2 min 05 s");
  EXPECT_EQ(cli::duration_text(3600), "1 h 00 min");
  EXPECT_EQ(cli::duration_text(7601), "2 h 07 min");
}

}  // namespace

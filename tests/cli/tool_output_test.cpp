// The tools' outputs as a shell user meets them: devices stay devices, a full
// device or stdout is an error, process substitution works, a closed reader
// ends a tool quietly, and an interrupt leaves only whole files behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli/devices.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::run;
using test_support::tool_path;
using test_support::write_file;

// A pattern file of `count` patterns 2 -> 1, in SNNS's V3.2 layout.
std::string pattern_file(int count) {
  std::string text = "SNNS pattern definition file V3.2\ngenerated at Mon Jan  1 00:00:00 2001\n\n\n"
                     "No. of patterns : " + std::to_string(count) +
                     "\nNo. of input units : 2\nNo. of output units : 1\n\n";
  for (int i = 0; i < count; ++i) text += "0.25 " + std::to_string(i % 7) + "\n0.5\n";
  return text;
}

bool is_char_device(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

int count_lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

class ToolOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test_support::temp_dir();
    write_file(dir + "/small.pat", pattern_file(3));
  }
  void TearDown() override { fs::remove_all(dir); }

  // Files in the test's folder other than the inputs.
  std::vector<std::string> outputs() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name != "small.pat" && name != "net.net" && name != "big.pat") names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir;
};


TEST_F(ToolOutput, ANullDeviceAsOutputStaysACharacterDevice) {
  REQUIRE_DEVICE(dir, "null", cli_tests::kNullMinor);
  const auto r = run(tool_path("ode-teacher") + " --patterns 20 -o " + dir + "/null --summary " + dir + "/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_char_device(dir + "/null"));
  EXPECT_EQ(outputs(), std::vector<std::string>{"null"});
}

TEST_F(ToolOutput, AFullDeviceAsOutputIsOneLineAndAFailure) {
  REQUIRE_DEVICE(dir, "full", cli_tests::kFullMinor);
  const auto r = run(tool_path("snns-fmt") + " " + dir + "/small.pat -o " + dir + "/full");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "snns-fmt: " + dir + "/full: write failed: No space left on device\n");
  EXPECT_TRUE(is_char_device(dir + "/full"));
  EXPECT_EQ(outputs(), std::vector<std::string>{"full"});
}

TEST_F(ToolOutput, AFullStdoutIsOneLineAndAFailure) {
  REQUIRE_DEVICE(dir, "full", cli_tests::kFullMinor);
  for (const std::string& args : {" " + dir + "/small.pat", std::string(" --help"), std::string(" --version")}) {
    const auto r = run(tool_path("snns-fmt") + args + " > " + dir + "/full");
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err, "snns-fmt: <stdout>: write failed: No space left on device\n") << args;
  }
  const auto test = run(tool_path("elman-net") + " --inputs 2 --hidden 2 --outputs 1 -o " + dir + "/net.net && " +
                        tool_path("elman-test") + " --net " + dir + "/net.net --patterns " + dir +
                        "/small.pat > " + dir + "/full");
  EXPECT_EQ(test.exit_code, 1);
  EXPECT_EQ(test.err, "elman-test: <stdout>: write failed: No space left on device\n");
  EXPECT_TRUE(is_char_device(dir + "/full"));
}

TEST_F(ToolOutput, ProcessSubstitutionReceivesTheOutput) {
  const std::string expected = run(tool_path("snns-fmt") + " " + dir + "/small.pat").out;
  ASSERT_FALSE(expected.empty());
  const auto r = run("bash -c 'SOURCE_DATE_EPOCH=0 " + tool_path("snns-fmt") + " " + dir + "/small.pat -o >(cat > " +
                     dir + "/copy.pat); wait $!'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test_support::without_timestamps(read_file(dir + "/copy.pat")),
            test_support::without_timestamps(expected));
}

TEST_F(ToolOutput, AClosedReaderEndsTheToolQuietly) {
  write_file(dir + "/big.pat", pattern_file(100000));  // megabytes: far more than a pipe holds
  const auto r = run("bash -c '" + tool_path("snns-fmt") + " " + dir + "/big.pat " + dir +
                     "/big.pat | head -c 10 > " + dir + "/head.out; echo ${PIPESTATUS[0]}'");
  EXPECT_EQ(r.out, std::to_string(128 + SIGPIPE) + "\n");
  EXPECT_EQ(r.err, "");
}

// Starts a tool with the default signal dispositions (a shell would start a
// background job with SIGINT ignored) and stderr in `err`.
pid_t start(const std::vector<std::string>& args, const std::string& err) {
  const pid_t child = fork();
  if (child == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (!freopen(err.c_str(), "w", stderr)) _exit(127);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

TEST_F(ToolOutput, AnInterruptedTrainingKeepsItsCheckpointsAndWritesNothingElse) {
  write_file(dir + "/train.pat", pattern_file(500));
  const auto made = run(tool_path("elman-net") + " --inputs 2 --hidden 5 --outputs 1 -o " + dir + "/net.net");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string err = dir + "/stderr";
  const pid_t child = start({tool_path("elman-train"), "--net", dir + "/net.net", "--patterns", dir + "/train.pat",
                             "--learn-func", "JE_Rprop", "--cycles", "100000000", "--save-every", "50",
                             "--save-pattern", dir + "/ck_%09d.net", "-o", dir + "/final.net", "--log",
                             dir + "/log.tsv"},
                            err);
  ASSERT_GT(child, 0);
  const std::string first = dir + "/ck_000000050.net";
  for (int i = 0; i < 600 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(first)) << "no checkpoint after 30 s";
  kill(child, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;

  std::vector<std::string> checkpoints;
  for (const std::string& name : outputs())
    if (name.rfind("ck_", 0) == 0) checkpoints.push_back(dir + "/" + name);
  ASSERT_FALSE(checkpoints.empty());
  for (const std::string& name : outputs()) {
    EXPECT_TRUE(name == "stderr" || name == "train.pat" || name.rfind("ck_", 0) == 0) << "left behind: " << name;
  }
  std::string kept;
  for (const std::string& c : checkpoints) kept += (kept.empty() ? "" : ", ") + c;
  const std::string message = read_file(err);
  EXPECT_EQ(count_lines(message), 1) << message;
  EXPECT_EQ(message.rfind("elman-train: interrupted after cycle ", 0), 0u) << message;
  EXPECT_NE(message.find("; kept " + kept + "; wrote nothing else\n"), std::string::npos) << message;
  for (const std::string& c : checkpoints)  // each one whole: it loads and tests
    EXPECT_EQ(run(tool_path("elman-test") + " --net " + c + " --patterns " + dir + "/small.pat").exit_code, 0) << c;
}

// Terminated after one of its walks has ended and long before the others:
// no output exists yet, whole or in part (rows written as walks end would
// have to go through a temporary file that the interrupt removes). The
// progress line on a pseudo-terminal tells when the first walk has ended.
TEST_F(ToolOutput, ATerminatedWalkLeavesNoFileBehind) {
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  ASSERT_EQ(::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK), 0);
  const char* slave_path = ::ttyname(slave);
  ASSERT_NE(slave_path, nullptr);
  const std::string walks = "1000";  // some 30 s of walks at the least
  const pid_t child = start({tool_path("ode-runner"), "--controller", "ellipse", "--trials", walks, "--duration", "2",
                             "--threads", "1", "--summary", dir + "/summary.tsv", "--selection",
                             dir + "/selection.tsv"},
                            slave_path);
  ASSERT_GT(child, 0);
  std::string terminal;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (terminal.find("1/" + walks) == std::string::npos && std::chrono::steady_clock::now() < give_up) {
    pollfd ready{master, POLLIN, 0};
    if (::poll(&ready, 1, 100) <= 0) continue;
    char buffer[256];
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n > 0) terminal.append(buffer, static_cast<std::size_t>(n));
  }
  kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ::close(master);
  ::close(slave);
  EXPECT_NE(terminal.find("1/" + walks), std::string::npos) << "no walk ended within 2 min: " << terminal;
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(outputs(), std::vector<std::string>{});
}

}  // namespace

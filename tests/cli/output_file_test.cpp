// cli::write_output and append_output on every kind of target: regular files
// are replaced atomically (links followed, mode kept), everything else is
// written in place and never replaced. Device nodes and FIFOs are made by the
// test in its own folder, never the system's.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <future>
#include <string>

#include "lib/cli/interrupt.h"
#include "lib/cli/io.h"
#include "cli/devices.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::write_file;

struct stat status_of(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(lstat(path.c_str(), &st), 0) << path;
  return st;
}

// The names in `dir`, to see that no temporary file was left.
std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string error_of(const std::function<void()>& write) {
  try {
    write();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override { dir = test_support::temp_dir(); }
  void TearDown() override { fs::remove_all(dir); }

  std::string dir;
};


TEST_F(OutputFile, ANewFileGetsTheUsualModeAndNoTemporaryIsLeft) {
  const mode_t mask = umask(022);
  cli::write_output(dir + "/new.pat", "text\n");
  umask(mask);
  EXPECT_EQ(read_file(dir + "/new.pat"), "text\n");
  EXPECT_EQ(status_of(dir + "/new.pat").st_mode & 07777, 0644u);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"new.pat"});
}

TEST_F(OutputFile, AnExistingFileIsReplacedWholeAndKeepsItsMode) {
  write_file(dir + "/old.net", "old content that is longer than the new one\n");
  chmod((dir + "/old.net").c_str(), 0640);
  const ino_t before = status_of(dir + "/old.net").st_ino;
  cli::write_output(dir + "/old.net", "new\n");
  EXPECT_EQ(read_file(dir + "/old.net"), "new\n");
  const struct stat after = status_of(dir + "/old.net");
  EXPECT_EQ(after.st_mode & 07777, 0640u);
  EXPECT_NE(after.st_ino, before) << "replaced by rename, not rewritten in place";
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"old.net"});
}

TEST_F(OutputFile, ASymbolicLinkStaysALinkAndItsTargetIsReplaced) {
  fs::create_directory(dir + "/data");
  write_file(dir + "/data/real.pat", "old\n");
  chmod((dir + "/data/real.pat").c_str(), 0600);
  fs::create_symlink("data/real.pat", dir + "/link.pat");  // relative to the link's folder
  fs::create_symlink("link.pat", dir + "/chain.pat");
  cli::write_output(dir + "/chain.pat", "new\n");
  EXPECT_TRUE(S_ISLNK(status_of(dir + "/chain.pat").st_mode));
  EXPECT_TRUE(S_ISLNK(status_of(dir + "/link.pat").st_mode));
  EXPECT_EQ(read_file(dir + "/data/real.pat"), "new\n");
  EXPECT_EQ(status_of(dir + "/data/real.pat").st_mode & 07777, 0600u);
  EXPECT_EQ(names_in(dir + "/data"), std::vector<std::string>{"real.pat"});
}

TEST_F(OutputFile, ADanglingLinkGetsItsTargetCreated) {
  fs::create_symlink("target.net", dir + "/link.net");
  cli::write_output(dir + "/link.net", "net\n");
  EXPECT_TRUE(S_ISLNK(status_of(dir + "/link.net").st_mode));
  EXPECT_EQ(read_file(dir + "/target.net"), "net\n");
}

TEST_F(OutputFile, ALinkLoopAFolderAndAMissingFolderAreErrors) {
  fs::create_symlink("b", dir + "/a");
  fs::create_symlink("a", dir + "/b");
  EXPECT_EQ(error_of([&] { cli::write_output(dir + "/a", "x"); }),
            dir + "/a: cannot write: Too many levels of symbolic links");
  EXPECT_EQ(error_of([&] { cli::write_output(dir, "x"); }), dir + ": cannot write: Is a directory");
  EXPECT_EQ(error_of([&] { cli::write_output(dir + "/none/x.pat", "x"); }),
            dir + "/none/x.pat: cannot create: No such file or directory");
}

TEST_F(OutputFile, ANullDeviceIsWrittenAndStaysADevice) {
  REQUIRE_DEVICE(dir, "null", cli_tests::kNullMinor);
  cli::write_output(dir + "/null", std::string(100000, 'x'));
  cli::append_output(dir + "/null", "more");
  EXPECT_TRUE(S_ISCHR(status_of(dir + "/null").st_mode));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"null"});
}

TEST_F(OutputFile, AFullDeviceIsAnErrorAndStaysADevice) {
  REQUIRE_DEVICE(dir, "full", cli_tests::kFullMinor);
  EXPECT_EQ(error_of([&] { cli::write_output(dir + "/full", "data"); }),
            dir + "/full: write failed: No space left on device");
  EXPECT_TRUE(S_ISCHR(status_of(dir + "/full").st_mode));
  fs::create_symlink("full", dir + "/link");
  EXPECT_EQ(error_of([&] { cli::append_output(dir + "/link", "data"); }),
            dir + "/link: write failed: No space left on device");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"full", "link"}));
}

TEST_F(OutputFile, AFifoIsWrittenForItsReaderAndStaysAFifo) {
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string content(200000, 'p');  // more than a pipe holds
  auto reader = std::async(std::launch::async, [&] { return read_file(fifo); });
  cli::write_output(fifo, content);
  EXPECT_EQ(reader.get(), content);
  EXPECT_TRUE(S_ISFIFO(status_of(fifo).st_mode));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"fifo"});
}

TEST_F(OutputFile, DevFdAndProcSelfFdWriteToTheOpenDescriptor) {
  for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    int ends[2];
    ASSERT_EQ(pipe(ends), 0);
    cli::write_output(prefix + std::to_string(ends[1]), "through the pipe\n");
    cli::append_output(prefix + std::to_string(ends[1]), "and more\n");
    close(ends[1]);
    char buffer[100] = {};
    const ssize_t n = read(ends[0], buffer, sizeof buffer - 1);
    close(ends[0]);
    EXPECT_EQ(std::string(buffer, n > 0 ? n : 0), "through the pipe\nand more\n") << prefix;
  }
}

TEST_F(OutputFile, DevFdKeepsTheAppendModeItWasOpenedWith) {
  // As `tool -o /dev/stdout >> log`: the shell's descriptor appends, and the
  // file it names is neither truncated nor replaced.
  const std::string log = dir + "/log";
  write_file(log, "first\n");
  const int fd = open(log.c_str(), O_WRONLY | O_APPEND);
  ASSERT_GE(fd, 0);
  const ino_t before = status_of(log).st_ino;
  cli::write_output("/dev/fd/" + std::to_string(fd), "second\n");
  close(fd);
  EXPECT_EQ(read_file(log), "first\nsecond\n");
  EXPECT_EQ(status_of(log).st_ino, before);
}

TEST_F(OutputFile, AppendingToARegularFileKeepsTheOldContent) {
  write_file(dir + "/r.res", "one\n");
  cli::append_output(dir + "/r.res", "two\n");
  cli::append_output(dir + "/new.res", "three\n");
  EXPECT_EQ(read_file(dir + "/r.res"), "one\ntwo\n");
  EXPECT_EQ(read_file(dir + "/new.res"), "three\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"new.res", "r.res"}));
}

TEST_F(OutputFile, AnInterruptRemovesTheTemporaryFilesBeingWritten) {
  const std::string temp = dir + "/out.net.tmpABCDEF";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    cli::install_interrupt_handlers();
    write_file(temp, "half");
    cli::TempFileGuard guard(temp);
    raise(SIGTERM);
    _exit(0);  // not reached: the handler ends the process by the signal
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(names_in(dir).empty());
}

TEST_F(OutputFile, WithinAStopScopeTheFirstInterruptIsOnlyRecorded) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    cli::install_interrupt_handlers();
    int code = 1;
    {
      cli::StopOnInterrupt stop;
      raise(SIGINT);
      if (stop.requested() && stop.signal_number() == SIGINT) code = 42;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 42) << status;
}

}  // namespace

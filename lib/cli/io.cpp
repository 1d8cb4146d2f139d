#include "lib/cli/io.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "lib/cli/interrupt.h"

namespace cli {
namespace {

std::runtime_error failure(const std::string& name, const char* what, int error) {
  return std::runtime_error(name + ": " + what + ": " + std::strerror(error));
}

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Where the bytes of an output go, once symbolic links are followed.
struct Target {
  enum Kind {
    kReplace,     // a regular file, or none yet: temporary file and rename
    kInPlace,     // a device, FIFO or socket: opened and written
    kDescriptor,  // /dev/stdout, /dev/fd/N: one of this process's descriptors
  } kind;
  std::string path;  // the file at the end of the links
  int descriptor = -1;
  std::optional<struct stat> existing;  // a regular file's owner and mode
};

// /dev/stdout and /dev/fd/N lead to /proc/PID/fd/N, whose "target" is no
// path but an open file (a pipe, a terminal, the file a shell opened with
// >>). Writing to our own descriptor keeps what the shell set up, appending
// included; another process's descriptor is opened like a device.
std::optional<Target> through_proc(const std::string& link) {
  char folder[PATH_MAX];
  if (!realpath(folder_of(link).c_str(), folder)) return std::nullopt;
  const std::string real = folder;
  if (real.rfind("/proc/", 0) != 0) return std::nullopt;
  if (real == "/proc/" + std::to_string(getpid()) + "/fd") {
    const std::string number = link.substr(link.rfind('/') + 1);
    char* end = nullptr;
    const long fd = std::strtol(number.c_str(), &end, 10);
    if (!number.empty() && *end == '\0' && fd >= 0 && fd <= INT_MAX)
      return Target{Target::kDescriptor, link, static_cast<int>(fd), std::nullopt};
  }
  return Target{Target::kInPlace, link, -1, std::nullopt};
}

Target resolve(const std::string& path) {
  std::string current = path;
  for (int links = 0; links <= 40; ++links) {
    struct stat st {};
    if (lstat(current.c_str(), &st) != 0) {
      if (errno == ENOENT) return Target{Target::kReplace, current, -1, std::nullopt};
      throw failure(path, "cannot write", errno);
    }
    if (S_ISREG(st.st_mode)) return Target{Target::kReplace, current, -1, st};
    if (S_ISDIR(st.st_mode)) throw failure(path, "cannot write", EISDIR);
    if (!S_ISLNK(st.st_mode)) return Target{Target::kInPlace, current, -1, std::nullopt};
    if (auto proc = through_proc(current)) return *proc;
    std::string target(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX), '\0');
    const ssize_t n = readlink(current.c_str(), target.data(), target.size());
    if (n < 0) throw failure(path, "cannot follow link", errno);
    target.resize(static_cast<std::size_t>(n));
    current = target.front() == '/' ? target : folder_of(current) + "/" + target;
  }
  throw failure(path, "cannot write", ELOOP);
}

void write_all(int fd, std::string_view content, const std::string& name) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw failure(name, "write failed", errno);
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Creates the temporary file with interrupts held back until its guard is
// armed, so that no interrupt can leave it behind.
int create_temporary(std::string& temp, std::optional<TempFileGuard>& guard) {
  sigset_t interrupts, old;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &interrupts, &old);
  const int fd = mkstemp(temp.data());
  const int error = errno;
  if (fd >= 0) guard.emplace(temp);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  errno = error;
  return fd;
}

// Only root may give a file away; others keep at least the group where they
// belong to it, and otherwise own the new file, as any file they create.
bool keep_owner(int fd, const struct stat& old) {
  return fchown(fd, old.st_uid, old.st_gid) == 0 || fchown(fd, static_cast<uid_t>(-1), old.st_gid) == 0;
}

void replace_file(const Target& target, std::string_view content, const std::string& name) {
  std::string temp = target.path + ".tmpXXXXXX";
  std::optional<TempFileGuard> guard;
  int fd = create_temporary(temp, guard);
  if (fd < 0) throw failure(name, "cannot create", errno);
  try {
    write_all(fd, content, name);
    if (target.existing) {
      // Owner first: chown clears set-user-ID bits that chmod then restores.
      keep_owner(fd, *target.existing);
      fchmod(fd, target.existing->st_mode & 07777);
    } else {
      const mode_t mask = umask(0);
      umask(mask);
      fchmod(fd, 0666 & ~mask);
    }
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) throw failure(name, "write failed", errno);
    if (std::rename(temp.c_str(), target.path.c_str()) != 0) throw failure(name, "cannot write", errno);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    unlink(temp.c_str());
    throw;
  }
}

void write_in_place(const Target& target, std::string_view content, const std::string& name, int append) {
  int fd = ::open(target.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | append);
  if (fd < 0) throw failure(name, "cannot open", errno);
  try {
    write_all(fd, content, name);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw failure(name, "write failed", errno);
}

// std::cout's buffer while a tool runs: it writes with write(2) and keeps
// the first error, so that the report can say why stdout failed (stdio
// loses errno between the failed write and the flush that notices it).
class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer() { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_, buffer_ + sizeof buffer_);
    if (error_ == 0) {
      try {
        write_all(STDOUT_FILENO, pending, "<stdout>");
      } catch (const std::runtime_error&) {
        error_ = errno;
      }
    }
    return error_ == 0 ? 0 : -1;
  }

 private:
  char buffer_[1 << 16];
  int error_ = 0;
};

StdoutBuffer* stdout_buffer = nullptr;

void write_descriptor(int fd, std::string_view content, const std::string& name) {
  flush_stdout();  // what the tool printed before comes first
  write_all(fd, content, name);
}

}  // namespace

InputText read_input(const std::string& path) {
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    return {"<stdin>", buffer.str()};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw failure(path, "cannot open", errno);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw failure(path, "cannot read", errno);
  return {path, std::move(text)};
}

StdoutCapture::StdoutCapture() : previous_(std::cout.rdbuf()) {
  static StdoutBuffer buffer;
  stdout_buffer = &buffer;
  std::cout.rdbuf(&buffer);
}

StdoutCapture::~StdoutCapture() {
  std::cout.flush();
  std::cout.rdbuf(previous_);
  stdout_buffer = nullptr;
}

void flush_stdout() {
  std::cout.flush();
  errno = 0;
  const bool stdio_failed = std::fflush(stdout) != 0 || std::ferror(stdout);
  const int stdio_error = errno;
  if (stdout_buffer && stdout_buffer->error() != 0) throw failure("<stdout>", "write failed", stdout_buffer->error());
  if (stdio_failed || !std::cout) throw failure("<stdout>", "write failed", stdio_error ? stdio_error : EIO);
}

void write_output(const std::string& path, std::string_view content) {
  if (path == "-") return write_descriptor(STDOUT_FILENO, content, "<stdout>");
  const Target target = resolve(path);
  switch (target.kind) {
    case Target::kReplace: return replace_file(target, content, path);
    case Target::kInPlace: return write_in_place(target, content, path, 0);
    case Target::kDescriptor: return write_descriptor(target.descriptor, content, path);
  }
}

void append_output(const std::string& path, std::string_view content) {
  if (path == "-") return write_descriptor(STDOUT_FILENO, content, "<stdout>");
  const Target target = resolve(path);
  switch (target.kind) {
    case Target::kReplace: {
      std::string whole = target.existing ? read_input(target.path).text : std::string();
      whole.append(content);
      return replace_file(target, whole, path);
    }
    case Target::kInPlace: return write_in_place(target, content, path, O_APPEND);
    case Target::kDescriptor: return write_descriptor(target.descriptor, content, path);
  }
}

}  // namespace cli

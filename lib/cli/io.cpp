#include "lib/cli/io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace cli {

InputText read_input(const std::string& path) {
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    return {"<stdin>", buffer.str()};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  return {path, std::move(text)};
}

void write_output(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::cout.write(content.data(), static_cast<std::streamsize>(content.size()));
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("<stdout>: write failed");
    return;
  }
  std::string temp = path + ".tmpXXXXXX";
  int fd = mkstemp(temp.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  size_t written = 0;
  while (written < content.size()) {
    ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      int saved = errno;
      ::close(fd);
      std::remove(temp.c_str());
      throw std::runtime_error(path + ": write failed: " + std::strerror(saved));
    }
    written += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600; give it the usual mode for a new file.
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0 || std::rename(temp.c_str(), path.c_str()) != 0) {
    int saved = errno;
    std::remove(temp.c_str());
    throw std::runtime_error(path + ": cannot write: " + std::strerror(saved));
  }
}

void append_output(const std::string& path, const std::string& content) {
  if (path == "-") {
    write_output(path, content);
    return;
  }
  std::string old;
  std::ifstream in(path, std::ios::binary);
  if (in) old.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  write_output(path, old + content);
}

}  // namespace cli

#pragma once
// Errors raised by the SNNS readers: one line, "file:line: what is wrong
// (near "text")", which the tools print as is.
#include <stdexcept>
#include <string>

namespace snns {

class FileError : public std::runtime_error {
 public:
  FileError(std::string file, int line, std::string message, std::string near = {});

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }
  const std::string& near() const { return near_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
  std::string near_;
};

}  // namespace snns

#pragma once
// Errors raised by the SNNS readers. what() is one line, "file:line: what is
// wrong (near "text")", for scripts and tests; diagnostic() adds the column
// and shows the line with a caret under the spot, for people.
#include <stdexcept>
#include <string>

namespace snns {

class FileError : public std::runtime_error {
 public:
  // `column` is 1-based, 0 when unknown; `source_line` is the text of line
  // `line` (without its line break) when the column is known.
  FileError(std::string file, int line, std::string message, std::string near = {}, int column = 0,
            std::string source_line = {});

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }
  const std::string& near() const { return near_; }
  const std::string& source_line() const { return source_line_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
  std::string near_;
  std::string source_line_;
};

// Ninja-like: "file:line:col: message (near "text")", then the offending line
// (control characters shown as '?', a tab as one space, a long line cut
// around the spot) and a caret line with '^' under the column; without a
// column just "file:line: message ...". Ends with a newline.
std::string diagnostic(const FileError& error);

}  // namespace snns

#pragma once
// Files as the tools see them: "-" is stdin or stdout.
//
// An output that is a regular file, or does not exist yet, is written
// completely or not at all: a temporary file in the same folder, renamed over
// the target (a symbolic link is followed and stays a link; an existing
// file keeps its mode and, where allowed, its owner). Anything else (a
// device such as /dev/null, a FIFO, /dev/stdout or /dev/fd/N from a shell's
// process substitution) is written in place, never replaced. Every write,
// flush and close is checked: a full disk or an I/O error throws
// std::runtime_error ("PATH: write failed: reason").
#include <streambuf>
#include <string>
#include <string_view>

namespace cli {

struct InputText {
  std::string name;  // for messages: the path, or "<stdin>"
  std::string text;
};

// Reads a whole file, or stdin for "-". Throws std::runtime_error
// ("PATH: cannot open: reason") when it cannot.
InputText read_input(const std::string& path);

// Writes `content` to `path` ("-" is stdout), as described above.
void write_output(const std::string& path, std::string_view content);

// Appends `content` to `path` (for SNNS's result "append" mode): a regular
// file is replaced atomically by its old content plus `content`; anything
// else is opened for appending.
void append_output(const std::string& path, std::string_view content);

// While it lives, std::cout writes through a buffer of ours that remembers
// why a write failed (run_tool holds one around a tool's body).
class StdoutCapture {
 public:
  StdoutCapture();
  ~StdoutCapture();
  StdoutCapture(const StdoutCapture&) = delete;
  StdoutCapture& operator=(const StdoutCapture&) = delete;

 private:
  std::streambuf* previous_;
};

// Flushes what the tool printed on stdout through std::cout or stdio and
// throws ("<stdout>: write failed: reason") if any of it was not written.
void flush_stdout();

}  // namespace cli

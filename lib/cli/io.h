#pragma once
// Files as the tools see them: "-" is stdin or stdout, and an output file is
// written completely or not at all (temporary file in the same folder, then
// rename).
#include <string>

namespace cli {

struct InputText {
  std::string name;  // for messages: the path, or "<stdin>"
  std::string text;
};

// Reads a whole file, or stdin for "-". Throws std::runtime_error
// ("PATH: cannot open: reason") when it cannot.
InputText read_input(const std::string& path);

// Writes `content` to stdout for "-", else atomically to `path`.
void write_output(const std::string& path, const std::string& content);

// Appends `content` to `path` (for SNNS's result "append" mode): the new file
// is the old content plus `content`, still replaced atomically.
void append_output(const std::string& path, const std::string& content);

}  // namespace cli

#include "support/test_support.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace test_support {

bool shared_available() {
  struct stat st {};
  return stat(SHARED_DIR "/golden", &st) == 0 && S_ISDIR(st.st_mode);
}

std::string shared_path(const std::string& relative) {
  return shared_available() ? std::string(SHARED_DIR) + "/" + relative : std::string();
}

std::string tool_path(const std::string& tool) { return std::string(TOOLS_DIR) + "/" + tool; }
std::string data_path(const std::string& relative) { return std::string(TEST_DATA_DIR) + "/" + relative; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/snns-gait-test-XXXXXX";
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

RunResult run(const std::string& command, const std::string& input) {
  std::string dir = temp_dir();
  std::string in_path = dir + "/stdin", out_path = dir + "/stdout", err_path = dir + "/stderr";
  write_file(in_path, input);
  std::string full = "(" + command + ") <'" + in_path + "' >'" + out_path + "' 2>'" + err_path + "'";
  int status = std::system(full.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = read_file(out_path);
  result.err = read_file(err_path);
  std::remove(in_path.c_str());
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  rmdir(dir.c_str());
  return result;
}

RunResult run_reduced_sample(const std::string& script, const std::string& out_dir) {
  const std::string tools = TOOLS_DIR;
  const std::string build = tools.substr(0, tools.rfind('/'));
  // GNU parallel (the sweeps run their walks through it) keeps its state there.
  return run("PARALLEL_HOME=" + out_dir + ".parallel SOURCE_DATE_EPOCH=0 " + std::string(SOURCE_DIR) + "/samples/" +
             script + " " + build + " " + out_dir + " --reduced");
}

std::string without_timestamps(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("generated at ", 0) == 0) continue;
    out += line;
    out += '\n';
  }
  if (!text.empty() && text.back() != '\n' && !out.empty()) out.pop_back();
  return out;
}

std::map<std::string, std::string> read_case(const std::string& dir) {
  std::map<std::string, std::string> settings;
  std::istringstream in(read_file(dir + "/case.txt"));
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    if (eq != std::string::npos) settings[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return settings;
}

std::vector<std::vector<std::string>> tsv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> all;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, '\t')) cells.push_back(cell);
    all.push_back(cells);
  }
  return all;
}

std::vector<std::string> tsv_column(const std::string& text, const std::string& name) {
  const auto all = tsv_rows(text);
  std::size_t c = 0;
  while (c < all.at(0).size() && all[0][c] != name) ++c;
  std::vector<std::string> values;
  for (std::size_t r = 1; r < all.size(); ++r) values.push_back(all[r].at(c));
  return values;
}

}  // namespace test_support

#pragma once
// What the export tests share: random gait-like nets and sequences, the
// outputs of our forward pass (elman-test --outputs), the outputs of the
// exported C compiled and run by replay_driver.c, and ONNX Runtime's.
#include <cstdio>
#include <filesystem>
#include <string>

#include "formats/network_file.h"
#include "formats/timestamp.h"
#include "lib/nets/files.h"
#include "lib/nets/random.h"
#include "support/test_support.h"

namespace export_tests {

using test_support::run;
using test_support::tool_path;

// What the header promises bit-identity for, and the warnings the issue asks for.
inline const char* kCFlags = "-O2 -ffp-contract=off -Wall -Wextra -pedantic -Werror";

inline std::string float_text(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", static_cast<double>(v));
  return b;
}

// A pattern file of `count` patterns, inputs and targets in [-1, 1).
inline std::string random_pattern_file(int count, int inputs, int outputs, long seed) {
  nets::Drand48 r(seed);
  std::string t = "SNNS pattern definition file V3.2\ngenerated at Mon Jan  1 00:00:00 2001\n\n\nNo. of patterns : " +
                  std::to_string(count) + "\nNo. of input units : " + std::to_string(inputs) +
                  "\nNo. of output units : " + std::to_string(outputs) + "\n\n";
  for (int p = 1; p <= count; ++p) {
    t += "# Input pattern " + std::to_string(p) + ":\n";
    for (int i = 0; i < inputs; ++i) t += float_text(static_cast<float>(r.drand48() * 2 - 1)) + " ";
    t += "\n# Output pattern " + std::to_string(p) + ":\n";
    for (int i = 0; i < outputs; ++i) t += float_text(static_cast<float>(r.drand48() * 2 - 1)) + " ";
    t += "\n";
  }
  return t;
}

// The inputs of a pattern file, one row per pattern, as the floats our reader
// holds ("%.9g" reads back as the same float with scanf's %f).
inline std::string replay_inputs(const std::string& pattern_path) {
  const std::string text = test_support::read_file(pattern_path);
  const nets::PatternData p = nets::load_patterns(text, pattern_path);
  std::string rows;
  for (int k = 0; k < p.count; ++k) {
    for (int i = 0; i < p.inputs; ++i) rows += (i ? "\t" : "") + float_text(p.input_of(k)[i]);
    rows += "\n";
  }
  return rows;
}

// elman-test --outputs: our forward pass from the file's contexts.
inline std::string our_outputs(const std::string& net, const std::string& patterns) {
  const auto r = run(tool_path("elman-test") + " --net " + net + " --patterns " + patterns + " --outputs -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

inline void export_net(const std::string& net, const std::string& format, const std::string& name,
                       const std::string& dir) {
  const auto r = run(tool_path("elman-export") + " --net " + net + " --format " + format + " --name " + name +
                     " -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.err, "");
}

// Exports `net` as C into `dir`, compiles it with the replay driver using
// `compiler` (e.g. "gcc -std=c99"), replays the inputs of `patterns` and
// returns what the driver printed.
inline std::string c_outputs(const std::string& net, const std::string& patterns, const std::string& dir,
                             const std::string& compiler = "gcc -std=c99") {
  export_net(net, "c", "net", dir);
  const std::string exe = dir + "/replay";
  const auto cc = run(compiler + " " + kCFlags + " -I" + dir + " -DNET=net '-DNET_HEADER=\"net.h\"' " + SOURCE_DIR +
                      "/tests/export/replay_driver.c " + dir + "/net.c -o " + exe + " -lm");
  EXPECT_EQ(cc.exit_code, 0) << cc.err;
  EXPECT_EQ(cc.err, "");
  test_support::write_file(dir + "/inputs.tsv", replay_inputs(patterns));
  const auto r = run(exe + " < " + dir + "/inputs.tsv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// The same net with every output function and an input with its own: the
// hidden units clip to [-1, 1], outputs to [0, 1], input 1 thresholds.
inline std::string with_output_functions(const std::string& net_path) {
  snns::NetworkFile file = snns::read_network_file(test_support::read_file(net_path), net_path);
  bool first_input = true;
  for (snns::Unit& u : file.units) {
    if (u.role == snns::UnitRole::Hidden) u.out_func = "Out_Clip_11";
    if (u.role == snns::UnitRole::Output) u.out_func = "Out_Clip_01";
    if (u.role == snns::UnitRole::Input && first_input) {
      u.out_func = "Out_Threshold05";
      first_input = false;
    }
  }
  const std::string path = net_path + ".outfuncs.net";
  test_support::write_file(path, snns::write_network_file(file, "generated at Mon Jan  1 00:00:00 2001"));
  return path;
}

inline bool onnxruntime_available() {
  return std::filesystem::exists(std::string(ORT_DIR) + "/node_modules/onnxruntime-node/package.json") &&
         run("node --version").exit_code == 0;
}

// The first step's state of an exported model: its metadata entry.
std::string onnx_initial_state(const std::string& model_path);

// Runs the model in ONNX Runtime over the inputs of `patterns` and compares
// with elman-test --outputs within `tolerance` (samples/export/ort_replay.js).
inline test_support::RunResult onnx_check(const std::string& net, const std::string& patterns,
                                          const std::string& dir, double tolerance) {
  export_net(net, "onnx", "net", dir);
  test_support::write_file(dir + "/inputs.tsv", replay_inputs(patterns));
  test_support::write_file(dir + "/expected.tsv", our_outputs(net, patterns));
  test_support::write_file(dir + "/state.txt", onnx_initial_state(dir + "/net.onnx"));
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", tolerance);
  return run("NODE_PATH=" + std::string(ORT_DIR) + "/node_modules node " + SOURCE_DIR + "/samples/export/ort_replay.js " +
             dir + "/net.onnx " + dir + "/inputs.tsv " + dir + "/expected.tsv " + tol + " " + dir + "/state.txt");
}

#define REQUIRE_ONNXRUNTIME()                                                                              \
  do {                                                                                                     \
    if (!export_tests::onnxruntime_available())                                                            \
      GTEST_SKIP() << "onnxruntime-node is not installed under " ORT_DIR " (npm missing at build time?): " \
                      "ONNX Runtime check skipped";                                                        \
  } while (0)

}  // namespace export_tests

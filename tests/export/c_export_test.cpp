// elman-export --format c: the generated C, compiled as its header says,
// gives our forward pass's outputs bit for bit on nets of every shape and
// function our trainer handles, and compiles without warnings as C99 and C++
// under gcc and clang.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "export_support/export_support.h"

namespace {

using namespace export_tests;

struct Shape {
  const char* name;
  const char* args;  // elman-net options
  int inputs, outputs;
};

const Shape kShapes[] = {
    {"elman_tanh_logistic", "--inputs 3 --hidden 5 --outputs 2 --hidden-act Act_TanH --output-act Act_Logistic", 3, 2},
    {"elman_two_layers_outctx",
     "--inputs 2 --hidden 4,3 --outputs 2 --output-context --hidden-act Act_Logistic --output-act Act_IdentityPlusBias",
     2, 2},
    {"jordan", "--inputs 2 --hidden 8 --outputs 2 --jordan --hidden-act Act_TanH --output-act Act_Identity", 2, 2},
    {"paper_shape", "--inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias", 16,
     12},
};

// A net of `shape` with JE_Weights' random weights (contexts at 0.5).
std::string make_net(const Shape& shape, const std::string& dir, int seed) {
  const std::string path = dir + "/" + shape.name + ".net";
  const auto r = run(tool_path("elman-net") + " " + shape.args +
                     " --init-func JE_Weights --init-params 1 -1 0.3 1 0.5 --seed " + std::to_string(seed) + " -o " +
                     path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return path;
}

class CExportShape : public ::testing::TestWithParam<Shape> {};

TEST_P(CExportShape, BitIdenticalToOurForwardPass) {
  const Shape& shape = GetParam();
  const std::string dir = test_support::temp_dir();
  const std::string net = make_net(shape, dir, 3);
  const std::string pat = dir + "/" + shape.name + ".pat";
  test_support::write_file(pat, random_pattern_file(200, shape.inputs, shape.outputs, 3));
  const std::string ours = our_outputs(net, pat);
  EXPECT_EQ(std::count(ours.begin(), ours.end(), '\n'), 200);
  EXPECT_EQ(c_outputs(net, pat, dir), ours);
  const std::string odd = with_output_functions(net);
  EXPECT_EQ(c_outputs(odd, pat, dir), our_outputs(odd, pat));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryShape, CExportShape, ::testing::ValuesIn(kShapes),
                         [](const ::testing::TestParamInfo<Shape>& info) { return std::string(info.param.name); });

class CExportCompiler : public ::testing::TestWithParam<const char*> {};

TEST_P(CExportCompiler, CompilesWithoutWarnings) {
  const std::string compiler = GetParam();
  const std::string program = compiler.substr(0, compiler.find(' '));
  ASSERT_EQ(run("command -v " + program).exit_code, 0) << program << " is not installed (.ci/deps.sh installs it)";
  const std::string dir = test_support::temp_dir();
  // Two nets that between them use every helper the generator can write.
  const std::string logistic = make_net(kShapes[1], dir, 5);
  const std::string tanh_net = with_output_functions(make_net(kShapes[0], dir, 6));
  const std::string pat = dir + "/p.pat";
  for (const std::string& net : {logistic, tanh_net}) {
    SCOPED_TRACE(net);
    const Shape& shape = net == logistic ? kShapes[1] : kShapes[0];
    test_support::write_file(pat, random_pattern_file(50, shape.inputs, shape.outputs, 7));
    // c_outputs fails on any diagnostic: -Werror, and stderr must be empty.
    EXPECT_EQ(c_outputs(net, pat, dir, compiler), our_outputs(net, pat));
  }
  std::filesystem::remove_all(dir);
}

std::string compiler_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string name;
  for (const char* c = info.param; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : *c == '+' ? 'x' : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(GccAndClangAsCAndCpp, CExportCompiler,
                         ::testing::Values("gcc -std=c99", "clang -std=c99", "g++ -x c++", "clang++ -x c++"),
                         compiler_name);

TEST(CExport, StatesAreIndependentAndResetRestartsTheSequence) {
  const std::string dir = test_support::temp_dir();
  const std::string net = make_net(kShapes[2], dir, 8);
  export_net(net, "c", "jr", dir);
  // Two states stepped interleaved give each the sequence alone; a reset
  // starts it again.
  test_support::write_file(dir + "/main.c",
                           "#include <stdio.h>\n#include <string.h>\n#include \"jr.h\"\n"
                           "int main(void) {\n  jr_state a, b;\n  float in[jr_INPUTS] = {0.25f, -0.5f};\n"
                           "  float x[jr_OUTPUTS], y[jr_OUTPUTS], first[jr_OUTPUTS];\n  int k;\n"
                           "  jr_reset(&a);\n  jr_reset(&b);\n  jr_step(&a, in, first);\n"
                           "  for (k = 0; k < 5; ++k) jr_step(&a, in, x);\n  jr_step(&b, in, y);\n"
                           "  if (memcmp(first, y, sizeof y) != 0) return 2;\n"
                           "  jr_reset(&a);\n  jr_step(&a, in, x);\n  if (memcmp(first, x, sizeof x) != 0) return 3;\n"
                           "  jr_step(&a, in, x);\n  jr_step(&b, in, y);\n  return memcmp(x, y, sizeof x) != 0 ? 4 : 0;\n}\n");
  const auto cc = run(std::string("gcc -std=c99 ") + kCFlags + " -I" + dir + " " + dir + "/main.c " + dir +
                      "/jr.c -o " + dir + "/main -lm");
  ASSERT_EQ(cc.exit_code, 0) << cc.err;
  EXPECT_EQ(run(dir + "/main").exit_code, 0);
  const std::string header = test_support::read_file(dir + "/jr.h");
  EXPECT_NE(header.find("-ffp-contract=off"), std::string::npos);
  EXPECT_NE(header.find("enum { jr_INPUTS = 2, jr_OUTPUTS = 2"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ElmanExport, RefusesBadNamesFormatsAndNetsWithOneMessage) {
  const std::string dir = test_support::temp_dir();
  const std::string net = make_net(kShapes[0], dir, 9);
  const std::string exporter = tool_path("elman-export") + " --net ";
  const auto bad_name = run(exporter + net + " --format c --name 9lives -o " + dir);
  EXPECT_EQ(bad_name.exit_code, 1);
  EXPECT_NE(bad_name.err.find("is not a C identifier of at most 64 characters"), std::string::npos) << bad_name.err;
  const auto bad_format = run(exporter + net + " --format tflite --name n -o " + dir);
  EXPECT_EQ(bad_format.exit_code, 1);
  EXPECT_NE(bad_format.err.find("no export format \"tflite\" (c or onnx)"), std::string::npos) << bad_format.err;
  test_support::write_file(dir + "/broken.net", "SNNS network definition file V1.4-3D\nno. of units : x\n");
  const auto broken = run(exporter + dir + "/broken.net --format c --name n -o " + dir);
  EXPECT_EQ(broken.exit_code, 1);
  // A file error is the readers' diagnostic: the line and column, the line itself, a caret.
  EXPECT_EQ(broken.err, dir + "/broken.net:2:1: Syntax error: expected \": <number>\" after \"no. of units\" "
                              "(near \"no. of units : x\")\nno. of units : x\n^\n");
  // SNNS's reader takes "nan" and out-of-range weights; an export would carry them.
  std::string text = test_support::read_file(net);
  const size_t weight = text.find(":", text.find("source:weight") + 14);
  ASSERT_NE(weight, std::string::npos);
  text.replace(weight + 1, text.find(',', weight) - weight - 1, " nan");
  test_support::write_file(dir + "/nan.net", text);
  const auto nan = run(exporter + dir + "/nan.net --format onnx --name n -o " + dir);
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_NE(nan.err.find("nan.net: unit "), std::string::npos) << nan.err;
  EXPECT_NE(nan.err.find("is not finite: cannot export"), std::string::npos) << nan.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/n.onnx"));
  for (const auto* r : {&bad_name, &bad_format, &nan})
    EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 1) << r->err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/n.c"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/n.h"));
  std::filesystem::remove_all(dir);
}

TEST(ElmanTestOutputs, RowsAreTheResultFilesOutputsInPercent9g) {
  const std::string dir = test_support::temp_dir();
  const std::string net = make_net(kShapes[0], dir, 10);
  test_support::write_file(dir + "/p.pat", random_pattern_file(7, 3, 2, 10));
  const auto r = run(tool_path("elman-test") + " --net " + net + " --patterns " + dir +
                     "/p.pat --start 3 --end 6 --outputs " + dir + "/o.tsv --res " + dir + "/r.res");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string outputs = test_support::read_file(dir + "/o.tsv");
  const std::string res = test_support::read_file(dir + "/r.res");
  // The result file's outputs (%.5f) are the TSV's values rounded.
  std::istringstream tsv(outputs);
  std::string line;
  int rows = 0;
  while (std::getline(tsv, line)) {
    ++rows;
    float a, b;
    ASSERT_EQ(std::sscanf(line.c_str(), "%g\t%g", &a, &b), 2) << line;
    char expected[64];
    std::snprintf(expected, sizeof expected, "#%d.1\n%.5f %.5f", rows + 2, a, b);
    EXPECT_NE(res.find(expected), std::string::npos) << expected << "\n" << res;
  }
  EXPECT_EQ(rows, 4);
  const auto same = run(tool_path("elman-test") + " --net " + net + " --patterns " + dir + "/p.pat --outputs - --res -");
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.err.find("--res and --outputs name the same file"), std::string::npos) << same.err;
  std::filesystem::remove_all(dir);
}

}  // namespace

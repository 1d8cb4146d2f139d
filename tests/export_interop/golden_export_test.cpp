// The exported net against SNNS's golden cases and the robot: the C export is
// bit-identical to elman-test on every golden training case's nets and on the
// teacher's patterns, ONNX Runtime agrees within 1e-6 on the 3000
// generalisation patterns, and the C compiled as an ode-runner plugin walks
// exactly as the .net does.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "export_support/export_support.h"

namespace {

using namespace export_tests;
namespace fs = std::filesystem;

class GoldenCase : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenCase, CIsBitIdenticalOnEveryNetOfTheCase) {
  REQUIRE_SHARED();
  const std::string dir = test_support::temp_dir();
  const fs::path case_dir = test_support::shared_path(std::string("golden/train/") + GetParam());
  const std::string pat = (case_dir / "train.pat").string();
  int nets = 0;
  for (const auto& file : fs::directory_iterator(case_dir)) {
    if (file.path().extension() != ".net") continue;
    SCOPED_TRACE(file.path().string());
    const std::string ours = our_outputs(file.path().string(), pat);
    ASSERT_FALSE(ours.empty());
    EXPECT_EQ(c_outputs(file.path().string(), pat, dir), ours);
    ++nets;
  }
  EXPECT_GE(nets, 2);  // start.net and a trained net at least
  fs::remove_all(dir);
}

// The cases of ../shared/golden/README.md.
INSTANTIATE_TEST_SUITE_P(Golden, GoldenCase,
                         ::testing::Values("eight-rprop", "eight-rprop-wd", "eight-bp", "eight-momentum",
                                           "eight-quickprop", "eight-init", "paper-rprop", "paper-init"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(GoldenExport, CIsBitIdenticalOnTheTeachersPatterns) {
  REQUIRE_SHARED();
  const std::string dir = test_support::temp_dir();
  const auto teacher = run(tool_path("ode-teacher") + " --patterns 600 -o " + dir + "/learn.pat");
  ASSERT_EQ(teacher.exit_code, 0) << teacher.err;
  const std::string net = test_support::shared_path("golden/train/paper-rprop/trained_50.net");
  const std::string ours = our_outputs(net, dir + "/learn.pat");
  EXPECT_EQ(std::count(ours.begin(), ours.end(), '\n'), 600);
  EXPECT_EQ(c_outputs(net, dir + "/learn.pat", dir), ours);
  fs::remove_all(dir);
}

// The paper case's test set stands in for the generalisation set: 3000 gait
// patterns (16 inputs, 12 outputs) as the paper's protocol tests on, fixed in
// ../shared, so neither a 300 s teacher walk nor the physics defaults of the
// day enter the test.
TEST(GoldenExport, OnnxRuntimeAgreesWithinOneMillionthOnTheGeneralisationSet) {
  REQUIRE_SHARED();
  REQUIRE_ONNXRUNTIME();
  const std::string dir = test_support::temp_dir();
  const auto r = onnx_check(test_support::shared_path("golden/train/paper-rprop/trained_50.net"),
                            test_support::shared_path("golden/train/paper-rprop/test.pat"), dir, 1e-6);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("3000 steps"), std::string::npos) << r.out;
  std::cout << r.out;
  fs::remove_all(dir);
}

// Everything of a --summary row but the wall time and the controller's name.
std::string walk_columns(const std::string& tsv) {
  std::istringstream in(tsv);
  std::string header, row, cell, value, kept;
  std::getline(in, header);
  std::getline(in, row);
  std::istringstream h(header), r(row);
  while (std::getline(h, cell, '\t') && std::getline(r, value, '\t'))
    if (cell.find("wall") == std::string::npos && cell != "controller") kept += cell + "=" + value + " ";
  return kept;
}

// The walk length of the other closed-loop tests: the 300 s walk takes about
// 13 s of CPU per controller, too slow for the suite.
TEST(PluginWalk, ThePluginWalksByteForByteAsTheNet) {
  REQUIRE_SHARED();
  const std::string dir = test_support::temp_dir();
  const std::string net = test_support::shared_path("golden/train/paper-rprop/trained_50.net");
  export_net(net, "c", "gait", dir);
  const auto cc = run(std::string("gcc -std=c99 ") + kCFlags + " -shared -fPIC " + dir + "/gait.c -o " + dir +
                      "/gait.so -lm");
  ASSERT_EQ(cc.exit_code, 0) << cc.err;
  for (const std::string options : {"", " --sensor-noise 0.5 --seed 3"}) {
    SCOPED_TRACE(options);
    const std::string walk = tool_path("ode-runner") + " --duration 15 --threads 1" + options;
    const auto from_net = run(walk + " --net " + net + " --summary - --record " + dir + "/net.tsv");
    const auto from_plugin =
        run(walk + " --controller plugin --plugin " + dir + "/gait.so --summary - --record " + dir + "/plugin.tsv");
    ASSERT_EQ(from_net.exit_code, 0) << from_net.err;
    ASSERT_EQ(from_plugin.exit_code, 0) << from_plugin.err;
    const std::string trajectory = test_support::read_file(dir + "/net.tsv");
    EXPECT_GT(std::count(trajectory.begin(), trajectory.end(), '\n'), 300);
    EXPECT_TRUE(trajectory == test_support::read_file(dir + "/plugin.tsv"));
    EXPECT_EQ(walk_columns(from_net.out), walk_columns(from_plugin.out));
    EXPECT_NE(walk_columns(from_net.out).find("distance_m="), std::string::npos) << from_net.out;
  }
  fs::remove_all(dir);
}

TEST(PluginWalk, RefusesAPluginWithoutItsEntryWithOneLine) {
  REQUIRE_SHARED();
  const std::string dir = test_support::temp_dir();
  export_net(test_support::shared_path("golden/train/paper-rprop/trained_50.net"), "c", "gait", dir);
  ASSERT_EQ(run("gcc -std=c99 -shared -fPIC " + dir + "/gait.c -o " + dir + "/other.so -lm").exit_code, 0);
  const auto r = run(tool_path("ode-runner") + " --duration 1 --controller plugin --plugin " + dir + "/other.so");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + "/other.so: no symbol other_entry"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto missing = run(tool_path("ode-runner") + " --duration 1 --plugin " + dir + "/none.so");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot load"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

}  // namespace

// samples/paper.sh in its reduced form, end to end, so the pipeline cannot
// rot: every step runs, and the pictures are real files whose plotted data
// ranges match the logs they were drawn from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace {

using test_support::read_file;

std::string out_dir;

class PaperPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_dir = test_support::temp_dir() + "/out";
    const auto r = test_support::run_reduced_sample("paper.sh", out_dir);
    exit_code = r.exit_code;
    output = r.out + r.err;
  }
  static int exit_code;
  static std::string output;
};
int PaperPipeline::exit_code = -1;
std::string PaperPipeline::output;

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

// Column `name` of a TSV file, empty cells skipped.
std::vector<double> column(const std::string& path, const std::string& name) {
  std::istringstream in(read_file(path));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, '\t'); ++i)
    if (cell == name) index = i;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, '\t'); ++i)
      if (i == index && !cell.empty()) values.push_back(std::stod(cell));
  }
  return values;
}

void expect_png(const std::string& path) {
  const std::string png = read_file(path);
  ASSERT_GT(png.size(), 5000u) << path;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) | (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(png.substr(12, 4), "IHDR") << path;
  EXPECT_GE(be32(16), 600u) << path;  // width
  EXPECT_GE(be32(20), 250u) << path;  // height
}

void expect_svg(const std::string& path) {
  const std::string svg = read_file(path);
  EXPECT_GT(svg.size(), 5000u) << path;
  EXPECT_NE(svg.find("<svg"), std::string::npos) << path;
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << path;
}

std::vector<double> range_of(const std::string& figure) {
  return numbers(read_file(out_dir + "/figures/" + figure + ".range"));
}

TEST_F(PaperPipeline, RunsEveryStepAndWritesTheReport) {
  ASSERT_EQ(exit_code, 0) << output;
  const std::string report = read_file(out_dir + "/report.md");
  for (const char* figure : {"fig6_learning_curve", "fig7_teacher_gait", "fig8_neural_gait", "joint_angles", "footfalls"}) {
    EXPECT_NE(report.find(std::string("figures/") + figure + ".png"), std::string::npos) << figure;
    expect_png(out_dir + "/figures/" + figure + ".png");
    expect_svg(out_dir + "/figures/" + figure + ".svg");
  }
  EXPECT_NE(report.find("**0.0106 ± 0.0016**"), std::string::npos);
  // The teacher's parameters come from ode-teacher --settings (the defaults here).
  EXPECT_NE(report.find("(T = 4 s, l = 15 cm, h = 8.5 cm, trot) with the `powell` leg IK"), std::string::npos);
  EXPECT_NE(report.find("| push 5 N s |"), std::string::npos);
  EXPECT_NE(output.find(out_dir + "/report.md"), std::string::npos);  // it says where the report is
}

TEST_F(PaperPipeline, LearningCurveShowsTheLoggedErrors) {
  ASSERT_EQ(exit_code, 0) << output;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, first = lo, last = -lo;
  for (const char* run : {"paper-1", "paper-2"}) {
    const std::string log = out_dir + "/runs/" + run + "/log.tsv";
    for (const char* name : {"MSE", "test_MSE"})
      for (double v : column(log, name)) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double c : column(log, "cycle")) first = std::min(first, c), last = std::max(last, c);
  }
  const std::vector<double> range = range_of("fig6_learning_curve");
  ASSERT_EQ(range.size(), 4u);
  EXPECT_EQ(range[0], first);
  EXPECT_EQ(range[1], last);
  EXPECT_NEAR(range[2], lo, 1e-6 * lo);
  EXPECT_NEAR(range[3], hi, 1e-6 * hi);
}

TEST_F(PaperPipeline, FilmstripsDrawTheRobotStandingOnTheFloor) {
  ASSERT_EQ(exit_code, 0) << output;
  for (const char* figure : {"fig7_teacher_gait", "fig8_neural_gait"}) {
    const std::vector<double> range = range_of(figure);
    ASSERT_EQ(range.size(), 4u) << figure;
    EXPECT_GT(range[1] - range[0], 5.0) << figure;        // nine frames 0.75 m apart
    EXPECT_NEAR(range[2], 0.0, 0.02) << figure;           // paws on the floor
    EXPECT_NEAR(range[3], 0.45, 0.03) << figure;          // top of the body: 0.374 + 0.075 m
  }
}

TEST_F(PaperPipeline, JointAngleAndFootfallPlotsShowTheRecordedWalks) {
  ASSERT_EQ(exit_code, 0) << output;
  // The last panel of the joint-angle plot is the FL ankle of both walks.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const char* walk : {"teacher_walk.tsv", "net_walk.tsv"}) {
    const std::vector<double> t = column(out_dir + "/" + walk, "t_s");
    const std::vector<double> ankle = column(out_dir + "/" + walk, "measured_FL_ankle_deg");
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] <= 12.0) lo = std::min(lo, ankle[i]), hi = std::max(hi, ankle[i]);
  }
  const std::vector<double> angles = range_of("joint_angles");
  ASSERT_EQ(angles.size(), 4u);
  EXPECT_NEAR(angles[2], lo, 1e-3);
  EXPECT_NEAR(angles[3], hi, 1e-3);
  const std::vector<double> footfalls = range_of("footfalls");
  ASSERT_EQ(footfalls.size(), 4u);
  EXPECT_EQ(footfalls[3], 8.0);  // the teacher's FL row is drawn
}

TEST_F(PaperPipeline, TableFiveCarriesTheReferenceLevels) {
  ASSERT_EQ(exit_code, 0) << output;
  const std::string table = read_file(out_dir + "/table5.md");
  const std::string levels = read_file(out_dir + "/baselines.tsv");
  ASSERT_EQ(levels.rfind("file\tcopy_inputs_mse\tmean_outputs_mse\n", 0), 0u) << levels;
  const std::string learn_row = levels.substr(levels.find('\n') + 1);
  const std::vector<double> baselines = numbers(learn_row.substr(learn_row.find('\t')));
  ASSERT_GE(baselines.size(), 2u);
  EXPECT_GT(baselines[0], 0.0);         // copying the inputs is not perfect
  EXPECT_GT(baselines[1], baselines[0]);  // and far better than predicting the mean
  char copy[32];
  std::snprintf(copy, sizeof copy, "%.6f", baselines[0]);
  EXPECT_NE(table.find(copy), std::string::npos) << copy;
  EXPECT_NE(table.find("| mean ± SD (2 runs) |"), std::string::npos);
}

}  // namespace

namespace {

// samples/export.sh on the pipeline's output: the best net deployed as C,
// replayed over the generalisation set bit for bit, and as ONNX.
TEST_F(PaperPipeline, ExportSampleDeploysTheBestNet) {
  ASSERT_EQ(exit_code, 0) << output;
  const std::string tools = TOOLS_DIR;
  const auto r = test_support::run(std::string(SOURCE_DIR) + "/samples/export.sh " + tools.substr(0, tools.rfind('/')) +
                                   " " + out_dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("steps, bit-identical to elman-test"), std::string::npos) << r.out;
  for (const char* file : {"gait.h", "gait.c", "gait.onnx", "replay"})
    EXPECT_TRUE(std::filesystem::exists(out_dir + "/export/" + file)) << file;
}

}  // namespace

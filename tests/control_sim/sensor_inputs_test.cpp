// The contact and accelerometer inputs through the tools: ode-teacher
// --sensors and ode-runner --label-sensors write 24- and 27-input patterns
// whose new units read what a walk feels, nets of those sizes walk, and
// bad sensor options are refused with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "formats/pattern_file.h"
#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

snns::PatternSet read_set(const std::string& path) {
  return snns::read_pattern_file(test_support::read_file(path), path);
}

TEST(SensorInputs, TheTeachersPatternsCarryContactForcesAndTheAccelerometer) {
  const std::string dir = test_support::temp_dir();
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 100 --sensors accel -o " + dir + "/a.pat 2>/dev/null").exit_code,
            0);
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 100 --imu -o " + dir + "/i.pat 2>/dev/null").exit_code, 0);
  const snns::PatternSet a = read_set(dir + "/a.pat"), i = read_set(dir + "/i.pat");
  ASSERT_EQ(a.input_units, 27);
  ASSERT_EQ(i.input_units, 20);
  ASSERT_EQ(a.patterns.size(), 100u);
  double weight = 0, up = 0;
  for (std::size_t p = 0; p < a.patterns.size(); ++p) {
    const std::vector<float>& in = a.patterns[p].input;
    // The same walk: the first 20 units are the IMU patterns'.
    EXPECT_TRUE(std::equal(i.patterns[p].input.begin(), i.patterns[p].input.end(), in.begin())) << p;
    for (int leg = 0; leg < 4; ++leg) {
      // An open bumper (-1) reads no force; a paw never carries more than the robot.
      if (in[12 + leg] < 0) {
        EXPECT_EQ(in[20 + leg], 0.0f) << p;
      }
      EXPECT_GE(in[20 + leg], 0.0f) << p;
      EXPECT_LT(in[20 + leg], 1.5f) << p;
    }
    weight += in[20] + in[21] + in[22] + in[23];
    up += in[25];
  }
  // On average the paws carry the weight and the body feels 1 g up.
  EXPECT_NEAR(weight / 100, 1.0, 0.05);
  EXPECT_NEAR(up / 100, 1.0, 0.05);
}

TEST(SensorInputs, NetsOf24And27InputsWalkAndTeachersLabelInTheirLayout) {
  const std::string dir = test_support::temp_dir();
  for (int inputs : {24, 27}) {
    const std::string net = dir + "/n" + std::to_string(inputs) + ".net";
    ASSERT_EQ(run(tool_path("elman-net") + " --inputs " + std::to_string(inputs) + " --hidden 5 --outputs 12 -o " +
                  net).exit_code,
              0);
    const auto r = run(tool_path("ode-runner") + " --net " + net + " --duration 2 --imu-noise 1 --label-patterns " +
                       dir + "/l.pat --summary " + dir + "/s.tsv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_set(dir + "/l.pat").input_units, inputs);
  }
  const auto teacher = run(tool_path("ode-runner") + " --controller reflex --duration 2 --label-sensors contact "
                           "--label-patterns " + dir + "/t.pat");
  ASSERT_EQ(teacher.exit_code, 0) << teacher.err;
  EXPECT_EQ(read_set(dir + "/t.pat").input_units, 24);
}

TEST(SensorInputs, BadSensorOptionsAreRefusedWithOneLine) {
  const std::string dir = test_support::temp_dir();
  const struct {
    std::string command, message;
  } cases[] = {
      {tool_path("ode-teacher") + " --patterns 10 --imu --sensors accel -o " + dir + "/x.pat",
       "--imu and --sensors together"},
      {tool_path("ode-teacher") + " --patterns 10 --sensors angles -o " + dir + "/x.pat",
       "--sensors: no gait input layout ends at \"angles\" (bumpers, imu, contact or accel)"},
      {tool_path("ode-runner") + " --duration 1 --label-imu --label-sensors imu --label-patterns " + dir + "/x.pat",
       "--label-imu and --label-sensors together"},
      {tool_path("ode-runner") + " --duration 1 --label-sensors sonar --label-patterns " + dir + "/x.pat",
       "label sensors: no gait input layout ends at \"sonar\" (bumpers, imu, contact or accel)"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.command);
    EXPECT_EQ(r.exit_code, 1) << c.command << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_NE(run("test -e " + dir + "/x.pat").exit_code, 0);
}

}  // namespace

// The data of imitation learning from walks: DART (the teacher's targets plus
// command noise executed, its clean targets written) and DAgger (a net walks,
// the teacher labels every visited state, the patterns grow by them), on
// short walks through the library and the tools.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formats/pattern_file.h"
#include "lib/control/trials.h"
#include "lib/nets/files.h"
#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

snns::PatternSet read_patterns(const std::string& path) {
  return snns::read_pattern_file(test_support::read_file(path), path);
}

// A net that walks: the paper's protocol on 150 s of the teacher (seed 1
// walks from 100 cycles on, shared/robot/SNNS-ON-TEACHER.md), trained once.
class Dagger : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new std::string(test_support::temp_dir());
    const std::string d = *dir;
    const auto r = run(tool_path("ode-teacher") + " --patterns 3000 -o " + d + "/learn.pat 2>/dev/null && " +
                       tool_path("elman-net") + " --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH " +
                       "--output-act Act_IdentityPlusBias -o " + d + "/untrained.net && " + tool_path("elman-train") +
                       " --net " + d + "/untrained.net --patterns " + d + "/learn.pat --learn-func JE_Rprop " +
                       "--learn-params 0.001 0.01 5 0 --init-func JE_Weights --init-params 0.0001 -0.0001 0 1 0.2 " +
                       "--seed 1 --cycles 300 -o " + d + "/walker.net --quiet");
    trained = r.exit_code == 0;
  }
  static std::string net() { return *dir + "/walker.net"; }
  static std::string* dir;
  static bool trained;
};
std::string* Dagger::dir = nullptr;
bool Dagger::trained = false;

// The open-loop teacher's label depends only on the gait clock, so the
// labels of a disturbed walk are exactly the undisturbed walk's outputs.
TEST(Dart, TheTeachersLabelsOfANoisyWalkAreItsCleanTargetsForEachStep) {
  const std::string dir = test_support::temp_dir();
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 200 -o " + dir + "/clean.pat 2>/dev/null").exit_code, 0);
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 200 --command-noise 2 --push 3@4 -o " + dir +
                "/dart.pat 2>/dev/null")
                .exit_code,
            0);
  const snns::PatternSet clean = read_patterns(dir + "/clean.pat"), dart = read_patterns(dir + "/dart.pat");
  ASSERT_EQ(clean.patterns.size(), 200u);
  ASSERT_EQ(dart.patterns.size(), 200u);
  int inputs_moved = 0;
  for (std::size_t p = 0; p < 200; ++p) {
    EXPECT_EQ(dart.patterns[p].output, clean.patterns[p].output) << p;
    inputs_moved += dart.patterns[p].input != clean.patterns[p].input;
  }
  EXPECT_GT(inputs_moved, 190) << "the noise moved the robot off the teacher's path";
  // ode-runner's label patterns of the same walk are ode-teacher's, byte for byte.
  ASSERT_EQ(run(tool_path("ode-runner") + " --controller ellipse --duration 10 --command-noise 2 --push 3@4 "
                "--label-patterns " + dir + "/runner.pat 2>/dev/null")
                .exit_code,
            0);
  EXPECT_EQ(test_support::without_timestamps(test_support::read_file(dir + "/runner.pat")),
            test_support::without_timestamps(test_support::read_file(dir + "/dart.pat")));
}

TEST_F(Dagger, ANetsWalkIsUnchangedByLabellingAndEveryStepGetsTheTeachersLabel) {
  ASSERT_TRUE(trained);
  const std::string path = net();
  control::WalkSetup setup;
  setup.run.control_steps = 120;
  setup.disturbances.push_impulse = 4;
  setup.disturbances.push_time = 2;
  const std::vector<control::GaitNet> nets{
      {"net", nets::load_net(test_support::read_file(path), path).net, nullptr}};
  const std::vector<control::TrialSpec> specs{{control::ControllerKind::Net, 0, 0, 3}};
  control::TrialOptions plain, labelled;
  plain.context_init = labelled.context_init = 0.2f;
  labelled.label_patterns = true;
  control::TrialResult a = control::run_trials(setup, nets, specs, plain).front();
  control::TrialResult b = control::run_trials(setup, nets, specs, labelled).front();
  a.summary.wall_seconds = b.summary.wall_seconds = 0;
  EXPECT_EQ(robot::summary_tsv_row(a.summary), robot::summary_tsv_row(b.summary));
  EXPECT_FALSE(a.summary.fell);
  EXPECT_TRUE(a.patterns.empty());
  EXPECT_EQ(b.patterns.size(), 120u);
  // The open-loop teacher answers by the clock: the labels are the outputs of
  // its own walk's patterns (the IK is warm-started along the same calls).
  const control::TrialResult own =
      control::run_trials(setup, {}, {{control::ControllerKind::Teacher, -1, 0, 3}}, labelled).front();
  ASSERT_EQ(own.patterns.size(), 120u);
  int own_states = 0;
  for (std::size_t c = 0; c < b.patterns.size(); ++c) {
    EXPECT_EQ(b.patterns[c].output, own.patterns[c].output) << c;
    own_states += b.patterns[c].input != own.patterns[c].input;
  }
  EXPECT_GT(own_states, 110) << "the states are the net's, not the teacher's (both start from the same pose)";
  // A reflex-labelled walk of a net is the same walk, with labels that react to it.
  labelled.labeller = control::ControllerKind::Reflex;
  const control::TrialResult r = control::run_trials(setup, nets, specs, labelled).front();
  EXPECT_EQ(r.summary.distance, a.summary.distance);
  ASSERT_EQ(r.patterns.size(), b.patterns.size());
  int differ = 0;
  for (std::size_t c = 0; c < r.patterns.size(); ++c) differ += r.patterns[c].output != b.patterns[c].output;
  EXPECT_GT(differ, 0);
}

TEST_F(Dagger, ARoundGrowsThePatternFileByTheLabelledWalks) {
  ASSERT_TRUE(trained);
  const std::string dir = test_support::temp_dir();
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 100 -o " + dir + "/d0.pat 2>/dev/null").exit_code, 0);
  const auto walk = run(tool_path("ode-runner") + " " + net() + " --duration 3 --trials 2 --beta 0.5 " +
                        "--context-init 0.2 --summary " + dir + "/walks.tsv --label-patterns " + dir + "/v1.pat");
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  ASSERT_EQ(run(tool_path("snns-fmt") + " --concat " + dir + "/d0.pat " + dir + "/v1.pat -o " + dir + "/d1.pat")
                .exit_code,
            0);
  const snns::PatternSet d0 = read_patterns(dir + "/d0.pat"), v1 = read_patterns(dir + "/v1.pat"),
                         d1 = read_patterns(dir + "/d1.pat");
  EXPECT_EQ(v1.patterns.size(), 120u) << "2 walks of 60 steps, neither fell";
  ASSERT_EQ(d1.patterns.size(), d0.patterns.size() + v1.patterns.size());
  for (std::size_t p = 0; p < d0.patterns.size(); ++p) EXPECT_EQ(d1.patterns[p].input, d0.patterns[p].input);
  for (std::size_t p = 0; p < v1.patterns.size(); ++p)
    EXPECT_EQ(d1.patterns[d0.patterns.size() + p].output, v1.patterns[p].output);
  // Patterns of different shapes are refused with one line naming the file.
  ASSERT_EQ(run(tool_path("ode-teacher") + " --patterns 10 --imu -o " + dir + "/imu.pat 2>/dev/null").exit_code, 0);
  const auto bad = run(tool_path("snns-fmt") + " --concat " + dir + "/d0.pat " + dir + "/imu.pat -o " + dir + "/x.pat");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("imu.pat: 20 inputs and 12 outputs, but"), std::string::npos) << bad.err;
  EXPECT_NE(run("test -e " + dir + "/x.pat").exit_code, 0);
}

}  // namespace

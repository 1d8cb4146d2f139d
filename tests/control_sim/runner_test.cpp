// ode-runner closed loop: the ellipse controller walks exactly as the teacher
// does, trials are reproducible per seed and independent of threading, and
// bad nets are refused with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "lib/control/trials.h"
#include "support/test_support.h"

namespace {

using test_support::run;
using test_support::tool_path;

// The value of `column` in the first data row of a TSV text.
std::string tsv_value(const std::string& tsv, const std::string& column) {
  std::istringstream in(tsv);
  std::string header, row, cell;
  std::getline(in, header);
  std::getline(in, row);
  std::istringstream h(header), r(row);
  while (std::getline(h, cell, '\t')) {
    std::string value;
    std::getline(r, value, '\t');
    if (cell == column) return value;
  }
  return "missing " + column;
}

// Every row's value of `name` in a TSV file.
std::vector<std::string> column(const std::string& path, const std::string& name) {
  std::istringstream in(test_support::read_file(path));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, '\t'); ++i)
    if (cell == name) index = i;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, '\t'); ++i)
      if (i == index) values.push_back(cell);
  }
  return values;
}

control::WalkSetup short_setup(double seconds) {
  control::WalkSetup setup;
  setup.run.control_steps = static_cast<long>(seconds / setup.run.control_step);
  return setup;
}

TEST(OdeRunner, EllipseControllerReproducesTheTeachersWalk) {
  const std::string dir = test_support::temp_dir();
  const auto teacher = run(tool_path("ode-teacher") + " --patterns 300 -o " + dir + "/learn.pat --summary - --x0 2");
  std::filesystem::remove_all(dir);
  const auto runner = run(tool_path("ode-runner") + " --controller ellipse --duration 15 --summary - --x0 2");
  ASSERT_EQ(teacher.exit_code, 0) << teacher.err;
  ASSERT_EQ(runner.exit_code, 0) << runner.err;
  for (const char* column : {"distance_m", "lateral_drift_m", "max_roll_deg", "fell", "duty_fl"})
    EXPECT_EQ(tsv_value(teacher.out, column), tsv_value(runner.out, column)) << column;
  EXPECT_GT(std::stod(tsv_value(runner.out, "distance_m")), 1.0);
  EXPECT_EQ(tsv_value(runner.out, "controller"), "ellipse");
}

TEST(Trials, DisturbancesAreReproducibleForASeedAndIndependentOfThreads) {
  control::WalkSetup setup = short_setup(12);
  setup.disturbances.floor_roughness = 0.01;
  setup.disturbances.push_impulse = 4.0;  // at a time drawn from each trial's seed
  std::vector<control::TrialSpec> specs;
  for (std::uint64_t seed : {3, 3, 4}) specs.push_back({control::ControllerKind::Teacher, -1, 0, seed});
  control::TrialOptions options;
  options.threads = 1;
  const auto serial = control::run_trials(setup, {}, specs, options);
  options.threads = 3;
  const auto parallel = control::run_trials(setup, {}, specs, options);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(control::trials_tsv_row(serial[i]).substr(0, 40), control::trials_tsv_row(parallel[i]).substr(0, 40));
    EXPECT_EQ(serial[i].summary.distance, parallel[i].summary.distance);
  }
  EXPECT_EQ(serial[0].summary.distance, serial[1].summary.distance);
  EXPECT_EQ(serial[0].push_time, serial[1].push_time);
  EXPECT_NE(serial[0].push_time, serial[2].push_time);  // the seed draws the push time
  EXPECT_NE(serial[0].summary.distance, serial[2].summary.distance);  // and the floor
  EXPECT_GE(serial[0].push_time, 3.0);
  EXPECT_LE(serial[0].push_time, 9.0);
}

// The terrain columns' walks (a drawn flight, drawn kicks, the terrain
// teacher) are the same walks whatever the number of threads.
TEST(Trials, TerrainWalksAreIndependentOfThreads) {
  control::WalkSetup setup = short_setup(20);
  setup.disturbances.stairs.rise = 0.04;
  setup.disturbances.kick_speed = 0.5;
  setup.disturbances.kick_every = 5;
  std::vector<control::TrialSpec> specs;
  for (std::uint64_t seed : {5, 6, 7})
    for (auto kind : {control::ControllerKind::Terrain, control::ControllerKind::Reflex})
      specs.push_back({kind, -1, 0, seed});
  control::TrialOptions options;
  options.record = true;
  options.threads = 1;
  const auto serial = control::run_trials(setup, {}, specs, options);
  options.threads = 2;
  const auto parallel = control::run_trials(setup, {}, specs, options);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(serial[i].trajectory, parallel[i].trajectory) << i;
    EXPECT_EQ(serial[i].floor, parallel[i].floor) << i;
    EXPECT_EQ(serial[i].summary.kicks.size(), 3u) << i;
  }
  EXPECT_NE(serial[0].floor, serial[2].floor);  // the seed moves the flight
}

TEST(OdeRunner, RefusesANetOfTheWrongShapeWithOneLine) {
  const std::string dir = test_support::temp_dir();
  ASSERT_EQ(run(tool_path("elman-net") + " --inputs 2 --hidden 3 --outputs 1 -o " + dir + "/small.net").exit_code, 0);
  const auto r = run(tool_path("ode-runner") + " --net " + dir + "/small.net --duration 1 --summary " + dir + "/s.tsv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("small.net: a gait net needs 12 outputs, this one has 1"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(run("test -e " + dir + "/s.tsv").exit_code, 0);
  ASSERT_EQ(run(tool_path("elman-net") + " --inputs 17 --hidden 3 --outputs 12 -o " + dir + "/wide.net").exit_code, 0);
  const auto wide = run(tool_path("ode-runner") + " --net " + dir + "/wide.net --duration 1");
  EXPECT_EQ(wide.exit_code, 1);
  EXPECT_NE(wide.err.find("wide.net: a gait net needs 16 (angles, bumpers) or 20 (angles, bumpers, imu) or 24 "
                          "(angles, bumpers, imu, contact) or 27 (angles, bumpers, imu, contact, accel) inputs, "
                          "this one has 17"),
            std::string::npos)
      << wide.err;
  const auto bad = run(tool_path("ode-runner") + " --net " + dir + "/missing.net");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("missing.net"), std::string::npos);
}

TEST(OdeRunner, UntrainedNetWalksWithoutCrashingAndIsNotAWalker) {
  const std::string dir = test_support::temp_dir();
  ASSERT_EQ(run(tool_path("elman-net") + " --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH "
                "--output-act Act_IdentityPlusBias -o " + dir + "/zero.net").exit_code, 0);
  const auto r = run(tool_path("ode-runner") + " " + dir + "/zero.net --duration 8 --summary -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(std::stod(tsv_value(r.out, "distance_m")), 0.2);  // all-zero net: targets fixed, no walk
  EXPECT_NE(r.err.find("does not walk"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(Trials, ReportEachFinishedTrialOnceInOrder) {
  std::vector<control::TrialSpec> specs;
  for (std::uint64_t seed : {1, 2, 3}) specs.push_back({control::ControllerKind::Teacher, -1, 0, seed});
  control::TrialOptions options;
  options.threads = 2;
  std::vector<std::size_t> calls;
  options.on_trial_done = [&calls](std::size_t done) { calls.push_back(done); };
  control::run_trials(short_setup(0.5), {}, specs, options);
  EXPECT_EQ(calls, (std::vector<std::size_t>{1, 2, 3}));
}

// On a terminal (script(1) gives the tool one) stderr shows the walks done
// in place; into a pipe it writes exactly the table, no progress.
TEST(OdeRunner, ShowsProgressOnlyOnATerminal) {
  const std::string dir = test_support::temp_dir();
  const std::string command = tool_path("ode-runner") + " --trials 3 --duration 0.5 --threads 1";
  const auto tty = run("script -qec '" + command + " 2>&1' " + dir + "/typescript");
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  for (const char* text : {"\rwalks 0/3\r", "\rwalks 1/3, about ", "\rwalks 3/3"})
    EXPECT_NE(tty.out.find(text), std::string::npos) << text << " in " << tty.out;
  const auto piped = run(command);
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find("walks 0/3"), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.rfind("controller ", 0), 0u) << piped.err;  // the table comes first
  std::filesystem::remove_all(dir);
}

// Sizes a new user might try are one line at once, not an allocation failure
// or a walk that never ends.
TEST(OdeRunner, SizesBeyondWhatARunTakesAreOneLineAtOnce) {
  for (const char* args : {"--trials 100000000", "--duration 1e308", "--duration 10000 --trials 100 --label-patterns /dev/null"}) {
    const auto r = run(tool_path("ode-runner") + " --controller ellipse " + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("than one run takes"), std::string::npos) << args << ": " << r.err;
  }
  const auto teacher = run(tool_path("ode-teacher") + " --patterns 99999999999 -o /dev/null");
  EXPECT_EQ(teacher.exit_code, 1);
  EXPECT_NE(teacher.err.find("--patterns 99999999999 is more than one walk keeps"), std::string::npos) << teacher.err;
}

// --condition LABEL walks exactly as that condition's own flags do, and two
// conditions give one trial list, condition by condition.
TEST(OdeRunner, NamedConditionsWalkAsTheirFlagsAndMixInOneList) {
  const std::string dir = test_support::temp_dir();
  auto walk = [&](const std::string& args, const std::string& file) {
    const auto r = run(tool_path("ode-runner") + " --controller ellipse --trials 2 --duration 3 --threads 1 " + args +
                       " --summary " + dir + "/" + file);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    return column(dir + "/" + file, "distance_m");
  };
  const auto pushed = walk("--push 5", "a.tsv");
  const auto rough = walk("--floor-roughness 0.005", "b.tsv");
  const auto mixed = walk("--condition 'push 5 N s' --condition 'rough floor 5 mm'", "c.tsv");
  std::vector<std::string> both = pushed;
  both.insert(both.end(), rough.begin(), rough.end());
  EXPECT_EQ(mixed, both);
  EXPECT_EQ(walk("--condition 'push 5 N s'", "d.tsv"), pushed);
  const auto labels = run(tool_path("ode-runner") + " --list-conditions");
  EXPECT_EQ(labels.out.rfind("none\npush 3 N s\n", 0), 0u) << labels.out;
  const auto bad = run(tool_path("ode-runner") + " --condition 'push 9 N s'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("no condition \"push 9 N s\""), std::string::npos) << bad.err;
}

}  // namespace

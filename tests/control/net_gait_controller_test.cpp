// The net gait controller on tiny nets built here: inputs scaled as ode-teacher
// writes them, one JE_Order step per control step with the contexts carried
// over, outputs unscaled and clamped to the joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lib/control/net_gait_controller.h"
#include "lib/control/phase_alignment.h"

namespace {

using snns::Link;
using snns::NetworkFile;
using snns::Unit;
using snns::UnitRole;

Unit unit(UnitRole role, const char* act_func, float act = 0) {
  Unit u;
  u.role = role;
  u.act_func = act_func;
  u.out_func = "Out_Identity";
  u.act = u.initial_act = act;
  return u;
}

// 16 inputs; output k copies input k (k = 2..12); output 1 reads hidden
// unit h, and h = input 1 + context, the context copying h after each step.
// So output 1 accumulates: at step n it is n·in1 + (the context's start).
NetworkFile accumulator_net(float context_act) {
  NetworkFile f;
  f.learning_function = "JE_Rprop";
  f.update_function = "JE_Order";
  for (int i = 0; i < 16; ++i) f.units.push_back(unit(UnitRole::Input, "Act_Identity"));  // units 1..16
  Unit h = unit(UnitRole::Hidden, "Act_Identity");                                          // unit 17
  h.links = {Link{1, 1.0f}, Link{30, 1.0f}};
  f.units.push_back(h);
  Unit out1 = unit(UnitRole::Output, "Act_Identity");  // unit 18
  out1.links = {Link{17, 1.0f}};
  f.units.push_back(out1);
  for (int k = 2; k <= 12; ++k) {  // units 19..29
    Unit o = unit(UnitRole::Output, "Act_Identity");
    o.links = {Link{k, 1.0f}};
    f.units.push_back(o);
  }
  Unit context = unit(UnitRole::SpecialHidden, "Act_Identity", context_act);  // unit 30
  context.links = {Link{17, 1.0f}};
  f.units.push_back(context);
  return f;
}

struct Fixture {
  robot::RobotModel model;
  control::GaitIo io{model, 0.1};
};

robot::Observation observation(const robot::Angles& angles) {
  robot::Observation obs;
  obs.angles = angles;
  obs.bumpers = {true, false, false, true};
  return obs;
}

TEST(NetGaitController, CopyingNetReturnsTheMeasuredAnglesAndClampsToTheLimits) {
  Fixture fx;
  const nets::Network net = nets::Network::from_file(accumulator_net(0.0f), "copy");
  control::NetGaitControllerOptions options;
  options.context_init = 0.0f;
  control::NetGaitController controller(net, fx.io, options);
  robot::Angles angles{};
  for (int j = 0; j < robot::kJoints; ++j) {
    const robot::Range r = fx.model.limit(j / 3, j % 3);
    angles[j] = r.lo + 0.3 * (r.hi - r.lo);
  }
  angles[0] = 0;  // output 1 gets 0 + context 0
  const robot::Angles first = controller.targets(observation(angles));
  for (int j = 1; j < robot::kJoints; ++j) EXPECT_NEAR(first[j], angles[j], 1e-5) << j;
  // Past the limit (inside the scaling margin) the target is clamped.
  robot::Angles beyond = angles;
  const robot::Range knee = fx.model.limit(robot::FR, 1);
  beyond[robot::joint_index(robot::FR, 1)] = knee.hi + 0.05 * (knee.hi - knee.lo);
  const robot::Angles clamped = controller.targets(observation(beyond));
  EXPECT_DOUBLE_EQ(clamped[robot::joint_index(robot::FR, 1)], knee.hi);
}

TEST(NetGaitController, ContextsCarryOverFromStepToStep) {
  Fixture fx;
  const nets::Network net = nets::Network::from_file(accumulator_net(0.25f), "acc");
  robot::Angles angles{};
  const robot::Range hip = fx.model.limit(robot::FL, 0);
  const robot::Range span = fx.io.span(0);
  const double mid = (span.lo + span.hi) / 2, unit_angle = (span.hi - span.lo) / 2;
  angles[0] = mid + 0.1 * unit_angle;  // input 1 = 0.1
  for (int j = 1; j < robot::kJoints; ++j) angles[j] = fx.model.limit(j / 3, j % 3).lo;
  // From the file's context activation 0.25: output 1 = 0.35, 0.45, 0.55.
  control::NetGaitController from_file(net, fx.io, {});
  for (int n = 1; n <= 3; ++n) {
    const double unit_out = 0.25 + 0.1 * n;
    const double expected = std::min(hip.hi, mid + unit_out * unit_angle);
    EXPECT_NEAR(from_file.targets(observation(angles))[0], expected, 1e-5) << n;
  }
  // From a given value instead (the paper's 0.2): 0.3 first.
  control::NetGaitControllerOptions options;
  options.context_init = 0.2f;
  control::NetGaitController from_value(net, fx.io, options);
  EXPECT_NEAR(from_value.targets(observation(angles))[0], mid + 0.3 * unit_angle, 1e-5);
}

TEST(NetGaitController, NonFiniteOutputsStopTheWalk) {
  Fixture fx;
  NetworkFile f = accumulator_net(0.0f);
  f.units[17].bias = NAN;  // output 1
  f.units[17].act_func = "Act_IdentityPlusBias";
  const nets::Network net = nets::Network::from_file(f, "nan");
  control::NetGaitController controller(net, fx.io, {});
  EXPECT_THROW(controller.targets(observation({})), std::runtime_error);
}

TEST(NetGaitController, RefusesNetsThatAreNot16By12) {
  const nets::Network net = nets::Network::from_file(accumulator_net(0.0f), "ok");
  EXPECT_NO_THROW(control::check_gait_net(net, "ok"));
  NetworkFile g = accumulator_net(0.0f);
  g.units.erase(g.units.begin() + 28);  // output unit 29: 11 outputs left, the context is now unit 29
  g.units[16].links = {Link{1, 1.0f}, Link{29, 1.0f}};
  const nets::Network small = nets::Network::from_file(g, "small");
  EXPECT_THROW(control::check_gait_net(small, "small"), std::invalid_argument);
  Fixture fx;
  EXPECT_THROW(control::NetGaitController(small, fx.io, {}), std::invalid_argument);
}

TEST(PhaseAlignment, AShiftedCopyOfTheTeacherHasNoError) {
  std::vector<robot::Angles> cycle(8);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < robot::kJoints; ++j) cycle[k][j] = std::sin(2 * M_PI * k / 8 + j);
  std::vector<robot::Angles> targets;
  for (int k = 0; k < 24; ++k) targets.push_back(cycle[(k + 3) % 8]);
  const control::PhaseRms rms = control::phase_aligned_rms(cycle, targets);
  EXPECT_EQ(rms.windows, 3);
  EXPECT_NEAR(rms.all_deg, 0, 1e-12);
}

TEST(PhaseAlignment, AConstantOffsetIsMeasuredPerJointKind) {
  std::vector<robot::Angles> cycle(4);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < robot::kJoints; ++j) cycle[k][j] = k;  // distinct phases
  std::vector<robot::Angles> targets(cycle);
  for (robot::Angles& a : targets)
    for (int j = 0; j < robot::kJoints; ++j) a[j] += (j % 3 == 1) ? robot::rad(2) : 0;  // knees 2° off
  const control::PhaseRms rms = control::phase_aligned_rms(cycle, targets);
  EXPECT_NEAR(rms.joint_deg[0], 0, 1e-9);
  EXPECT_NEAR(rms.joint_deg[1], 2, 1e-9);
  EXPECT_NEAR(rms.joint_deg[2], 0, 1e-9);
  EXPECT_EQ(control::phase_aligned_rms(cycle, {}).windows, 0);
}

}  // namespace

// What a walk request may combine, checked before anything walks: one line
// naming the value, and sizes bounded so that no run grows without end.
#include "lib/control/walk_request.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using control::RequestError;
using control::WalkRequest;

std::string refusal(const WalkRequest& r) {
  try {
    r.validate();
  } catch (const RequestError& e) {
    return e.what();
  }
  return "";
}

WalkRequest net_request() {
  WalkRequest r;
  r.nets = {{"a.net", ""}, {"b.net", ""}};
  return r;
}

TEST(WalkRequest, TheDefaultsAreTheTeachersSingleWalk) {
  const WalkRequest r;
  EXPECT_EQ(refusal(r), "");
  EXPECT_EQ(r.walks(), 1);
  WalkRequest sweep = net_request();
  sweep.trials = 3;
  sweep.conditions = {"none", "push 5 N s"};
  EXPECT_EQ(refusal(sweep), "");
  EXPECT_EQ(sweep.walks(), 2 * 2 * 3);
}

TEST(WalkRequest, ControllersAndTheirFiles) {
  WalkRequest r;
  r.controller = "robot";
  EXPECT_EQ(refusal(r), "no controller \"robot\" (net, plugin, ellipse, reflex or terrain)");
  r.controller = "net";
  EXPECT_EQ(refusal(r), "a net controller needs net files");
  r = net_request();
  r.controller = "reflex";
  EXPECT_EQ(refusal(r), "net files walk only as the net controller, not reflex");
  r = WalkRequest();
  r.plugins = {"gait.so"};
  r.context_init = 0.2f;
  EXPECT_NE(refusal(r).find("plugins: they start from the contexts they were exported with"), std::string::npos);
}

TEST(WalkRequest, SizesAndDurationsAreBounded) {
  WalkRequest r;
  r.trials = 100000000;
  EXPECT_EQ(refusal(r), "100000000 walks are more than one run takes (100000): split them into several runs");
  r = WalkRequest();
  r.trials = 0;
  EXPECT_EQ(refusal(r), "the trials must be at least 1, not 0");
  r = WalkRequest();
  r.duration = 1e308;
  EXPECT_EQ(refusal(r), "a walk of 1e+308 s is longer than one run takes (100000 s)");
  r.duration = -1;
  EXPECT_EQ(refusal(r), "the walk's duration must be positive, not -1 s");
  r = WalkRequest();
  r.duration = 10000;
  r.trials = 100;
  r.label_patterns = true;
  EXPECT_NE(refusal(r).find("label patterns are more than one run takes (1000000)"), std::string::npos);
}

TEST(WalkRequest, LabellingMixingAndConditions) {
  WalkRequest r;
  r.labeller = "reflex";
  EXPECT_EQ(refusal(r), "a teacher's walk is labelled by itself, not by reflex");
  r = net_request();
  r.beta = 0.5;
  EXPECT_EQ(refusal(r), "beta mixes the teacher into labelled walks only");
  r.label_patterns = true;
  EXPECT_EQ(refusal(r), "");
  r.beta = 2;
  EXPECT_EQ(refusal(r), "beta must be in [0, 1], not 2");
  r = net_request();
  r.label_sensors = "imu";
  EXPECT_EQ(refusal(r), "the imu group is for a teacher's patterns: a net's follow its input count");
  r = WalkRequest();
  r.label_sensors = "angles";
  EXPECT_EQ(refusal(r), "label sensors: no gait input layout ends at \"angles\" (bumpers, imu, contact or accel)");
  r.label_sensors = "accel";
  EXPECT_EQ(refusal(r), "");
  r = WalkRequest();
  r.conditions = {"push 9 N s"};
  EXPECT_EQ(refusal(r), "no condition \"push 9 N s\"");
  r.conditions = {"none"};
  r.setup.disturbances.payload = 3;
  EXPECT_EQ(refusal(r), "conditions and disturbances of the setup together: a condition is the whole disturbance");
  r = WalkRequest();
  r.record = true;
  r.trials = 2;
  EXPECT_EQ(refusal(r), "a recorded trajectory needs a single walk (one controller, one trial)");
}

}  // namespace

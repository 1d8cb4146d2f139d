// ExpertRollout, the data collection of DART and DAgger, on scripted
// controllers: the label is always the expert's answer, what is executed is
// the expert's or the learner's by beta, plus seeded command noise.
#include "lib/control/rollout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using robot::Angles;
using robot::Observation;

// Answers a constant per call and counts its calls.
class Constant : public robot::GaitController {
 public:
  explicit Constant(double value) : value_(value) {}
  Angles targets(const Observation&) override {
    ++calls;
    Angles a{};
    a.fill(value_ + calls);
    return a;
  }
  int calls = 0;

 private:
  double value_;
};

TEST(ExpertRollout, WithoutALearnerTheExpertIsExecutedAndIsTheLabel) {
  Constant expert(10);
  control::ExpertRollout rollout(expert, nullptr, {});
  const Angles a = rollout.targets(Observation{});
  EXPECT_EQ(a[0], 11);
  EXPECT_EQ(rollout.label()[5], 11);
  EXPECT_EQ(expert.calls, 1);
}

TEST(ExpertRollout, BetaChoosesPerStepAndBothAnswerEveryStep) {
  for (double beta : {0.0, 0.3, 1.0}) {
    Constant expert(100), learner(200);
    control::RolloutOptions o;
    o.beta = beta;
    o.seed = 7;
    control::ExpertRollout rollout(expert, &learner, o);
    int from_expert = 0;
    const int steps = 2000;
    for (int i = 0; i < steps; ++i) {
      const Angles a = rollout.targets(Observation{});
      EXPECT_EQ(rollout.label()[0], 100 + i + 1);  // the expert's answer, executed or not
      if (a[0] == 100 + i + 1) {
        ++from_expert;
      } else {
        EXPECT_EQ(a[0], 200 + i + 1);
      }
    }
    EXPECT_EQ(expert.calls, steps);
    EXPECT_EQ(learner.calls, steps);
    if (beta == 0) {
      EXPECT_EQ(from_expert, 0);
    } else if (beta == 1) {
      EXPECT_EQ(from_expert, steps);
    } else {
      EXPECT_NEAR(from_expert / double(steps), 0.3, 0.04);
    }
  }
}

TEST(ExpertRollout, CommandNoiseIsSeededGaussianOnTheExecutedTargetsOnly) {
  auto run = [](std::uint64_t seed) {
    Constant expert(0);
    control::RolloutOptions o;
    o.command_noise_deg = 2;
    o.seed = seed;
    control::ExpertRollout rollout(expert, nullptr, o);
    std::vector<double> noise;
    for (int i = 0; i < 500; ++i) {
      const Angles a = rollout.targets(Observation{});
      for (int j = 0; j < robot::kJoints; ++j) {
        EXPECT_EQ(rollout.label()[j], i + 1);
        noise.push_back(a[j] - (i + 1));
      }
    }
    return noise;
  };
  const std::vector<double> a = run(3), again = run(3), other = run(4);
  EXPECT_EQ(a, again);
  EXPECT_NE(a, other);
  double sum = 0, squares = 0;
  for (double x : a) sum += x, squares += x * x;
  const double mean = sum / a.size(), sd = std::sqrt(squares / a.size() - mean * mean);
  EXPECT_NEAR(sd, robot::rad(2), robot::rad(2) * 0.05);
  EXPECT_NEAR(mean, 0, robot::rad(2) * 0.05);
}

TEST(ExpertRollout, RefusesBadOptions) {
  Constant expert(0), learner(0);
  control::RolloutOptions o;
  o.beta = 1.5;
  EXPECT_THROW(control::ExpertRollout(expert, &learner, o), std::invalid_argument);
  o.beta = 0.5;
  EXPECT_THROW(control::ExpertRollout(expert, nullptr, o), std::invalid_argument);
  o.beta = 1;
  o.command_noise_deg = -1;
  EXPECT_THROW(control::ExpertRollout(expert, nullptr, o), std::invalid_argument);
}

}  // namespace

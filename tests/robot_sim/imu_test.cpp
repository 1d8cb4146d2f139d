// The body IMU in every observation: its rates are the derivatives of its
// angles, with the same signs (checked on a pushed walk, where both move).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace {

using namespace robot;

// The IMU after every physics step and at every control step.
class ImuLog : public WalkObserver {
 public:
  void physics_step(const Simulation& sim, const Angles&) override { imus.push_back(body_imu(sim)); }
  void control_step(const Observation&, const Angles&, const Simulation& sim) override {
    at_control.push_back(body_imu(sim));
  }
  std::vector<Imu> imus, at_control;
};

// The teacher's walk of `steps` control steps, pushed by 4 N·s at `push` s.
RunOptions pushed_walk(const Teacher& teacher, long steps, double push) {
  RunOptions o;
  o.control_steps = steps;
  o.start_pose = teacher.start_pose();
  o.simulation.pushes = {{push, 4.0}};
  return o;
}

TEST(Imu, RatesIntegrateToTheAngles) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o = pushed_walk(teacher, 40, 0.5);
  // The trapezoid rule's error grows with h²: 2 mrad holds at 5 ms (at the
  // default 10 ms the push's step alone makes 3.3 mrad).
  o.simulation.physics_step = 0.005;
  ImuLog log;
  run_walk(m, o, teacher, &log);
  const double h = o.simulation.physics_step;
  double roll = log.imus.front().roll, pitch = log.imus.front().pitch, roll_swing = 0, pitch_swing = 0;
  for (std::size_t i = 1; i < log.imus.size(); ++i) {
    // Trapezoid rule over one physics step.
    roll += h * (log.imus[i - 1].roll_rate + log.imus[i].roll_rate) / 2;
    pitch += h * (log.imus[i - 1].pitch_rate + log.imus[i].pitch_rate) / 2;
    roll_swing = std::max(roll_swing, std::abs(log.imus[i].roll));
    pitch_swing = std::max(pitch_swing, std::abs(log.imus[i].pitch));
    ASSERT_NEAR(roll, log.imus[i].roll, 2e-3) << i;
    ASSERT_NEAR(pitch, log.imus[i].pitch, 2e-3) << i;
  }
  EXPECT_GT(roll_swing, rad(2));  // the push rolled it: the check is not of zeros
  EXPECT_GT(pitch_swing, rad(0.2));
}

class Seen : public GaitController {
 public:
  explicit Seen(Teacher& t) : teacher_(t) {}
  Angles targets(const Observation& obs) override {
    imus.push_back(obs.imu);
    return teacher_.targets(obs);
  }
  std::vector<Imu> imus;

 private:
  Teacher& teacher_;
};

TEST(Imu, TheControllerSeesTheReadingOfItsControlStep) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  Seen seen(teacher);
  ImuLog log;
  run_walk(m, pushed_walk(teacher, 20, 0.2), seen, &log);
  ASSERT_EQ(seen.imus.size(), 20u);
  for (std::size_t i = 0; i < seen.imus.size(); ++i) {
    EXPECT_EQ(seen.imus[i].roll, log.at_control[i].roll);
    EXPECT_EQ(seen.imus[i].pitch_rate, log.at_control[i].pitch_rate);
  }
  EXPECT_NE(seen.imus.back().roll, 0);
}

}  // namespace

// The simulation's paw force sensors and accelerometer: a robot standing
// still carries its weight on its four paws and reads gravity up in its own
// axes; in a walk a paw without contact reads no force, and every
// observation carries the readings of its control step.
#include "lib/robot/simulation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace {

using namespace robot;

// Holds the start pose: the robot stands.
class Stand : public GaitController {
 public:
  explicit Stand(const Angles& pose) : pose_(pose) {}
  Angles targets(const Observation& obs) override {
    seen.push_back(obs);
    return pose_;
  }
  std::vector<Observation> seen;

 private:
  Angles pose_;
};

// The readings at every control step, from the simulation itself.
struct Reading {
  PawForces forces;
  Bumpers bumpers;
  std::array<double, 3> acceleration;
};
class SensorLog : public WalkObserver {
 public:
  void control_step(const Observation&, const Angles&, const Simulation& sim) override {
    at_control.push_back({sim.paw_forces(), sim.bumpers(), sim.accelerometer()});
  }
  void physics_step(const Simulation& sim, const Angles&) override {
    every_step.push_back({sim.paw_forces(), sim.bumpers(), sim.accelerometer()});
  }
  std::vector<Reading> at_control, every_step;
};

double sum(const PawForces& f) { return f[0] + f[1] + f[2] + f[3]; }

// Standing 1 s after 1 s of settling, with both paw contact models (the sole
// is one contact joint per paw, corners one per point).
TEST(Sensors, AStandingRobotCarriesItsWeightAndReadsGravityUp) {
  for (PawContact contact : {PawContact::Sole, PawContact::Corners}) {
    RobotModel m;
    m.contact.paw_contact = contact;
    const Teacher teacher(m, TeacherOptions{});
    RunOptions o;
    o.control_steps = 20;
    o.start_pose = teacher.start_pose();
    Stand stand(teacher.start_pose());
    SensorLog log;
    run_walk(m, o, stand, &log);
    ASSERT_EQ(stand.seen.size(), 20u);
    const double weight = m.total_mass() * m.gravity;  // 153 N
    const Observation& last = stand.seen.back();
    EXPECT_NEAR(sum(last.paw_forces), weight, 0.03 * weight) << static_cast<int>(contact);
    for (int leg = 0; leg < kLegs; ++leg) {
      EXPECT_TRUE(last.bumpers[leg]) << leg;
      // Four paws share it, none carries it alone.
      EXPECT_GT(last.paw_forces[leg], 0.1 * weight) << leg;
      EXPECT_LT(last.paw_forces[leg], 0.4 * weight) << leg;
    }
    EXPECT_NEAR(last.acceleration[0], 0, 0.03 * m.gravity);
    EXPECT_NEAR(last.acceleration[1], m.gravity, 0.03 * m.gravity);
    EXPECT_NEAR(last.acceleration[2], 0, 0.03 * m.gravity);
  }
}

// Before the first window is over the robot counts as at rest before it
// was built: gravity up, not a jump from zero velocity. Falling freely it
// reads nothing, as an accelerometer does.
TEST(Sensors, TheAccelerometerStartsAtRestAndReadsNothingInFreeFall) {
  const RobotModel m;
  const Teacher teacher(m, TeacherOptions{});
  SimulationOptions o;
  Simulation sim(m, o, teacher.start_pose());
  const std::array<double, 3> first = sim.accelerometer();
  EXPECT_EQ(first[0], 0);
  EXPECT_EQ(first[1], m.gravity);
  EXPECT_EQ(first[2], 0);
  EXPECT_EQ(sim.paw_forces(), (PawForces{}));
  // One physics step of free fall (2 mm above the floor) reads about 0:
  // over the 4 steps of the window, a quarter of g is left unmeasured.
  sim.step();
  EXPECT_NEAR(sim.accelerometer()[1], m.gravity * 3 / 4, 0.05 * m.gravity);
  o.start_clearance = 0.5;  // m: 0.3 s of free fall
  Simulation falling(m, o, teacher.start_pose());
  for (int i = 0; i < 16; ++i) falling.step();  // 0.2 s
  for (double a : falling.accelerometer()) EXPECT_NEAR(a, 0, 0.01 * m.gravity);
  EXPECT_EQ(falling.paw_forces(), (PawForces{}));
  o.accelerometer_window = -0.01;
  EXPECT_THROW(Simulation(m, o, teacher.start_pose()), std::invalid_argument);
}

// The teacher's walk: a paw whose bumper is open reads 0, a closed one
// mostly a positive force, and over the walk the paws carry the weight on
// average (the body neither rises nor sinks); the accelerometer's mean
// reads gravity up.
TEST(Sensors, SwingPawsReadNothingAndTheWalkCarriesItsWeightOnAverage) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o;
  o.control_steps = 200;  // 10 s
  o.start_pose = teacher.start_pose();
  SensorLog log;
  run_walk(m, o, teacher, &log);
  const double weight = m.total_mass() * m.gravity;
  int swing = 0, stance = 0, pressed = 0;
  double total = 0, up = 0;
  const std::size_t settle = log.every_step.size() - 4 * 200;
  for (std::size_t i = settle; i < log.every_step.size(); ++i) {
    const Reading& r = log.every_step[i];
    for (int leg = 0; leg < kLegs; ++leg) {
      if (!r.bumpers[leg]) {
        ++swing;
        ASSERT_EQ(r.forces[leg], 0) << i << " " << leg;
      } else {
        ++stance;
        pressed += r.forces[leg] > 0;
        ASSERT_GE(r.forces[leg], -1e-9) << i << " " << leg;  // a contact only pushes
      }
    }
    total += sum(r.forces);
    up += r.acceleration[1];
  }
  const double n = static_cast<double>(log.every_step.size() - settle);
  EXPECT_GT(swing, 800) << "the paws swing: the check is not of zeros";
  EXPECT_GT(pressed, 0.95 * stance);
  EXPECT_NEAR(total / n, weight, 0.03 * weight);
  EXPECT_NEAR(up / n, m.gravity, 0.03 * m.gravity);
}

TEST(Sensors, TheObservationCarriesTheReadingsOfItsControlStep) {
  const RobotModel m;
  Teacher teacher(m, TeacherOptions{});
  RunOptions o;
  o.control_steps = 40;
  o.start_pose = teacher.start_pose();
  class Seen : public GaitController {
   public:
    explicit Seen(Teacher& t) : teacher_(t) {}
    Angles targets(const Observation& obs) override {
      seen.push_back(obs);
      return teacher_.targets(obs);
    }
    std::vector<Observation> seen;

   private:
    Teacher& teacher_;
  } seen(teacher);
  SensorLog log;
  run_walk(m, o, seen, &log);
  ASSERT_EQ(seen.seen.size(), log.at_control.size());
  int changed = 0;
  for (std::size_t i = 0; i < seen.seen.size(); ++i) {
    EXPECT_EQ(seen.seen[i].paw_forces, log.at_control[i].forces) << i;
    EXPECT_EQ(seen.seen[i].acceleration, log.at_control[i].acceleration) << i;
    changed += i > 0 && seen.seen[i].paw_forces != seen.seen[i - 1].paw_forces &&
               seen.seen[i].acceleration != seen.seen[i - 1].acceleration;
  }
  EXPECT_GT(changed, 30) << "each step its own reading, not one held";
}

}  // namespace

#pragma once
// The closed loop shared by every controller: settle holding the start pose,
// then N control steps, each: observe, ask the controller, hold its targets
// (Eq. 5 motor law every physics step) for the control step.
#include <vector>

#include "lib/robot/gait_controller.h"
#include "lib/robot/motor_law.h"
#include "lib/robot/simulation.h"
#include "lib/robot/walk_metrics.h"

namespace robot {

struct RunOptions {
  double settle_time = 1.0;   // s, start pose held before the gait clock starts
  long control_steps = 6000;  // 300 s at 0.05 s
  double control_step = 0.05; // s; a whole number of physics steps
  double fall_angle = 45;     // deg, roll or pitch past it counts as a fall
  // A diverging simulation (SimulationError) ends the walk as a fall
  // (WalkSummary::diverged) instead of throwing: in a sweep of thousands of
  // disturbed walks, ODE's rare blow-up on a rough floor is one failed walk.
  bool divergence_ends_walk = false;
  Angles start_pose{};        // rad, e.g. Teacher::start_pose()
  // Its times (push, errors) are gait times: the clock reads -settle_time at
  // construction and 0 when the gait starts.
  SimulationOptions simulation;
  MotorOptions motor;
};

// Hooks for recording a walk; the defaults do nothing.
class WalkObserver {
 public:
  virtual ~WalkObserver() = default;
  // After the controller answered, before the physics steps of the control step.
  virtual void control_step(const Observation& /*observation*/, const Angles& /*targets*/,
                            const Simulation& /*sim*/) {}
  // After every physics step, settling included.
  virtual void physics_step(const Simulation& /*sim*/, const Angles& /*targets*/) {}
};

// Several observers of one walk, called in order.
class ObserverList : public WalkObserver {
 public:
  explicit ObserverList(std::vector<WalkObserver*> observers) : observers_(std::move(observers)) {}
  void control_step(const Observation& observation, const Angles& targets, const Simulation& sim) override {
    for (WalkObserver* o : observers_) o->control_step(observation, targets, sim);
  }
  void physics_step(const Simulation& sim, const Angles& targets) override {
    for (WalkObserver* o : observers_) o->physics_step(sim, targets);
  }

 private:
  std::vector<WalkObserver*> observers_;
};

// Throws std::invalid_argument for bad options and SimulationError when the
// state becomes non-finite or diverges (unless divergence_ends_walk).
WalkSummary run_walk(const RobotModel& model, const RunOptions& options, GaitController& controller,
                     WalkObserver* observer = nullptr);

}  // namespace robot

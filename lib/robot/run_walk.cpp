#include "lib/robot/run_walk.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace robot {

WalkSummary run_walk(const RobotModel& model, const RunOptions& options, GaitController& controller,
                     WalkObserver* observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double h = options.simulation.physics_step;
  if (!(h > 0)) throw std::invalid_argument("physics step must be positive");
  if (!(options.control_step > 0)) throw std::invalid_argument("control step must be positive");
  const double ratio = options.control_step / h;
  const long substeps = std::lround(ratio);
  if (substeps < 1 || std::abs(ratio - substeps) > 1e-9 * ratio)
    throw std::invalid_argument("control step must be a whole number of physics steps");
  if (!(options.settle_time >= 0)) throw std::invalid_argument("settle time must not be negative");
  if (options.control_steps < 0) throw std::invalid_argument("control steps must not be negative");

  SimulationOptions sim_options = options.simulation;
  const long settle_steps = std::lround(options.settle_time / h);
  sim_options.start_time = -settle_steps * h;
  sim_options.accelerometer_window = options.control_step;  // the mean over the control step (simulation.h)
  Simulation sim(model, sim_options, options.start_pose);
  MotorLaw motor_law(options.motor);
  WalkMetrics metrics(options.fall_angle);

  auto physics_step = [&] {
    motor_law.apply(sim);
    sim.step();
    metrics.physics_step(sim, motor_law.targets());
    if (observer) observer->physics_step(sim, motor_law.targets());
  };
  motor_law.set_targets(options.start_pose);
  try {
    for (long i = 0; i < settle_steps; ++i) physics_step();
    metrics.start(sim);
    for (long c = 0; c < options.control_steps; ++c) {
      Observation obs;
      obs.step = c;
      obs.time = c * options.control_step;
      obs.angles = sim.joint_angles();
      obs.bumpers = sim.bumpers();
      obs.imu = body_imu(sim);
      obs.paw_forces = sim.paw_forces();
      obs.acceleration = sim.accelerometer();
      const Angles targets = controller.targets(obs);
      for (double a : targets)
        if (!std::isfinite(a)) throw std::runtime_error("controller returned a non-finite target at t = " +
                                                        std::to_string(obs.time) + " s");
      metrics.control_step(obs);
      if (observer) observer->control_step(obs, targets, sim);
      motor_law.set_targets(targets);
      for (long k = 0; k < substeps; ++k) physics_step();
    }
  } catch (const SimulationError&) {
    if (!options.divergence_ends_walk) throw;
    metrics.diverged(sim.time());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return metrics.finish(sim, wall);
}

}  // namespace robot

#include "lib/control/trials.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "lib/control/net_gait_controller.h"
#include "lib/control/plugin_gait_controller.h"
#include "lib/control/trajectory.h"
#include "lib/robot/teacher.h"

namespace control {
namespace {

TrialResult run_one(const WalkSetup& setup, const std::vector<GaitNet>& nets, const TrialSpec& spec,
                    const TrialOptions& options, const std::vector<robot::Angles>& cycle) {
  TrialResult result;
  result.spec = spec;
  robot::RobotModel model = setup.model;
  robot::RunOptions run = setup.run;
  result.push_time = setup.disturbances.apply(spec.seed, model, run);
  robot::Teacher teacher(model, setup.teacher);
  run.start_pose = teacher.start_pose();
  TrajectoryRecorder recorder(options.record);
  if (spec.kind == ControllerKind::Teacher) {
    result.controller = "ellipse";
    result.summary = robot::run_walk(model, run, teacher, &recorder);
  } else {
    const GaitNet& gait_net = nets.at(spec.net);
    result.controller = gait_net.name;
    NetGaitControllerOptions net_options;
    net_options.context_init = options.context_init;
    net_options.sensor_noise_deg = setup.disturbances.sensor_noise_deg;
    net_options.noise_seed = spec.seed;
    if (gait_net.plugin) {
      PluginGaitController controller(*gait_net.plugin, GaitIo(model, setup.margin), net_options);
      result.summary = robot::run_walk(model, run, controller, &recorder);
    } else {
      NetGaitController controller(gait_net.net, GaitIo(model, setup.margin), net_options);
      result.summary = robot::run_walk(model, run, controller, &recorder);
    }
  }
  result.phase_rms = phase_aligned_rms(cycle, recorder.targets());
  if (options.record) result.trajectory = recorder.text();
  return result;
}

}  // namespace

std::vector<robot::Angles> teacher_cycle(const WalkSetup& setup) {
  robot::Teacher teacher(setup.model, setup.teacher);
  const long steps = std::lround(setup.teacher.gait.period / setup.run.control_step);
  std::vector<robot::Angles> cycle;
  for (long k = 0; k < steps; ++k) cycle.push_back(teacher.targets_at(k * setup.run.control_step));
  return cycle;
}

std::vector<TrialResult> run_trials(const WalkSetup& setup, const std::vector<GaitNet>& nets,
                                    const std::vector<TrialSpec>& specs, const TrialOptions& options) {
  const std::vector<robot::Angles> cycle = teacher_cycle(setup);
  std::vector<TrialResult> results(specs.size());
  std::vector<std::exception_ptr> errors(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex done_mutex;
  std::size_t done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      try {
        results[i] = run_one(setup, nets, specs[i], options, cycle);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      if (options.on_trial_done) {
        std::lock_guard<std::mutex> lock(done_mutex);
        options.on_trial_done(++done);
      }
    }
  };
  unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads) : std::thread::hardware_concurrency();
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(specs.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!errors[i]) continue;
    const std::string who = specs[i].kind == ControllerKind::Teacher ? "ellipse" : nets.at(specs[i].net).name;
    try {
      std::rethrow_exception(errors[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(who + ", trial " + std::to_string(specs[i].trial + 1) + " (seed " +
                               std::to_string(specs[i].seed) + "): " + e.what());
    }
  }
  return results;
}

WalkSetup undisturbed(const WalkSetup& setup) {
  WalkSetup clean = setup;
  clean.disturbances = Disturbances{};
  return clean;
}

bool TrialResult::walks() const {
  return !summary.fell && summary.distance >= kWalkFraction * reference_distance;
}

void set_reference(std::vector<TrialResult>& results, double reference_distance) {
  for (TrialResult& r : results) r.reference_distance = reference_distance;
}

std::string trials_tsv_header() {
  std::string header = robot::summary_tsv_header();
  header.pop_back();  // its newline
  return header + "\tcontroller\ttrial\tseed\tpush_time_s\tphase_rms_hip_deg\tphase_rms_knee_deg\t"
                  "phase_rms_ankle_deg\tphase_rms_all_deg\twalks\treference_distance_m\n";
}

std::string trials_tsv_row(const TrialResult& r) {
  std::string row = robot::summary_tsv_row(r.summary);
  row.pop_back();
  char tail[512];
  char push[32] = "NA";
  if (r.push_time >= 0) std::snprintf(push, sizeof push, "%.3f", r.push_time);
  std::snprintf(tail, sizeof tail, "\t%s\t%d\t%llu\t%s\t%.3f\t%.3f\t%.3f\t%.3f\t%d\t%.4f\n", r.controller.c_str(),
                r.spec.trial + 1, static_cast<unsigned long long>(r.spec.seed), push, r.phase_rms.joint_deg[0],
                r.phase_rms.joint_deg[1], r.phase_rms.joint_deg[2], r.phase_rms.all_deg, r.walks() ? 1 : 0,
                r.reference_distance);
  return row + tail;
}

}  // namespace control

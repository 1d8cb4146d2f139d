#include "lib/control/trials.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "lib/control/floor_tsv.h"
#include "lib/control/net_gait_controller.h"
#include "lib/control/plugin_gait_controller.h"
#include "lib/control/rollout.h"
#include "lib/control/teacher_patterns.h"
#include "lib/control/trajectory.h"
#include "lib/robot/teacher.h"
#include "lib/robot/terrain_teacher.h"

namespace control {
namespace {

// The learner of a net trial, over the gait rule its input count names.
std::unique_ptr<robot::GaitController> net_controller(const WalkSetup& setup, const Disturbances& disturbances,
                                                      const robot::RobotModel& model, const GaitNet& gait_net,
                                                      const TrialSpec& spec, const TrialOptions& options) {
  NetGaitControllerOptions net_options;
  net_options.context_init = options.context_init;
  net_options.sensor_noise_deg = disturbances.sensor_noise_deg;
  net_options.imu_noise_deg = disturbances.imu_noise_deg;
  net_options.noise_seed = spec.seed;
  const GaitIo io(model, setup.margin, InputLayout::for_inputs(gait_net_inputs(gait_net), gait_net.name));
  if (gait_net.plugin) return std::make_unique<PluginGaitController>(*gait_net.plugin, io, net_options);
  return std::make_unique<NetGaitController>(gait_net.net, io, net_options);
}

TrialResult run_one(const WalkSetup& setup, const std::vector<GaitNet>& nets, const TrialSpec& spec,
                    const TrialOptions& options, const std::vector<robot::Angles>& cycle) {
  TrialResult result;
  result.spec = spec;
  const Disturbances& disturbances = spec.condition < 0 ? setup.disturbances : options.conditions.at(spec.condition);
  robot::RobotModel model = setup.model;
  robot::RunOptions run = setup.run;
  result.push_time = disturbances.apply(spec.seed, model, run);
  run.divergence_ends_walk = options.divergence_ends_walk;
  robot::Teacher teacher(model, setup.teacher);
  run.start_pose = teacher.start_pose();
  // The closed-loop teachers this trial walks or labels with.
  auto needs = [&](ControllerKind kind) {
    return spec.kind == kind || (options.label_patterns && options.labeller == kind);
  };
  std::optional<robot::ReflexTeacher> reflex;
  if (needs(ControllerKind::Reflex)) reflex.emplace(model, setup.teacher, setup.reflex);
  std::optional<robot::TerrainTeacher> terrain;
  if (needs(ControllerKind::Terrain)) terrain.emplace(model, setup.teacher, setup.terrain_reflex);
  if (spec.kind == ControllerKind::Terrain) run.start_pose = terrain->start_pose();  // its own crouched ellipse
  auto teacher_of = [&](ControllerKind kind) -> robot::GaitController* {
    if (kind == ControllerKind::Reflex) return &*reflex;
    if (kind == ControllerKind::Terrain) return &*terrain;
    return &teacher;
  };

  std::unique_ptr<robot::GaitController> learner;
  robot::GaitController* expert = nullptr;  // the controller of a teacher trial, the labeller of a net's
  InputLayout layout = options.label_layout;
  if (spec.kind == ControllerKind::Net) {
    const GaitNet& gait_net = nets.at(spec.net);
    result.controller = gait_net.name;
    learner = net_controller(setup, disturbances, model, gait_net, spec, options);
    layout = InputLayout::for_inputs(gait_net_inputs(gait_net), gait_net.name);
    if (options.label_patterns)
      expert = teacher_of(options.labeller);
  } else {
    result.controller = teacher_name(spec.kind);
    expert = teacher_of(spec.kind);
  }

  RolloutOptions rollout_options;
  rollout_options.command_noise_deg = disturbances.command_noise_deg;
  rollout_options.seed = spec.seed;
  // A net walks alone unless a labeller answers beside it; command noise on
  // a lone net is a rollout with the net as its only controller.
  std::optional<ExpertRollout> rollout;
  if (expert && learner) {
    rollout_options.beta = options.beta;
    rollout.emplace(*expert, learner.get(), rollout_options);
  } else if (expert || rollout_options.command_noise_deg > 0) {
    rollout.emplace(expert ? *expert : *learner, nullptr, rollout_options);
  }
  robot::GaitController& walking = rollout ? static_cast<robot::GaitController&>(*rollout) : *learner;

  TrajectoryRecorder recorder(options.record);
  std::optional<TeacherPatterns> patterns;
  if (options.label_patterns)
    patterns.emplace(GaitIo(model, setup.margin, layout), options.input_noise_deg, spec.seed, &*rollout,
                     run.fall_angle);
  std::optional<FilmstripRecorder> film;
  if (options.filmstrip) film.emplace(model, *options.filmstrip);
  std::vector<robot::WalkObserver*> watching{&recorder};
  if (patterns) watching.push_back(&*patterns);
  if (film) watching.push_back(&*film);
  robot::ObserverList observers(watching);
  result.summary = robot::run_walk(model, run, walking, &observers);
  result.crossing_distance = crossing_distance(run.simulation.terrain, model, setup.teacher.gait);
  result.phase_rms = phase_aligned_rms(cycle, recorder.targets());
  if (options.record) {
    result.trajectory = recorder.text();
    result.floor = floor_tsv(robot::floor_boxes(run.simulation.terrain));
  }
  if (film) result.filmstrip = film->text();
  if (patterns) {
    result.patterns = patterns->pattern_set(0, patterns->size()).patterns;
    result.label_fall_time = patterns->fall_time();
  }
  if (spec.kind == ControllerKind::Reflex) result.ik = reflex->statistics();
  if (spec.kind == ControllerKind::Terrain) result.ik = terrain->statistics();
  if (spec.kind == ControllerKind::Teacher) result.ik = teacher.statistics();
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
  // The yardstick of "walks", walked first unless a trial is that walk.
  const TrialSpec reference_spec{ControllerKind::Teacher, -1, 0, setup.seed};
  auto is_reference = [&](const TrialSpec& s) {
    const Disturbances& d = s.condition < 0 ? setup.disturbances : options.conditions.at(s.condition);
    return s.kind == ControllerKind::Teacher && s.seed == setup.seed && d.nominal();
  };
  const bool own_reference =
      options.measure_reference && std::none_of(specs.begin(), specs.end(), is_reference);
  const WalkSetup clean = undisturbed(setup);
  TrialOptions reference_options;
  reference_options.divergence_ends_walk = options.divergence_ends_walk;
  TrialResult reference_walk;
  std::exception_ptr reference_error;
  std::vector<TrialResult> results(specs.size());
  std::vector<std::exception_ptr> errors(specs.size());
  // Job 0 is the reference walk where there is one of its own; then the trials.
  const std::size_t first = own_reference ? 0 : 1, jobs = specs.size() + 1;
  std::atomic<std::size_t> next{first};
  std::mutex done_mutex;
  std::size_t done = 0;
  auto worker = [&] {
    for (std::size_t job = next++; job < jobs; job = next++) {
      if (job == 0) {
        try {
          reference_walk = run_one(clean, {}, reference_spec, reference_options, cycle);
        } catch (...) {
          reference_error = std::current_exception();
        }
        continue;
      }
      const std::size_t i = job - 1;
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
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(jobs - first)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!errors[i]) continue;
    const std::string who =
        specs[i].kind == ControllerKind::Net ? nets.at(specs[i].net).name : teacher_name(specs[i].kind);
    try {
      std::rethrow_exception(errors[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(who + ", trial " + std::to_string(specs[i].trial + 1) + " (seed " +
                               std::to_string(specs[i].seed) + "): " + e.what());
    }
  }
  if (reference_error) {
    try {
      std::rethrow_exception(reference_error);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("the teacher's reference walk: ") + e.what());
    }
  }
  if (!options.measure_reference) return results;
  double reference = reference_walk.summary.distance;
  if (!own_reference)
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (is_reference(specs[i])) {
        reference = results[i].summary.distance;
        break;
      }
  for (TrialResult& r : results) r.reference_distance = reference;
  return results;
}

int gait_net_inputs(const GaitNet& gait_net) {
  return gait_net.plugin ? gait_net.plugin->entry().inputs : static_cast<int>(gait_net.net.inputs.size());
}

ControllerKind controller_kind(const std::string& name) {
  if (name == "ellipse") return ControllerKind::Teacher;
  if (name == "reflex") return ControllerKind::Reflex;
  if (name == "terrain") return ControllerKind::Terrain;
  if (name == "net") return ControllerKind::Net;
  throw std::invalid_argument("no controller \"" + name + "\" (ellipse, reflex, terrain or net)");
}

bool is_teacher_name(const std::string& name) { return name == "ellipse" || name == "reflex" || name == "terrain"; }

const char* teacher_name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Teacher: return "ellipse";
    case ControllerKind::Reflex: return "reflex";
    case ControllerKind::Terrain: return "terrain";
    case ControllerKind::Net: break;
  }
  return "net";
}

snns::PatternSet label_pattern_set(const std::vector<TrialResult>& results, int inputs) {
  snns::PatternSet set;
  set.input_units = inputs;
  set.output_units = kGaitOutputs;
  for (const TrialResult& r : results) set.patterns.insert(set.patterns.end(), r.patterns.begin(), r.patterns.end());
  return set;
}

WalkSetup undisturbed(const WalkSetup& setup) {
  WalkSetup clean = setup;
  clean.disturbances = Disturbances{};
  return clean;
}

bool TrialResult::walks() const {
  if (!reference_distance) throw std::logic_error(controller + ": a walks verdict without its reference distance");
  return !summary.fell && summary.distance >= kWalkFraction * *reference_distance;
}

std::optional<bool> TrialResult::crossed() const {
  if (!crossing_distance) return std::nullopt;
  return !summary.fell && summary.distance >= *crossing_distance;
}

double rear_reach(const robot::RobotModel& model, const robot::GaitOptions& gait) {
  return model.hip_x + gait.x0 + gait.length / 2 + model.paw.x / 2;
}

std::optional<double> crossing_distance(const robot::Terrain& terrain, const robot::RobotModel& model,
                                        const robot::GaitOptions& gait) {
  const std::optional<double> end = robot::flight_end(terrain);
  if (!end) return std::nullopt;
  return *end + rear_reach(model, gait);
}

std::string trials_tsv_header() {
  std::string header = robot::summary_tsv_header();
  header.pop_back();  // its newline
  return header + "\tcontroller\ttrial\tseed\tpush_time_s\tphase_rms_hip_deg\tphase_rms_knee_deg\t"
                  "phase_rms_ankle_deg\tphase_rms_all_deg\twalks\treference_distance_m\tcrossed\n";
}

std::string trials_tsv_row(const TrialResult& r) {
  std::string row = robot::summary_tsv_row(r.summary);
  row.pop_back();
  char tail[512];
  char push[32] = "NA";
  if (r.push_time >= 0) std::snprintf(push, sizeof push, "%.3f", r.push_time);
  const std::optional<bool> crossed = r.crossed();
  std::snprintf(tail, sizeof tail, "\t%s\t%d\t%llu\t%s\t%.3f\t%.3f\t%.3f\t%.3f\t%d\t%.4f\t%s\n", r.controller.c_str(),
                r.spec.trial + 1, static_cast<unsigned long long>(r.spec.seed), push, r.phase_rms.joint_deg[0],
                r.phase_rms.joint_deg[1], r.phase_rms.joint_deg[2], r.phase_rms.all_deg, r.walks() ? 1 : 0,
                r.reference_distance.value_or(0), crossed ? (*crossed ? "1" : "0") : "NA");
  return row + tail;
}

}  // namespace control

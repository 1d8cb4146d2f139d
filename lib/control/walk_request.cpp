#include "lib/control/walk_request.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "lib/control/conditions.h"
#include "lib/control/net_gait_controller.h"
#include "lib/control/plugin_gait_controller.h"
#include "lib/nets/files.h"

namespace control {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The controller the request names, "net" for plugins too.
std::string controller_name(const WalkRequest& r) {
  if (!r.controller.empty()) return r.controller;
  return !r.nets.empty() ? "net" : !r.plugins.empty() ? "plugin" : "ellipse";
}

ControllerKind kind_of(const WalkRequest& r) {
  const std::string name = controller_name(r);
  return controller_kind(name == "plugin" ? "net" : name);
}

ControllerKind labeller_of(const WalkRequest& r) {
  const ControllerKind kind = kind_of(r);
  if (r.labeller.empty()) return kind == ControllerKind::Net ? ControllerKind::Teacher : kind;
  return controller_kind(r.labeller);
}

std::string table_text(const std::vector<ControllerStats>& rows, double reference) {
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %6s %6s %6s %10s %10s %10s %8s %9s\n", "controller", "trials", "falls",
                "walks", "mean_m", "min_m", "max_m", "period_s", "phase_rms");
  std::string out = line;
  for (const ControllerStats& r : rows) {
    std::snprintf(line, sizeof line, "%-28s %6d %6d %6d %10.3f %10.3f %10.3f %8.3f %9.2f\n", r.controller.c_str(),
                  r.trials, r.falls, r.walks, r.distance_sum / r.trials, r.min_distance, r.max_distance,
                  r.period_sum / r.trials, r.rms_sum / r.trials);
    out += line;
  }
  std::snprintf(line, sizeof line, "teacher reference distance %.3f m (walks = no fall and >= %.0f%% of it)\n",
                reference, 100 * kWalkFraction);
  return out + line;
}

}  // namespace

long WalkRequest::walks() const {
  const long controllers = kind_of(*this) != ControllerKind::Net ? 1 : static_cast<long>(nets.size() + plugins.size());
  return controllers * static_cast<long>(std::max<std::size_t>(1, conditions.size())) * trials;
}

void WalkRequest::validate() const {
  const std::string name = controller_name(*this);
  if (name != "net" && name != "plugin" && !is_teacher_name(name))
    throw RequestError("no controller \"" + name + "\" (net, plugin, ellipse, reflex or terrain)");
  if (name == "net" && nets.empty()) throw RequestError("a net controller needs net files");
  if (name == "plugin" && plugins.empty()) throw RequestError("a plugin controller needs plugin files");
  if (name != "net" && !nets.empty()) throw RequestError("net files walk only as the net controller, not " + name);
  if (name != "plugin" && !plugins.empty()) throw RequestError("plugins walk only as the plugin controller, not " + name);
  if (name == "plugin" && context_init)
    throw RequestError("a context start value for plugins: they start from the contexts they were exported with");
  if (!(duration > 0)) throw RequestError("the walk's duration must be positive, not " + number(duration) + " s");
  if (duration > kMaxWalkSeconds)
    throw RequestError("a walk of " + number(duration) + " s is longer than one run takes (" +
                       number(kMaxWalkSeconds) + " s)");
  if (trials < 1) throw RequestError("the trials must be at least 1, not " + std::to_string(trials));
  for (const std::string& label : conditions) try {
      condition_named(label);
    } catch (const std::invalid_argument& e) {
      throw RequestError(e.what());
    }
  if (!conditions.empty() && !setup.disturbances.nominal())
    throw RequestError("conditions and disturbances of the setup together: a condition is the whole disturbance");
  const long walks = this->walks();
  if (trials > kMaxWalks || walks > kMaxWalks)
    throw RequestError(std::to_string(walks) + " walks are more than one run takes (" + std::to_string(kMaxWalks) +
                       "): split them into several runs");
  if (!(setup.disturbances.sensor_noise_deg >= 0)) throw RequestError("the sensor noise must not be negative");
  if (!(setup.disturbances.imu_noise_deg >= 0)) throw RequestError("the IMU noise must not be negative");
  const ControllerKind kind = kind_of(*this);
  if (!labeller.empty() && !is_teacher_name(labeller))
    throw RequestError("no labelling teacher \"" + labeller + "\" (ellipse, reflex or terrain)");
  if (kind != ControllerKind::Net && labeller_of(*this) != kind)
    throw RequestError("a teacher's walk is labelled by itself, not by " + labeller);
  if (!(beta >= 0 && beta <= 1)) throw RequestError("beta must be in [0, 1], not " + number(beta));
  if (beta > 0 && !label_patterns) throw RequestError("beta mixes the teacher into labelled walks only");
  if (beta > 0 && kind != ControllerKind::Net) throw RequestError("beta mixes a teacher into a net's walk only");
  try {
    InputLayout::through(label_sensors);
  } catch (const std::invalid_argument& e) {
    throw RequestError(std::string("label sensors: ") + e.what());
  }
  if (label_sensors != "bumpers" && kind == ControllerKind::Net)
    throw RequestError("the " + label_sensors + " group is for a teacher's patterns: a net's follow its input count");
  if (label_patterns && static_cast<double>(walks) * std::ceil(duration / setup.run.control_step) > kMaxPatterns)
    throw RequestError("up to " + number(walks * std::ceil(duration / setup.run.control_step)) +
                       " label patterns are more than one run takes (" + std::to_string(kMaxPatterns) + ")");
  if (record && walks != 1) throw RequestError("a recorded trajectory needs a single walk (one controller, one trial)");
  if (filmstrip && walks != 1) throw RequestError("a filmstrip needs a single walk (one controller, one trial)");
  if (filmstrip && !(filmstrip->every > 0 && filmstrip->frames >= 1))
    throw RequestError("a filmstrip needs frames at least one control step apart");
}

std::string walks_description() {
  return "Controllers. net: every control step it encodes what the robot measures\n"
         "exactly as the teacher's patterns are written (below), runs one JE_Order\n"
         "step of the net (contexts carry over), decodes the outputs into joint\n"
         "targets and holds them as motor targets for the control step. plugin: the\n"
         "same, with the net exported as C (elman-export --format c --name NAME) and\n"
         "compiled into NAME.so, e.g. cc -std=c99 -O2 -ffp-contract=off -shared -fPIC\n"
         "NAME.c -o NAME.so -lm; it walks exactly as the .net does. ellipse: the\n"
         "paper's open-loop teacher. reflex: the ellipse with a posture reflex (stance\n"
         "paws higher on the high side and end of the body, by roll and pitch and\n"
         "their rates) and touchdown on contact (a paw whose bumper closes while it\n"
         "descends stays at that height until its stance).\n"
         "Label patterns: the patterns the teacher's walk would give for each visited\n"
         "state (a net's walk: in its input layout), with the outputs the labelling\n"
         "teacher gives for that state, however the robot was moved: the net's\n"
         "targets (DAgger, the teacher's mixed in with probability beta), or the\n"
         "teacher's own plus command noise (DART). A walk's patterns end at a fall.\n"
         "A walk whose simulation diverges (ODE blowing up, rarely, on a rough floor)\n"
         "ends there and counts as a fall, with a line on stderr.\n"
         "A trial \"walks\" when it does not fall and covers at least 90% of the\n"
         "distance the teacher walks undisturbed under the same robot and gait\n"
         "options (walked once for that reference).\n"
         "Summary: TSV, one row per trial: the columns of the teacher's walk summary,\n"
         "then controller, trial, seed, push_time_s, phase_rms_*_deg (the net's\n"
         "targets against the teacher's, each gait period compared at its best\n"
         "phase), walks (0/1), reference_distance_m and crossed (1 when the walk did\n"
         "not fall and the whole robot got past the stairs or ramp, else 0; NA\n"
         "without either).\n"
         "Record: TSV per control step, documented in lib/control/trajectory.h:\n"
         "t_s, body x/y/z and roll/pitch/yaw, each link's centre and quaternion,\n"
         "measured and target angles (deg), bumpers.\n";
}

WalkReport run_request(const WalkRequest& request, const std::function<void(std::size_t)>& on_trial_done) {
  request.validate();
  WalkSetup setup = request.setup;
  setup.run.control_steps = std::lround(request.duration / setup.run.control_step);
  const ControllerKind kind = kind_of(request);

  std::vector<GaitNet> nets;
  for (const NetText& f : request.nets) {
    nets::LoadedNet loaded = nets::load_net(f.text, f.name);
    check_gait_net(loaded.net, f.name);
    nets.push_back({f.name, std::move(loaded.net), nullptr});
  }
  for (const std::string& path : request.plugins) nets.push_back({path, {}, std::make_shared<NetPlugin>(path)});
  WalkReport report;
  report.pattern_inputs = InputLayout::through(request.label_sensors).inputs();
  if (kind == ControllerKind::Net) {
    report.pattern_inputs = gait_net_inputs(nets.front());
    if (request.label_patterns)
      for (const GaitNet& n : nets)
        if (gait_net_inputs(n) != report.pattern_inputs)
          throw RequestError("labelled walks of nets with different input counts (" + n.name + ")");
  }

  TrialOptions options;
  options.context_init = request.context_init;
  options.record = request.record;
  options.filmstrip = request.filmstrip;
  options.threads = request.threads;
  options.on_trial_done = on_trial_done;
  options.label_patterns = request.label_patterns;
  options.labeller = labeller_of(request);
  options.beta = request.beta;
  options.label_layout = InputLayout::through(request.label_sensors);
  for (const std::string& label : request.conditions) options.conditions.push_back(condition_named(label).disturbances);

  std::vector<TrialSpec> specs;
  const int controllers = kind == ControllerKind::Net ? static_cast<int>(nets.size()) : 1;
  const int conditions = std::max<int>(1, static_cast<int>(request.conditions.size()));
  for (int k = 0; k < conditions; ++k)
    for (int c = 0; c < controllers; ++c)
      for (int t = 0; t < request.trials; ++t)
        specs.push_back({kind, kind == ControllerKind::Net ? c : -1, t, setup.seed + t,
                         request.conditions.empty() ? -1 : k});
  report.results = run_trials(setup, nets, specs, options);
  report.reference_distance = *report.results.front().reference_distance;
  report.stats = summarise(report.results);
  report.best = select_best(report.stats, request.select_by);
  return report;
}

std::string WalkReport::trials_tsv() const {
  std::string tsv = trials_tsv_header();
  for (const TrialResult& r : results) tsv += trials_tsv_row(r);
  return tsv;
}

std::string WalkReport::text() const {
  std::string out;
  char line[256];
  for (const TrialResult& r : results)
    if (r.summary.diverged) {
      std::snprintf(line, sizeof line,
                    "%s, trial %d (seed %llu): the simulation diverged; the walk ended there and counts as a fall\n",
                    r.controller.c_str(), r.spec.trial + 1, static_cast<unsigned long long>(r.spec.seed));
      out += line;
    }
  if (results.size() != 1) return out + table_text(stats, reference_distance);
  const TrialResult& r = results.front();
  out += r.controller + ":\n" + robot::summary_text(r.summary);
  if (r.spec.kind == ControllerKind::Net) {
    std::snprintf(line, sizeof line, "phase-aligned RMS against the teacher: hip %.2f, knee %.2f, ankle %.2f deg\n",
                  r.phase_rms.joint_deg[0], r.phase_rms.joint_deg[1], r.phase_rms.joint_deg[2]);
    out += line;
  }
  std::snprintf(line, sizeof line, "%s (teacher undisturbed %.3f m)\n", r.walks() ? "walks" : "does not walk",
                reference_distance);
  return out + line;
}

snns::PatternSet label_patterns(const WalkReport& report) {
  snns::PatternSet set = label_pattern_set(report.results, report.pattern_inputs);
  if (set.patterns.empty()) throw std::runtime_error("every walk fell at once: no label patterns");
  return set;
}

}  // namespace control

#pragma once
// Closed-loop walks of the teacher (ellipse) or of trained nets, as
// independent seeded trials run on all cores, with the measurements the
// runner reports.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/control/filmstrip.h"
#include "lib/control/gait_io.h"
#include "lib/control/phase_alignment.h"
#include "lib/control/walk_setup.h"
#include "lib/nets/network.h"
#include "lib/robot/teacher.h"
#include "lib/robot/terrain.h"
#include "lib/robot/walk_metrics.h"

namespace control {

// The teachers are called "ellipse" (the paper's open-loop teacher),
// "reflex" (robot::ReflexTeacher, closed loop) and "terrain"
// (robot::TerrainTeacher, the reflex teacher for uneven ground) in options
// and tables.
enum class ControllerKind { Net, Teacher, Reflex, Terrain };
const char* teacher_name(ControllerKind kind);  // "ellipse", "reflex", "terrain"; "net" for Net
// The one reader of those names: "ellipse", "reflex", "terrain" or "net"; throws
// std::invalid_argument naming `name` otherwise.
ControllerKind controller_kind(const std::string& name);
// True for a teacher's name ("ellipse", "reflex", "terrain").
bool is_teacher_name(const std::string& name);

class NetPlugin;

// A trained net: a .net file, or the same net exported as C and compiled
// into a plugin (then `plugin` is set and `net` unused).
struct GaitNet {
  std::string name;  // file name, for tables and messages
  nets::Network net;
  std::shared_ptr<const NetPlugin> plugin;
};

// The input units of a gait net (InputLayout::for_inputs names its groups).
int gait_net_inputs(const GaitNet& gait_net);

struct TrialSpec {
  ControllerKind kind = ControllerKind::Teacher;
  int net = -1;    // index into the nets, for ControllerKind::Net
  int trial = 0;   // 0-based trial number
  std::uint64_t seed = 1;  // rough floor, push time and sensor noise of this trial
  // Index into TrialOptions::conditions (a sweep's trial list mixes them);
  // -1: the setup's own disturbances.
  int condition = -1;
};

struct TrialOptions {
  std::optional<float> context_init;  // nullopt: the net file's activations
  bool record = false;                // keep the full trajectory text and the floor's boxes
  std::optional<FilmstripOptions> filmstrip;  // draw the walk's filmstrip (TrialResult::filmstrip)
  int threads = 0;                    // 0: one per core
  // Called after each trial with the number finished so far, one call at a
  // time (never concurrently): a progress display, for instance.
  std::function<void(std::size_t done)> on_trial_done;
  // Imitation learning's data (TrialResult::patterns): every visited state
  // with the label `labeller` (a teacher's kind) gives it, in a walk where
  // a net's own targets are executed except, with probability `beta` per
  // step, the labeller's (DAgger); a teacher's walk executes its own.
  bool label_patterns = false;
  ControllerKind labeller = ControllerKind::Teacher;
  double beta = 0;
  // A teacher's patterns' input layout (a net's follows its input count).
  InputLayout label_layout = InputLayout::through("bumpers");
  double input_noise_deg = 0;  // Gaussian SD on the label patterns' inputs (not on what a controller sees)
  // A diverging simulation ends its walk as a fall (in a sweep of thousands
  // of walks), or throws (a teacher's walk that makes training data).
  bool divergence_ends_walk = true;
  // Walk the reference of "walks" (off for a walk that only makes data: its
  // results then carry none, and TrialResult::walks() throws).
  bool measure_reference = true;
  // The disturbances TrialSpec::condition names.
  std::vector<Disturbances> conditions;
};

struct TrialResult {
  TrialSpec spec;
  std::string controller;  // "ellipse" or the net's name
  robot::WalkSummary summary;
  PhaseRms phase_rms;    // net against the teacher's cycle, by gait phase
  double push_time = -1; // gait time of the push, < 0 = none
  std::string trajectory;  // with TrialOptions::record
  std::string floor;       // with TrialOptions::record: floor_tsv of the trial's terrain
  std::string filmstrip;   // with TrialOptions::filmstrip
  std::vector<snns::Pattern> patterns;  // with TrialOptions::label_patterns, up to a fall
  double label_fall_time = -1;          // gait time of the fall that ended them, < 0 for none
  robot::IkStatistics ik;  // a teacher trial's leg IK
  // The teacher's undisturbed distance under the same robot and gait
  // options: run_trials walks it once for all its results.
  std::optional<double> reference_distance;
  // Did not fall and covered at least kWalkFraction of the reference
  // distance; throws std::logic_error for a result without its reference.
  bool walks() const;
  // How far the body centre must get for the whole robot to be past the
  // trial's stairs or ramp (crossing_distance); nullopt on a terrain without.
  std::optional<double> crossing_distance;
  // Over the flight and back on the floor: did not fall and covered the
  // crossing distance; nullopt without a flight.
  std::optional<bool> crossed() const;
};

// What counts as walking: no fall and at least this share of the distance the
// teacher covers undisturbed under the same robot and gait options.
constexpr double kWalkFraction = 0.9;

// How far the rear paws trail the body centre at most: the rear hip's
// offset plus the stance's rearmost paw point plus half a paw (m; 0.35 with
// the defaults).
double rear_reach(const robot::RobotModel& model, const robot::GaitOptions& gait);
// The flight's end (robot::flight_end) plus the rear reach: the body centre's
// distance at which the robot has walked over the whole flight; nullopt for
// a terrain without stairs or a ramp.
std::optional<double> crossing_distance(const robot::Terrain& terrain, const robot::RobotModel& model,
                                        const robot::GaitOptions& gait);

// The label patterns of all results in order, as one pattern set of
// `inputs` input units and 12 outputs.
snns::PatternSet label_pattern_set(const std::vector<TrialResult>& results, int inputs);

// The setup without disturbances: where the reference distance is measured.
WalkSetup undisturbed(const WalkSetup& setup);

// Runs every trial, and the reference walk (the teacher, undisturbed, seed
// setup.seed; a trial that is that walk stands for it) whose distance every
// result gets. A trial whose simulation diverges ends there as a fall
// (summary.diverged). Throws std::runtime_error naming the trial when one
// fails otherwise (non-finite net outputs, an IK miss) after all have stopped.
std::vector<TrialResult> run_trials(const WalkSetup& setup, const std::vector<GaitNet>& nets,
                                    const std::vector<TrialSpec>& specs, const TrialOptions& options);

// The teacher's targets over one gait period, one per control step.
std::vector<robot::Angles> teacher_cycle(const WalkSetup& setup);

// TSV: the columns of ode-teacher --summary, then controller, trial, seed,
// push time, the phase-aligned RMS, walks (0/1), the reference distance and
// crossed (1, 0, or NA on a terrain without a flight).
std::string trials_tsv_header();
std::string trials_tsv_row(const TrialResult& result);

}  // namespace control

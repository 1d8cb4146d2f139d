#pragma once
// What ode-runner is asked, as a value: which controllers walk, how long and
// how often, under which conditions, and what is made of the walks. The tool
// maps its options onto it; validate() is the one owner of what may be
// combined, run_request() of how the walks are wired (labeller, reference
// walk, selection).
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/control/selection.h"
#include "lib/control/trials.h"
#include "lib/control/walk_setup.h"

namespace control {

// Sizes one run takes: more walks, longer walks or more patterns would not
// fit in memory (every result is kept until the tables are written).
constexpr long kMaxWalks = 100000;
constexpr double kMaxWalkSeconds = 100000;  // about 28 hours of gait
constexpr long kMaxPatterns = 1000000;      // label patterns of one run (a few hundred MB)

// A bad request: one line naming the value that is wrong.
class RequestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct NetText {
  std::string name;  // the file name, for tables and messages
  std::string text;  // the .net file
};

struct WalkRequest {
  WalkSetup setup;
  // "net", "plugin", "ellipse" or "reflex"; empty: net with nets, plugin
  // with plugins, else ellipse.
  std::string controller;
  std::vector<NetText> nets;
  std::vector<std::string> plugins;  // paths of compiled exports (plugin_gait_controller.h)
  double duration = 300;              // gait seconds per walk, after settling
  int trials = 1;                     // per controller and condition: seeds seed ... seed + trials - 1
  // Labels of conditions(), each walked by every controller in every trial
  // (one mixed trial list); empty: the setup's own disturbances.
  std::vector<std::string> conditions;
  std::optional<float> context_init;  // nullopt: the net file's activations
  int threads = 0;                    // 0: one per core
  bool label_patterns = false;        // TrialOptions::label_patterns
  std::string labeller;               // empty: ellipse for nets, a teacher itself
  double beta = 0;
  // A teacher's label patterns: the last sensor group of their layout
  // (InputLayout::through; "imu" adds the IMU's 4 inputs).
  std::string label_sensors = "bumpers";
  bool record = false;     // the trajectory of the single walk
  std::optional<FilmstripOptions> filmstrip;  // the single walk's filmstrip
  SelectBy select_by = SelectBy::Distance;

  // Throws RequestError for a bad value or combination.
  void validate() const;
  // The walks asked for: controllers × conditions × trials.
  long walks() const;
};

struct WalkReport {
  std::vector<TrialResult> results;  // condition by condition, controller by controller, trial by trial
  std::vector<ControllerStats> stats;  // per controller, over every condition
  double reference_distance = 0;
  int best = -1;  // select_best(stats, select_by): an index into stats, -1 for none
  int pattern_inputs = 0;  // the label patterns' input units

  // One row per walk (trials_tsv_header()).
  std::string trials_tsv() const;
  // The walks of the run as text for people (a table, or one walk's summary).
  std::string text() const;
};

// The walks and controllers a request runs, in words (for --help).
std::string walks_description();

// Validates, loads the nets and runs every walk; on_trial_done as
// TrialOptions'. Throws RequestError, snns::FileError for a bad net file and
// std::runtime_error for a walk that fails.
WalkReport run_request(const WalkRequest& request, const std::function<void(std::size_t)>& on_trial_done = {});

// The label patterns of the report's walks in its layout; throws
// std::runtime_error when every walk fell at once.
snns::PatternSet label_patterns(const WalkReport& report);

}  // namespace control

#pragma once
// An experiment as data: a sweep is a list of parts, each one run of walks
// (one job of samples/robustness.sh's list): a controller under one named
// condition, its trials from a first seed, for a duration. Its text form is a
// TSV with one row per part and these columns (any order):
//
//   part  condition   controller  nets         trials  seed  duration  context_init
//   0001  none        ellipse                  20      1     120       file
//   0002  push 5 N s  net         a.net b.net  10      1     120       0.2
//
// nets: the net files, separated by spaces (empty for a teacher), named in
// the trial rows as written; context_init: "file" (the net file's
// activations) or the contexts' start value. The robot, gait and physics are
// not the sweep's: every part walks the setup it is run with.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/control/walk_request.h"
#include "lib/stats/table.h"

namespace control {

struct SweepPart {
  std::string name;        // what --part names; unique in its sweep
  std::string condition;   // a label of conditions()
  std::string controller;  // "net", "ellipse" or "reflex"
  std::vector<std::string> nets;  // the net controller's files
  int trials = 1;                 // per net: seeds seed ... seed + trials - 1
  std::uint64_t seed = 1;
  double duration = 300;  // gait seconds per walk
  std::optional<float> context_init;  // nullopt: the net file's activations
  int line = 0;  // its row's line in the sweep's text (0: made in code)
};

struct Sweep {
  std::string file;  // the sweep's name in messages
  std::vector<SweepPart> parts;

  // Throws stats::TableError at the part's line: no parts, a name given
  // twice, a field write_sweep could not write, or walks that
  // WalkRequest::validate refuses (an unknown condition or controller,
  // sizes one run does not take).
  void validate() const;
};

// Reads and validates a sweep's text; throws stats::TableError, "file:line:
// what is wrong (near "text")".
Sweep read_sweep(const std::string& text, const std::string& file);
// The text read_sweep reads back as the same sweep (numbers in their
// shortest exact form).
std::string write_sweep(const Sweep& sweep);

// A net file's text by its path as the sweep names it.
using NetReader = std::function<std::string(const std::string& path)>;

// The request of each part (or only of the part named `only`, if not empty),
// in the sweep's order: `base` (setup, threads) with the part's controller,
// nets, trials, seed, duration, condition and context start. Throws
// RequestError for no part `only`, stats::TableError at the part's line for a
// request that does not validate.
std::vector<WalkRequest> part_requests(const Sweep& sweep, const WalkRequest& base, const NetReader& read,
                                       const std::string& only = {});

struct SweepReport {
  std::string trials_tsv;  // every walk's row (trials_tsv_header()), part by part
  std::string text;        // each part's WalkReport::text(), under its condition when there are several
};

// Runs the requests (part_requests') one after another, each part's results
// dropped once its rows are written; on_trial_done counts the walks of all.
SweepReport run_parts(const std::vector<WalkRequest>& parts,
                      const std::function<void(std::size_t)>& on_trial_done = {});

}  // namespace control

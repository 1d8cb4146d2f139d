#pragma once
// What SNNS's kernel and batchman hold between the calls of a batch program
// (tools/sources/ic_snns.c over kernel/sources): the loaded net and its
// unit state, the pattern sets in memory and the current one, the learning,
// init and update functions with their parameters, the shuffle flags and the
// sub-pattern scheme, and the one random generator setSeed seeds and
// initNet, jogWeights and shuffled orders draw from. Each method is one
// batchman call with typed arguments; SnnsCalls (snns_calls.h) maps the
// language's values onto them. Errors are std::runtime_error with the
// message batchman prints; nothing is written when a call fails.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/pattern_file.h"
#include "lib/nets/files.h"
#include "lib/nets/init.h"
#include "lib/nets/learning_function.h"
#include "lib/nets/order.h"
#include "lib/nets/pattern_data.h"
#include "lib/nets/pattern_order.h"
#include "lib/nets/random.h"
#include "lib/nets/training.h"

namespace batch {

// saveResult's arguments after the file name, with batchman's defaults.
struct ResultRequest {
  int start = 1;
  std::optional<int> end;     // none: PAT of the current set
  bool include_input = true;  // batchman's default (SNNS's kernel: FALSE)
  bool include_output = false;
  bool append = false;        // "append"; anything else creates
};

class SnnsSession {
 public:
  // SNNS's kernel keeps at most this many pattern sets (NO_OF_PAT_SETS).
  static constexpr int kMaxPatternSets = 5;

  SnnsSession();
  ~SnnsSession();
  SnnsSession(const SnnsSession&) = delete;
  SnnsSession& operator=(const SnnsSession&) = delete;

  // loadNet: the net file at `path`; the learning and update functions
  // become the file's (as SNNS's loader sets them), the learning state
  // starts afresh.
  void load_net(const std::string& path);
  // saveNet: the net as it is now, with the learning and update functions
  // set (written whole or not at all).
  void save_net(const std::string& path);

  // loadPattern: the new set becomes the current one; returns the number
  // of sets in memory.
  int load_patterns(const std::string& path);
  // setPattern: a set loaded before (by the name it was loaded with).
  void set_patterns(const std::string& path);
  // delPattern: returns the number of sets left; the current set is then
  // the first one if the deleted one was current.
  int delete_patterns(const std::string& path);
  // The current set's name (empty: none).
  std::string current_patterns() const;
  // PAT: patterns of the current set (0 without one).
  int pattern_count();

  // setLearnFunc with its positional parameters (batchman's defaults already
  // applied: at least one, the first 0.2 when none given).
  void set_learning_function(const std::string& name, const std::vector<float>& params);
  void set_update_function(const std::string& name);
  void set_init_function(const std::string& name, const std::vector<float>& params);
  // Whether setInitFunc was called since loadNet; initNet() without it
  // (batchman warns) uses 1, -1, 0, ... as parameters.
  bool init_function_set() const { return init_set_; }
  void init_net();
  // resetNet(): every unit's activation back to its initial activation.
  void reset_net();
  // trainNet() and testNet(): SSE, MSE, SSEPU as batchman computes them.
  nets::Errors train();
  nets::Errors test();
  void save_result(const std::string& path, const ResultRequest& request);

  void set_shuffle(bool on);
  void set_sub_shuffle(bool on);
  // setSubPattern's integers, four per variable dimension.
  void set_sub_patterns(const std::vector<int>& args);
  // setSeed(n); none: setSeed() (the clock).
  void set_seed(std::optional<long> seed);
  // setActFunc(type, name): type 0 = every unit, else SNNS's topological
  // type number (1 input, 2 output, 3 hidden, 4 dual, 5 special, 6 special
  // input, 7 special output, 8 special hidden, 9 special dual).
  void set_activation_function(int unit_type, const std::string& name);
  // jogWeights(minus, plus): every link of a non-special unit gets
  // w += w * (drand48 * (plus - minus) + minus), in float as SNNS does;
  // nothing when minus >= plus.
  void jog_weights(float minus, float plus);

 private:
  struct PatternEntry {
    std::string name;
    snns::PatternSet set;
    std::unique_ptr<nets::PatternData> data;  // cut with the scheme `cut_with`
    std::vector<nets::SubPatternDimension> cut_with;
  };

  const nets::LoadedNet& loaded() const;
  nets::PatternData& current_data();
  nets::LearningFunction& learning();
  void restart_order();
  void seed_from_clock_once();
  // The pattern order one learn or test call of the current function draws.
  const std::vector<int>& order_for(const nets::PatternData& patterns);
  nets::NetUpdate& net_update();
  int find_set(const std::string& path) const;

  std::optional<nets::LoadedNet> loaded_;
  nets::Network net_;
  nets::NetState state_;

  std::vector<PatternEntry> sets_;
  int current_ = -1;

  std::string learn_name_;
  std::vector<float> learn_params_{0.2f};
  std::unique_ptr<nets::LearningFunction> learning_;
  bool learning_ran_ = false;  // a cycle or test ran with learning_

  std::string update_name_;
  bool update_requested_ = false;  // setUpdateFunc was called (else the file's, as update_function_for picks)
  std::optional<nets::NetUpdate> update_;

  std::string init_name_ = "Randomize_Weights";  // SNNS's default init function
  std::vector<float> init_params_;
  bool init_set_ = false;

  bool shuffle_ = false, sub_shuffle_ = false;
  nets::SubPatternOptions sub_patterns_;

  nets::Drand48 random_;
  bool seeded_ = false;
  std::unique_ptr<nets::PatternOrder> order_;
};

// SNNS's init function names (its kernel function table), for "Unknown
// init function name" as against one we do not support.
bool is_snns_init_function(const std::string& name);

}  // namespace batch

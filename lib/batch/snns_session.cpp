#include "lib/batch/snns_session.h"

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "formats/network_file.h"
#include "formats/result_file.h"
#include "formats/timestamp.h"
#include "lib/cli/io.h"

namespace batch {
namespace {

// glibc's drand48 state before any srand48 (X = 0x1234ABCD330E): what a
// shuffled run draws from when the program never calls setSeed.
constexpr long kUnseeded = 0x1234ABCD;

// The functions whose learning state lives on between cycles (SNNS keeps it
// on the links and units): the others start every cycle from the net alone.
bool keeps_state(const std::string& name) {
  static const char* const stateless[] = {"Std_Backpropagation", "BackpropBatch", "BackpropWeightDecay",
                                          "BackpropChunk"};
  return std::find(std::begin(stateless), std::end(stateless), name) == std::end(stateless);
}

// batchman hands every learning function all its 28 parameters and each
// reads as many as it has, so values given beyond those are ignored there;
// make_learning_function refuses them, so they are dropped here.
std::unique_ptr<nets::LearningFunction> make_function(const std::string& name, std::vector<float> params) {
  for (;;) {
    try {
      return nets::make_learning_function(name, params);
    } catch (const std::runtime_error& e) {
      if (params.empty() || std::string(e.what()).find(" takes at most ") == std::string::npos) throw;
      params.pop_back();
    }
  }
}

std::string read_file(const std::string& path) {
  try {
    return cli::read_input(path).text;
  } catch (const std::runtime_error&) {
    // The kernel's message for a file it cannot open (KRERR_FILE_OPEN).
    throw std::runtime_error("SNNS-Kernel Error: Can't open file");
  }
}

const std::vector<int> kUnusedOrder;

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

bool is_snns_init_function(const std::string& name) {
  static const char* const names[] = {
      "Randomize_Weights", "ART1_Weights",    "ART2_Weights",         "ARTMAP_Weights",      "CC_Weights",
      "ClippHebb",         "CPN_Weights_v3.2", "CPN_Weights_v3.3",    "CPN_Rand_Pat",        "DLVQ_Weights",
      "Hebb",              "Hebb_Fixed_Act",  "JE_Weights",           "Kohonen_Rand_Pat",    "Kohonen_Weights_v3.2",
      "Kohonen_Const",     "PseudoInv",       "Random_Weights_Perc",  "RBF_Weights",         "RBF_Weights_Kohonen",
      "RBF_Weights_Redo",  "RM_Random_Weights", "ENZO_noinit"};
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

SnnsSession::SnnsSession() : random_(kUnseeded) { restart_order(); }
SnnsSession::~SnnsSession() = default;

const nets::LoadedNet& SnnsSession::loaded() const {
  // SNNS's kernel has no units then; its calls fail or do nothing.
  if (!loaded_) throw std::runtime_error("no net loaded (loadNet first)");
  return *loaded_;
}

void SnnsSession::restart_order() {
  order_ = std::make_unique<nets::PatternOrder>(nets::PatternOrderOptions{shuffle_, sub_shuffle_}, random_);
}

void SnnsSession::seed_from_clock_once() {
  if (seeded_) return;
  random_.seed48(static_cast<long>(std::time(nullptr)));
  seeded_ = true;
}

void SnnsSession::load_net(const std::string& path) {
  nets::LoadedNet fresh = nets::load_net(read_file(path), path);
  loaded_ = std::move(fresh);
  net_ = loaded_->net;
  state_ = net_.loaded_state();
  // SNNS's loader sets the file's learning and update functions; the net is
  // new, so every learning state starts again.
  learn_name_ = loaded_->file.learning_function;
  update_name_ = loaded_->file.update_function;
  update_requested_ = false;
  learning_.reset();
  update_.reset();
  init_set_ = false;
}

void SnnsSession::save_net(const std::string& path) {
  loaded();
  nets::LoadedNet& l = *loaded_;
  l.file.learning_function = learn_name_;
  l.file.update_function = update_name_;
  cli::write_output(path, nets::net_text(l, net_, state_));
}

int SnnsSession::find_set(const std::string& path) const {
  for (size_t i = 0; i < sets_.size(); ++i)
    if (sets_[i].name == path) return static_cast<int>(i);
  throw std::runtime_error("Pattern file not yet loaded");
}

int SnnsSession::load_patterns(const std::string& path) {
  if (static_cast<int>(sets_.size()) >= kMaxPatternSets)
    throw std::runtime_error("SNNS-Kernel Error: No more free pattern sets available");
  PatternEntry entry;
  entry.name = path;
  entry.set = snns::read_pattern_file(read_file(path), path);
  entry.data = std::make_unique<nets::PatternData>(nets::PatternData::from_set(entry.set, path, sub_patterns_));
  entry.cut_with = sub_patterns_.dimensions;
  sets_.push_back(std::move(entry));
  current_ = static_cast<int>(sets_.size()) - 1;
  restart_order();
  return static_cast<int>(sets_.size());
}

void SnnsSession::set_patterns(const std::string& path) {
  current_ = find_set(path);
  restart_order();
}

int SnnsSession::delete_patterns(const std::string& path) {
  const int i = find_set(path);
  sets_.erase(sets_.begin() + i);
  if (current_ == i)
    current_ = 0;
  else if (current_ > i)
    --current_;
  if (sets_.empty()) current_ = -1;
  restart_order();
  return static_cast<int>(sets_.size());
}

std::string SnnsSession::current_patterns() const { return current_ < 0 ? std::string() : sets_[current_].name; }

nets::PatternData& SnnsSession::current_data() {
  if (current_ < 0) throw std::runtime_error("SNNS-Kernel Error: No current pattern set defined");
  PatternEntry& e = sets_[current_];
  const auto same = [](const nets::SubPatternDimension& a, const nets::SubPatternDimension& b) {
    return a.input_size == b.input_size && a.input_step == b.input_step && a.output_size == b.output_size &&
           a.output_step == b.output_step;
  };
  const auto& want = sub_patterns_.dimensions;
  if (!std::equal(want.begin(), want.end(), e.cut_with.begin(), e.cut_with.end(), same)) {
    e.data = std::make_unique<nets::PatternData>(nets::PatternData::from_set(e.set, e.name, sub_patterns_));
    e.cut_with = want;
    restart_order();
  }
  return *e.data;
}

int SnnsSession::pattern_count() { return current_ < 0 ? 0 : current_data().pattern_count(); }

void SnnsSession::set_learning_function(const std::string& name, const std::vector<float>& params) {
  if (name == learn_name_ && learning_ && learning_ran_ && params != learn_params_ && keeps_state(name))
    throw std::runtime_error("new parameters for " + name + ", which keeps its learning state between cycles, "
                             "are not supported yet (SNNS goes on with that state)");
  if (name == learn_name_ && learning_ && params == learn_params_) return;
  // A new name sets SNNS's "learning function changed" flag: the new
  // function initialises its state at its first cycle, as a fresh one does.
  learning_ = make_function(name, params);
  learning_ran_ = false;
  learn_name_ = name;
  learn_params_ = params;
}

nets::LearningFunction& SnnsSession::learning() {
  if (!learning_) {
    learning_ = make_function(learn_name_, learn_params_);
    learning_ran_ = false;
  }
  return *learning_;
}

void SnnsSession::set_update_function(const std::string& name) {
  const std::vector<std::string> known = nets::update_function_names();
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw std::runtime_error("update function not supported: " + name + " (supported: " + joined(known) + ")");
  if (name == update_name_) return;
  update_name_ = name;
  update_requested_ = true;
  update_.reset();
  // SNNS sets "network initialised" when the update function changes.
  if (learning_) learning_->network_initialised();
}

nets::NetUpdate& SnnsSession::net_update() {
  if (!update_) {
    const nets::UpdateFunction f = nets::update_function_for(loaded(), update_requested_ ? update_name_ : "");
    update_.emplace(net_, f);
  }
  return *update_;
}

void SnnsSession::set_init_function(const std::string& name, const std::vector<float>& params) {
  const std::vector<std::string> known = nets::init_function_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    throw std::runtime_error("init function not supported: " + name + " (supported: " + joined(known) + ")");
  }
  init_name_ = name;
  init_params_ = params;
  init_set_ = true;
}

void SnnsSession::init_net() {
  loaded();
  if (!init_set_) {
    // batchman's defaults (1, -1, 0, ...) over as many parameters as the
    // last setInitFunc gave.
    for (size_t i = 0; i < init_params_.size(); ++i) init_params_[i] = i == 0 ? 1.0f : (i == 1 ? -1.0f : 0.0f);
    init_set_ = true;
  }
  const nets::InitSpec spec = nets::InitSpec::from_snns(init_name_, init_params_);
  // Randomize_Weights and JE_Weights seed from the clock if nothing seeded
  // the generator before (init.h).
  if (init_name_ != "Random_Weights_Perc") seed_from_clock_once();
  nets::initialise(spec, net_, state_, random_);
  if (learning_) learning_->network_initialised();
}

void SnnsSession::reset_net() {
  if (!loaded_) return;  // SNNS: nothing to reset
  for (int u = 0; u < net_.unit_count; ++u) {
    state_.act[u] = net_.initial_act[u];
    state_.out[u] = nets::output(net_.out_func[u], state_.act[u]);
  }
}

const std::vector<int>& SnnsSession::order_for(const nets::PatternData& patterns) {
  if (auto* je = dynamic_cast<nets::JeTrainer*>(learning_.get())) {
    // The JE_ functions prepare an order over patterns 0 .. B and ignore it
    // (ELMAN.md §5.1, §10): B = (int)p3 for JE_Rprop unless 0, else N - 1.
    int last = patterns.pattern_count() - 1;
    if (auto* o = std::get_if<nets::RpropOptions>(&je->spec().options)) {
      const int block = static_cast<int>(o->decay_exponent);
      if (block != 0) last = block;
    }
    order_->prepare(patterns, 0, last);
    return kUnusedOrder;
  }
  return order_->next(patterns);
}

nets::Errors SnnsSession::train() {
  loaded();
  nets::PatternData& p = current_data();
  nets::check_fits(net_, p, sets_[current_].name);
  nets::LearningFunction& f = learning();
  f.check(net_, p);
  const float sse = f.train_cycle(net_, state_, p, order_for(p));
  learning_ran_ = true;
  if (update_) update_->net_sorted();
  return nets::Errors::of(sse, p.count, static_cast<int>(net_.outputs.size()));
}

nets::Errors SnnsSession::test() {
  loaded();
  nets::PatternData& p = current_data();
  nets::check_fits(net_, p, sets_[current_].name);
  nets::LearningFunction& f = learning();
  f.check(net_, p);
  const float sse = f.test(net_, state_, p, order_for(p));
  learning_ran_ = true;
  if (update_) update_->net_sorted();
  return nets::Errors::of(sse, p.count, static_cast<int>(net_.outputs.size()));
}

void SnnsSession::save_result(const std::string& path, const ResultRequest& request) {
  loaded();
  nets::PatternData& p = current_data();
  const int n = p.pattern_count();
  const int end = request.end.value_or(n);
  if (n == 0) throw std::runtime_error("SNNS-Kernel Error: No patterns defined");
  if (request.start < 1 || end < request.start || end > n)
    throw std::runtime_error("SNNS-Kernel Error: Invalid pattern number");
  nets::check_fits(net_, p, sets_[current_].name);
  nets::NetUpdate& update = net_update();
  // SNNS prepares an order over the range it does not use (drawing where
  // shuffling), then updates the net once per sub-pattern in file order.
  order_->prepare(p, request.start - 1, end - 1);
  nets::ResultOptions options;
  options.start = request.start;
  options.end = end;
  options.include_input = request.include_input;
  options.include_target = request.include_output;
  const std::string text =
      snns::write_result_file(nets::result_file(net_, update, state_, p, options, random_), snns::generated_at_now());
  if (request.append)
    cli::append_output(path, text);
  else
    cli::write_output(path, text);
}

void SnnsSession::set_shuffle(bool on) {
  if (on == shuffle_) return;
  shuffle_ = on;
  restart_order();
}

void SnnsSession::set_sub_shuffle(bool on) {
  if (on == sub_shuffle_) return;
  sub_shuffle_ = on;
  restart_order();
}

void SnnsSession::set_sub_patterns(const std::vector<int>& args) { sub_patterns_ = nets::SubPatternOptions::from_snns(args); }

void SnnsSession::set_seed(std::optional<long> seed) {
  if (!seed) {
    random_.seed48(static_cast<long>(std::time(nullptr)));
    seeded_ = true;
  } else if (*seed != 0) {
    random_.seed48(*seed);
    seeded_ = true;
  } else {
    seed_from_clock_once();  // krui_setSeedNo(0): only if never seeded
  }
}

void SnnsSession::set_activation_function(int unit_type, const std::string& name) {
  if (!loaded_) return;  // SNNS: no units to change
  nets::ActFunc f;
  try {
    f = nets::parse_act_func(name);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("activation function not supported: " + name);
  }
  for (int u = 0; u < net_.unit_count; ++u) {
    const int fu = net_.file_unit.empty() ? u : net_.file_unit[u];
    snns::Unit& unit = loaded_->file.units[fu];
    // SNNS's topological type numbers follow the `st` codes' order from 1.
    const int type = static_cast<int>(unit.role) + 1;
    if (unit_type != 0 && type != unit_type) continue;
    net_.act_func[u] = f;
    unit.act_func = name;
  }
}

void SnnsSession::jog_weights(float minus, float plus) {
  if (!loaded_ || minus >= plus) return;  // SNNS: KRERR_PARAMETERS, which batchman ignores
  const float range = plus - minus;
  for (int u = 0; u < net_.unit_count; ++u) {
    if (net_.special[u] || net_.kind[u] == nets::Kind::Context) continue;  // IS_SPECIAL_UNIT (sh included)
    for (int l = net_.link_begin[u]; l < net_.link_begin[u + 1]; ++l) {
      const float noise = static_cast<float>(random_.drand48()) * range + minus;
      net_.weight[l] = net_.weight[l] + net_.weight[l] * noise;
    }
  }
}

}  // namespace batch

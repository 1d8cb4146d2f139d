#include "lib/nets/training_run.h"

#include <functional>
#include <stdexcept>

#include "formats/result_file.h"
#include "formats/timestamp.h"

namespace nets {
namespace {

// Hands the user's observer everything, and computes the training set's
// result file after the last cycle, before that cycle's test, where SNNS's
// saveResult stands in the program (its draws come before the test's).
class ResultBeforeFinalTest : public SessionObserver {
 public:
  ResultBeforeFinalTest(SessionObserver& user, std::function<void(const Network&, const NetState&)> at_last)
      : user_(user), at_last_(std::move(at_last)) {}
  void checkpoint(int cycle, const Network& net, const NetState& state) override {
    user_.checkpoint(cycle, net, state);
  }
  void last_cycle_trained(const Network& net, const NetState& state) override { at_last_(net, state); }
  bool stop_after(int cycle, const Errors& train) override { return user_.stop_after(cycle, train); }

 private:
  SessionObserver& user_;
  std::function<void(const Network&, const NetState&)> at_last_;
};

}  // namespace

TrainingRun::TrainingRun(TrainingRunInputs inputs, TrainingRunOptions options)
    : in_(std::move(inputs)),
      options_(std::move(options)),
      random_(options_.seed),
      order_(PatternOrderOptions{options_.shuffle, options_.sub_shuffle}, random_) {
  learning_ = learning_function_for(in_.net, options_.learn_func, options_.learn_params, options_.setup);
  update_ = update_function_for(in_.net, options_.update_func);
  in_.net.file.learning_function = learning_->name();
  in_.net.file.update_function = update_.name();
  check_fits(in_.net.net, in_.train, in_.train_name);
  learning_->check(in_.net.net, in_.train);
  if (in_.test) {
    check_fits(in_.net.net, *in_.test, in_.test_name);
    learning_->check(in_.net.net, *in_.test);
  }
  if (options_.session.keep_best && !in_.test) throw std::invalid_argument("keeping the best net needs a test set");
  start_ = {in_.net.net, in_.net.net.loaded_state()};
  if (options_.init) {
    initialise(*options_.init, start_.net, start_.state, random_);
    learning_->network_initialised();
  }
}

std::string TrainingRun::net_text(const Network& net, const NetState& state) const {
  return nets::net_text(in_.net, net, state);
}

std::string TrainingRun::result_text(const Network& net, NetState state, const PatternData& patterns) {
  // saveResult prepares a pattern order it does not use (drawing where shuffling).
  order_.next(patterns);
  NetUpdate update(net, update_);
  ResultOptions options;
  options.include_input = options.include_target = true;
  return snns::write_result_file(result_file(net, update, state, patterns, options, random_),
                                 snns::generated_at_now());
}

TrainingRunOutcome TrainingRun::train(SessionObserver& observer) {
  TrainingRunOutcome outcome;
  TrainingSessionOptions session = options_.session;
  session.test = in_.test ? &*in_.test : nullptr;
  ResultBeforeFinalTest hooks(observer, [&](const Network& net, const NetState& state) {
    if (options_.train_result) outcome.train_result = result_text(net, state, in_.train);
  });
  outcome.training = run_training(*learning_, start_.net, start_.state, in_.train, session, order_, hooks);
  const TrainingOutcome& t = outcome.training;
  if (t.stopped) return outcome;
  if (options_.train_result && !outcome.train_result)
    outcome.train_result = result_text(t.final.net, t.final.state, in_.train);
  if (options_.test_result && t.after_test) outcome.test_result = result_text(t.final.net, *t.after_test, *in_.test);
  return outcome;
}

}  // namespace nets

#include "lib/control/rollout.h"

#include <stdexcept>

namespace control {
namespace {

// The beta draws and the noise come from streams of their own, apart from
// the trial's other draws of the same seed (floor, push time, sensor noise).
constexpr std::uint64_t kStream = 0xd1b54a32d192ed03ULL;

}  // namespace

ExpertRollout::ExpertRollout(robot::GaitController& expert, robot::GaitController* learner,
                             const RolloutOptions& options)
    : expert_(expert), learner_(learner), options_(options), choice_(options.seed ^ kStream), noise_(~(options.seed ^ kStream)) {
  if (!(options.beta >= 0 && options.beta <= 1)) throw std::invalid_argument("beta must be in [0, 1]");
  if (!learner && options.beta != 1) throw std::invalid_argument("beta below 1 needs a learner");
  if (!(options.command_noise_deg >= 0)) throw std::invalid_argument("command noise must not be negative");
}

robot::Angles ExpertRollout::targets(const robot::Observation& observation) {
  label_ = expert_.targets(observation);
  robot::Angles executed = label_;
  if (learner_) {
    const robot::Angles own = learner_->targets(observation);
    // 53 random bits as a number in [0, 1): the same draws with any library.
    const double u = (choice_() >> 11) * 0x1.0p-53;
    if (u >= options_.beta) executed = own;
  }
  if (options_.command_noise_deg > 0)
    for (double& a : executed) a += robot::rad(options_.command_noise_deg) * noise_();
  return executed;
}

}  // namespace control

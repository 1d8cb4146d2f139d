#pragma once
// Statistics of survival counts (k of n walks did not fall): a confidence
// interval for one rate and Fisher's exact test between two. Every function
// throws std::invalid_argument for a count below 0 or successes > trials.
namespace stats {

struct Interval {
  double lo, hi;
};

// The Wilson score interval of the rate successes / trials at `confidence`
// (0 < confidence < 1): centre (p + z²/2n) / (1 + z²/n), half-width
// z / (1 + z²/n) · sqrt(p(1-p)/n + z²/4n²), with p = successes / trials,
// n = trials and z the standard normal quantile at 1 - (1 - confidence) / 2
// (1.959964 for 0.95). lo is exactly 0 for 0 successes and hi exactly 1 for
// trials successes. Throws std::invalid_argument for trials = 0.
Interval wilson_interval(int successes, int trials, double confidence = 0.95);

// The one-sided p-value of Fisher's exact test for "A's success rate is
// greater than B's": with the 2×2 table's margins fixed, the probability that
// A has a_successes or more successes, A's successes following the
// hypergeometric distribution (a_successes + b_successes successes among
// a_trials + b_trials, a_trials drawn). 1 when A has no trials or B none.
double fisher_greater(int a_successes, int a_trials, int b_successes, int b_trials);

// The two-sided p-value of Fisher's exact test (as R's fisher.test): the sum
// of the hypergeometric probabilities (margins as above) of every table no
// more probable than the observed one, a table counting as equally probable
// within a relative 1e-7 (ties that rounding would split).
double fisher_two_sided(int a_successes, int a_trials, int b_successes, int b_trials);

}  // namespace stats

// Wilson intervals and Fisher exact tests against textbook values, the closed
// form and a brute-force sum over all tables.
#include "lib/stats/survival.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using stats::fisher_greater;
using stats::fisher_two_sided;
using stats::wilson_interval;

constexpr double kZ95 = 1.959963984540054;

// The Wilson interval written out for z, independent of the library's code path.
stats::Interval closed_form(double s, double n, double z) {
  const double p = s / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  return {centre - half, centre + half};
}

TEST(Wilson, NoSuccessesOfTenIsZeroToZSquaredOverNPlusZSquared) {
  const stats::Interval ci = wilson_interval(0, 10);
  EXPECT_EQ(ci.lo, 0.0);
  // p = 0: centre = half = (z²/2n) / (1 + z²/n), so hi = z² / (n + z²).
  EXPECT_NEAR(ci.hi, kZ95 * kZ95 / (10 + kZ95 * kZ95), 1e-15);
  EXPECT_NEAR(ci.hi, 0.2775327998628892, 1e-15);
}

TEST(Wilson, TenOfTenMirrorsNoneOfTen) {
  const stats::Interval ci = wilson_interval(10, 10);
  EXPECT_EQ(ci.hi, 1.0);
  EXPECT_NEAR(ci.lo, 10 / (10 + kZ95 * kZ95), 1e-15);
}

TEST(Wilson, FiveOfTenIsCentredOnAHalf) {
  const stats::Interval ci = wilson_interval(5, 10);
  // p = 1/2: centre 1/2, half-width z/(1 + z²/n) · sqrt(1/4n + z²/4n²).
  const double half = kZ95 / (1 + kZ95 * kZ95 / 10) * std::sqrt(1.0 / 40 + kZ95 * kZ95 / 400);
  EXPECT_NEAR(ci.lo, 0.5 - half, 1e-15);
  EXPECT_NEAR(ci.hi, 0.5 + half, 1e-15);
  EXPECT_NEAR(ci.lo, 0.236593090512564, 1e-14);
}

TEST(Wilson, EveryCountOfFortyMatchesTheClosedForm) {
  for (int s = 0; s <= 40; ++s) {
    const stats::Interval ci = wilson_interval(s, 40);
    const stats::Interval expected = closed_form(s, 40, kZ95);
    EXPECT_NEAR(ci.lo, expected.lo, 1e-14) << s;
    EXPECT_NEAR(ci.hi, expected.hi, 1e-14) << s;
    EXPECT_LE(ci.lo, s / 40.0);
    EXPECT_GE(ci.hi, s / 40.0);
  }
}

TEST(Wilson, OtherConfidencesUseTheirNormalQuantile) {
  const stats::Interval ci = wilson_interval(7, 20, 0.99);
  const stats::Interval expected = closed_form(7, 20, 2.5758293035489004);
  EXPECT_NEAR(ci.lo, expected.lo, 1e-14);
  EXPECT_NEAR(ci.hi, expected.hi, 1e-14);
  EXPECT_LT(ci.lo, wilson_interval(7, 20).lo);
}

TEST(Wilson, FailuresMirrorSuccesses) {
  for (int s = 0; s <= 13; ++s) {
    const stats::Interval a = wilson_interval(s, 13), b = wilson_interval(13 - s, 13);
    EXPECT_NEAR(a.lo, 1 - b.hi, 1e-15) << s;
    EXPECT_NEAR(a.hi, 1 - b.lo, 1e-15) << s;
  }
}

TEST(Wilson, BadArgumentsThrow) {
  EXPECT_THROW(wilson_interval(0, 0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(11, 10), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 10), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, -10), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 10, 1.0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 10, 0.0), std::invalid_argument);
}

TEST(Fisher, LadyTastingTea) {
  // 3 of 4 cups right against 1 of 4: the tables 3-1 and 4-0 have 16 + 1 of
  // C(8, 4) = 70 ways; two-sided adds the mirror tables 1-3 and 0-4.
  EXPECT_NEAR(fisher_greater(3, 4, 1, 4), 17.0 / 70, 1e-15);
  EXPECT_NEAR(fisher_two_sided(3, 4, 1, 4), 34.0 / 70, 1e-15);
  EXPECT_NEAR(fisher_greater(4, 4, 0, 4), 1.0 / 70, 1e-15);
  EXPECT_NEAR(fisher_greater(1, 4, 3, 4), 69.0 / 70, 1e-15);
}

TEST(Fisher, TablesWithoutChoiceHavePOne) {
  EXPECT_EQ(fisher_greater(0, 10, 0, 10), 1.0);
  EXPECT_EQ(fisher_greater(10, 10, 10, 10), 1.0);
  EXPECT_EQ(fisher_greater(3, 5, 0, 0), 1.0);
  EXPECT_EQ(fisher_two_sided(0, 0, 4, 9), 1.0);
  EXPECT_EQ(fisher_two_sided(0, 0, 0, 0), 1.0);
}

long double binomial_coefficient(int n, int k) {
  long double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// Every table with the observed margins, by products of binomial
// coefficients: P(A has x) = C(na, x) C(nb, K - x) / C(na + nb, K).
struct BruteForce {
  long double greater = 0, two_sided = 0;
};

BruteForce brute_force(int a, int na, int b, int nb) {
  const int k = a + b;
  const long double all = binomial_coefficient(na + nb, k);
  std::vector<long double> p;
  for (int x = 0; x <= na; ++x) p.push_back(k - x >= 0 && k - x <= nb ? binomial_coefficient(na, x) * binomial_coefficient(nb, k - x) / all : 0);
  BruteForce r;
  for (int x = 0; x <= na; ++x) {
    if (x >= a) r.greater += p[x];
    if (p[x] > 0 && p[x] <= p[a] * (1 + 1e-7L)) r.two_sided += p[x];
  }
  return r;
}

TEST(Fisher, EqualsTheSumOverAllTablesForEveryCount) {
  for (int n : {20, 40}) {
    for (int a = 0; a <= n; ++a) {
      for (int b = 0; b <= n; ++b) {
        const BruteForce expected = brute_force(a, n, b, n);
        const double greater = fisher_greater(a, n, b, n), two_sided = fisher_two_sided(a, n, b, n);
        EXPECT_NEAR(greater, static_cast<double>(expected.greater), 1e-12 * static_cast<double>(expected.greater))
            << a << "/" << n << " vs " << b << "/" << n;
        EXPECT_NEAR(two_sided, static_cast<double>(expected.two_sided),
                    1e-12 * static_cast<double>(expected.two_sided))
            << a << "/" << n << " vs " << b << "/" << n;
      }
    }
  }
}

TEST(Fisher, EqualsTheSumOverAllTablesForUnequalColumns) {
  for (int a = 0; a <= 20; ++a) {
    for (int b = 0; b <= 40; b += 3) {
      const BruteForce expected = brute_force(a, 20, b, 40);
      EXPECT_NEAR(fisher_greater(a, 20, b, 40), static_cast<double>(expected.greater),
                  1e-12 * static_cast<double>(expected.greater)) << a << " " << b;
      EXPECT_NEAR(fisher_two_sided(a, 20, b, 40), static_cast<double>(expected.two_sided),
                  1e-12 * static_cast<double>(expected.two_sided)) << a << " " << b;
    }
  }
}

TEST(Fisher, Symmetries) {
  for (int a = 0; a <= 12; ++a) {
    for (int b = 0; b <= 15; ++b) {
      const double two = fisher_two_sided(a, 12, b, 15);
      // Which side is A, and which outcome is success, does not matter two-sided.
      EXPECT_NEAR(two, fisher_two_sided(b, 15, a, 12), 1e-14);
      EXPECT_NEAR(two, fisher_two_sided(12 - a, 12, 15 - b, 15), 1e-14);
      // A's failures above B's is B's successes above A's.
      EXPECT_NEAR(fisher_greater(12 - a, 12, 15 - b, 15), fisher_greater(b, 15, a, 12), 1e-14);
      // P(A >= a) + P(A <= a) = 1 + P(A = a); B at least b is A at most a.
      if (a < 12 && b > 0) {
        const double observed = fisher_greater(a, 12, b, 15) - fisher_greater(a + 1, 12, b - 1, 15);
        EXPECT_NEAR(fisher_greater(a, 12, b, 15) + fisher_greater(b, 15, a, 12), 1 + observed, 1e-14);
      }
      // The tail away from the mode holds only tables no more probable than the observed one.
      EXPECT_LE(std::min(fisher_greater(a, 12, b, 15), fisher_greater(b, 15, a, 12)), two + 1e-15);
    }
  }
}

TEST(Fisher, BadArgumentsThrow) {
  EXPECT_THROW(fisher_greater(5, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(fisher_greater(1, 4, 5, 4), std::invalid_argument);
  EXPECT_THROW(fisher_greater(-1, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(fisher_greater(1, 4, 1, -4), std::invalid_argument);
  EXPECT_THROW(fisher_two_sided(5, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(fisher_two_sided(1, 4, -1, 4), std::invalid_argument);
}

}  // namespace

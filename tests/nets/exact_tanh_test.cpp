// tanh_exact must equal (float)std::tanh((double)x) for every float: checked
// on tens of millions of inputs, dense where the approximation switches
// branch or saturates, and on the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "lib/nets/exact_tanh.h"

namespace {

float reference(float x) { return static_cast<float>(std::tanh(static_cast<double>(x))); }

std::uint32_t bits_of(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

float float_of(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

// Counts the inputs whose result differs from the reference in any bit
// (NaN must stay NaN), reporting the first few.
long mismatches(void (*f)(const float*, float*, int), const std::vector<float>& x) {
  std::vector<float> y(x.size());
  // Calls of 10 (the paper's hidden layer) and odd sizes, so partial groups are exercised.
  for (size_t begin = 0, size = 10; begin < x.size(); begin += size, size = size == 10 ? 1001 : 10) {
    const size_t count = std::min<size_t>(size, x.size() - begin);
    f(x.data() + begin, y.data() + begin, static_cast<int>(count));
  }
  long bad = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const float want = reference(x[i]);
    const bool same = std::isnan(want) ? std::isnan(y[i]) : bits_of(y[i]) == bits_of(want);
    if (!same && ++bad <= 5)
      ADD_FAILURE() << "x = " << x[i] << " (0x" << std::hex << bits_of(x[i]) << std::dec << "): got " << y[i]
                    << ", want " << want;
  }
  return bad;
}

using Tanh = void (*)(const float*, float*, int);

// Every version this CPU can run: the dispatcher and each vector width.
std::vector<Tanh> versions() {
  std::vector<Tanh> v = {nets::tanh_exact, nets::tanh_exact_portable};
  if (__builtin_cpu_supports("avx2")) v.push_back(nets::tanh_exact_avx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) v.push_back(nets::tanh_exact_avx512);
  return v;
}

long mismatches(const std::vector<float>& x) {
  long bad = 0;
  for (Tanh f : versions()) bad += mismatches(f, x);
  return bad;
}

// Every float from `from` upwards, `count` of them, and their negatives.
void add_run(std::vector<float>& x, float from, int count) {
  std::uint32_t b = bits_of(from);
  for (int i = 0; i < count; ++i, ++b) {
    x.push_back(float_of(b));
    x.push_back(-float_of(b));
  }
}

TEST(ExactTanh, UniformOverTheTrainingRange) {
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<float> in(-20.0f, 20.0f);
  std::vector<float> x(16'000'000);
  for (float& v : x) v = in(random);
  EXPECT_EQ(mismatches(x), 0);
}

TEST(ExactTanh, NearZeroLogUniform) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<float> exponent(-40.0f, 2.0f);
  std::vector<float> x(4'000'000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = (i % 2 ? -1.0f : 1.0f) * std::exp2(exponent(random));
  EXPECT_EQ(mismatches(x), 0);
}

TEST(ExactTanh, AnyBitPattern) {
  std::mt19937 random(42);
  std::vector<float> x(4'000'000);
  for (float& v : x) v = float_of(static_cast<std::uint32_t>(random()));
  EXPECT_EQ(mismatches(x), 0);
}

TEST(ExactTanh, EveryFloatAroundTheBranchesAndSaturation) {
  std::vector<float> x;
  add_run(x, std::nextafter(0.125f, 0.0f) - 1e-4f, 200'000);  // the switch from the series to exp
  add_run(x, 9.0f, 300'000);                                  // where the result becomes 1.0f
  add_run(x, 19.99f, 20'000);                                 // the clamp at 20
  add_run(x, 0.0f, 100'000);                                  // zero and the subnormals
  add_run(x, 0.5f, 200'000);
  EXPECT_EQ(mismatches(x), 0);
}

TEST(ExactTanh, InPlace) {
  // Zero and NaN take the std::tanh path, among lanes that do not.
  const std::vector<float> x = {0.3f, 0.0f, -2.5f, std::numeric_limits<float>::quiet_NaN(), 7.0f, -0.0f, 1e-30f};
  for (Tanh f : versions()) {
    std::vector<float> y = x;
    f(y.data(), y.data(), static_cast<int>(y.size()));
    for (size_t i = 0; i < x.size(); ++i) {
      const float want = reference(x[i]);
      if (std::isnan(want)) EXPECT_TRUE(std::isnan(y[i]));
      else EXPECT_EQ(bits_of(y[i]), bits_of(want)) << "x = " << x[i];
    }
  }
}

TEST(ExactTanh, SpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> x = {0.0f,  -0.0f, inf, -inf, std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                          std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min(),
                          20.0f, -20.0f, 0.125f, -0.125f, 1.0f, -1.0f};
  EXPECT_EQ(mismatches(x), 0);
  for (Tanh f : versions()) {
    float y[2];
    const float z[2] = {0.0f, -0.0f};
    f(z, y, 2);
    EXPECT_FALSE(std::signbit(y[0]));
    EXPECT_TRUE(std::signbit(y[1]));
  }
}

}  // namespace

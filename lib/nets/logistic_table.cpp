#include "lib/nets/logistic_table.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace nets {
namespace {

// make_tbl's parameters: 1000 approximations over [-12, 12], the function
// taken as 0 below -13 and as 1 above 13.
constexpr int approximations = 1000;
constexpr double min_x = -12.0, max_x = 12.0, minus_border = -13.0, plus_border = 13.0;
// The lookup's constants as make_tbl prints them into sigmoid.tbl: the
// scale 1000/24 with "%#.10g" (so 41.66666667, not 1000/24 exactly), the
// index offset 1000/2 and the indices of the two borders,
// (int)(-13 * scale) + 500 and (int)(13 * scale) + 500.
constexpr double scale = 41.66666667;
constexpr int index_offset = 500, min_index = -41, max_index = 1041;

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// A value as it reaches SNNS's table: printed with "%.8g", read back by the
// C compiler as a double literal and stored in a float array. The table
// SNNS ships was printed by a C library whose "%.8g" saw nine significant
// digits only and rounded a ninth digit 5 to even, so 89 of its 2002 values
// end one unit lower than correct rounding gives (every value of the
// shipped file follows that rule; correctly rounded, 3 of nettalk's 5200
// result values come out one unit off in their fifth decimal).
float as_literal(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.40e", v);  // far more digits than the ninth depends on
  const char* p = text;
  const bool negative = *p == '-';
  if (negative) ++p;
  long long nine = 0;  // the first nine significant digits
  for (int digits = 0; digits < 9; ++p) {
    if (*p == '.') continue;
    nine = nine * 10 + (*p - '0');
    ++digits;
  }
  int exponent = std::atoi(std::strchr(p, 'e') + 1);
  long long eight = nine / 10;
  const long long ninth = nine % 10;
  if (ninth > 5 || (ninth == 5 && eight % 2 == 1)) ++eight;
  if (eight == 100000000) eight /= 10, ++exponent;
  std::snprintf(text, sizeof text, "%s%llde%d", negative ? "-" : "", eight, exponent - 7);
  return static_cast<float>(std::strtod(text, nullptr));
}

void segment(double x1, double x2, float& m, float& b) {
  const double y1 = logistic(x1), y2 = logistic(x2);
  const double slope = (y2 - y1) / (x2 - x1);
  m = as_literal(slope);
  b = as_literal(y1 - slope * x1);
}

LogisticTable build() {
  LogisticTable t;
  segment(minus_border, min_x, t.m[0], t.b[0]);
  // make_tbl steps x by adding the step, so the segment ends carry its
  // accumulated rounding.
  const double step = (max_x - min_x) / approximations;
  double x = min_x;
  for (int i = 1; i < approximations; ++i) {
    segment(x, x + step, t.m[i], t.b[i]);
    x += step;
  }
  segment(max_x, plus_border, t.m[approximations], t.b[approximations]);
  return t;
}

}  // namespace

const LogisticTable& logistic_table() {
  static const LogisticTable table = build();
  return table;
}

float logistic_tbl(float x) {
  const LogisticTable& t = logistic_table();
  // SNNS truncates x * scale to int toward zero, so both (-0.024, 0) and
  // [0, 0.024) land on segment 500. A product outside int's range converts
  // to INT_MIN on x86 (what SNNS's binaries run on), and adding the offset
  // wraps: both send a huge x, even a positive one, to the 0 below -13.
  const double s = static_cast<double>(x) * scale;
  const std::int32_t truncated =
      s > -2147483649.0 && s < 2147483648.0 ? static_cast<std::int32_t>(s) : INT32_MIN;
  const auto index = static_cast<std::int32_t>(static_cast<std::uint32_t>(truncated) + index_offset);
  if (index < 0) {
    if (index <= min_index) return 0.0f;
    return t.m[0] * x + t.b[0];
  }
  if (index > approximations) {
    if (index >= max_index) return 1.0f;
    return t.m[approximations] * x + t.b[approximations];
  }
  return t.m[index] * x + t.b[index];
}

}  // namespace nets

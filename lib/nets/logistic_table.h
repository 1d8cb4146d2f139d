#pragma once
// Act_LogisticTbl: SNNS's logistic function by table lookup and linear
// interpolation (kernel/sources/tbl_func.c). SNNS builds its table at build
// time with make_tbl, which prints every slope and intercept with "%.8g" into
// a C file of float literals; logistic_table() reproduces that table value
// for value, and logistic_tbl() the lookup's arithmetic.

namespace nets {

struct LogisticTable {
  // Segment 0 is [-13, -12], segments 1 .. 999 step through [-12, 12] by
  // 0.024, segment 1000 is [12, 13].
  static constexpr int segments = 1001;
  float m[segments];  // slope
  float b[segments];  // intercept
};

// The table, built on first use.
const LogisticTable& logistic_table();

// Act_LogisticTbl of x = net input + bias (a float sum, as SNNS forms it).
float logistic_tbl(float x);

}  // namespace nets

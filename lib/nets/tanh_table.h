#pragma once
// The grid and series behind the exact tanh (exact_tanh.cpp explains the
// error bound), shared by every vector width that computes it.
#include <array>
#include <cmath>

namespace nets::tanh_grid {

constexpr double kMargin = 1e-13;  // 40 times the approximation's error bound
constexpr double kGrid = 32.0;     // table steps per unit
constexpr double kLimit = 20.0;    // tanh rounds to 1.0f long before 20
constexpr int kTable = static_cast<int>(kLimit * kGrid) + 1;
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52

// Taylor coefficients of tanh(u)/u in u². For |u| <= 1/64 the first omitted
// term is under 1e-20 relative.
constexpr double kC3 = -1.0 / 3, kC5 = 2.0 / 15, kC7 = -17.0 / 315, kC9 = 62.0 / 2835;

// tanh at the grid points, from libm (within 2 ulp).
inline const std::array<double, kTable>& table() {
  static const std::array<double, kTable> t = [] {
    std::array<double, kTable> v{};
    for (int i = 0; i < kTable; ++i) v[i] = std::tanh(i / kGrid);
    return v;
  }();
  return t;
}

}  // namespace nets::tanh_grid

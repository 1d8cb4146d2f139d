#pragma once
// Mean, sample standard deviation and Student-t confidence interval of a few
// numbers (Table 5's runs).
#include <vector>

namespace stats {

struct Summary {
  int n = 0;
  double mean = 0;
  double sd = 0;          // sample SD (n - 1); 0 for one value
  double lo = 0, hi = 0;  // mean ± t(n-1) · sd / sqrt(n) at the confidence; the mean itself for one value
};

// Throws std::invalid_argument for no values or a confidence outside (0, 1).
Summary summarise(const std::vector<double>& values, double confidence = 0.95);

}  // namespace stats

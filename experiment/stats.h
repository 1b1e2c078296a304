#pragma once
// Summary statistics for the experiment's tables: mean, sample standard deviation (n-1,
// as a reader comparing with the paper's "Std. Dev." would compute it) and percentiles.
#include <vector>

namespace csl::experiment {

struct Summary {
  int count = 0;
  double mean = 0;
  double sd = 0;     // sample standard deviation (n - 1); 0 for fewer than two values
  double min = 0;
  double max = 0;
  double p95 = 0;    // nearest-rank 95th percentile
  double sum = 0;
};

[[nodiscard]] Summary summarise(const std::vector<double>& values);
// Nearest-rank percentile (q in [0, 1]) of `values`; 0 when empty.
[[nodiscard]] double percentile(std::vector<double> values, double q);

}  // namespace csl::experiment

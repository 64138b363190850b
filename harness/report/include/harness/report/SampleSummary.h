#pragma once

#include <cstddef>
#include <vector>

namespace slamsim::harness {

// Descriptive statistics of one metric over repeated runs (seeds) of one parameter point.
// Non-finite values are left out and n counts the rest. With n < 2 the spread and the interval
// are NaN: one run says nothing about them.
struct SampleSummary {
  size_t n = 0;
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1)
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  double ci95_low = 0.0;  // Student-t 95 % confidence interval of the mean
  double ci95_high = 0.0;
};

SampleSummary summarize(const std::vector<double>& values);

// The 0.975 quantile of Student's t with `dof` degrees of freedom (dof >= 1): tabulated to 30,
// then the Cornish-Fisher expansion around the normal quantile (error < 1e-4).
double studentT975(size_t dof);

}  // namespace slamsim::harness

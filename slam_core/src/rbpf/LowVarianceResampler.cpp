#include "slam_core/rbpf/LowVarianceResampler.h"

#include <numeric>

namespace slamsim::core {

std::vector<size_t> lowVarianceResample(const std::vector<double>& weights, size_t count,
                                        SeededRng& rng) {
  std::vector<size_t> chosen;
  if (weights.empty() || count == 0) return chosen;
  chosen.reserve(count);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  const double step = total / static_cast<double>(count);
  double pointer = rng.uniform() * step;
  double cumulative = weights[0];
  size_t i = 0;
  for (size_t m = 0; m < count; ++m) {
    while (pointer > cumulative && i + 1 < weights.size()) cumulative += weights[++i];
    chosen.push_back(i);
    pointer += step;
  }
  return chosen;
}

double effectiveSampleSize(const std::vector<double>& normalised_weights) {
  double sum_squares = 0.0;
  for (double w : normalised_weights) sum_squares += w * w;
  return sum_squares > 0.0 ? 1.0 / sum_squares : 0.0;
}

}  // namespace slamsim::core

#pragma once

#include <cstddef>
#include <vector>

#include "slam_core/random/SeededRng.h"

namespace slamsim::core {

// Low-variance (systematic) resampling (Thrun et al., Probabilistic Robotics, table 4.4): one
// uniform offset and `count` equally spaced pointers into the cumulative weights. A particle
// of normalised weight w is drawn floor(count w) or ceil(count w) times, never fewer or more,
// which keeps the variance of resampling as low as it can be.
// `weights` need not be normalised; they must be non-negative with a positive sum. Returns the
// chosen indices in increasing order.
std::vector<size_t> lowVarianceResample(const std::vector<double>& weights, size_t count,
                                        SeededRng& rng);

// The effective sample size 1 / sum(w_i^2) of normalised weights (Liu 1996; Doucet 2000).
double effectiveSampleSize(const std::vector<double>& normalised_weights);

}  // namespace slamsim::core

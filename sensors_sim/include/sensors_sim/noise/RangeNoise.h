#pragma once

#include <limits>

#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

// Noise of a lidar's range readings: what the 2D and the 3D lidar share.
struct RangeNoiseSpec {
  double range_min = 0.0;  // m; true ranges outside [range_min, range_max] are no return
  double range_max = std::numeric_limits<double>::infinity();
  double sigma = 0.0;        // m, white noise: sigma + sigma_per_m * r
  double sigma_per_m = 0.0;  // m per m of range
  double bias = 0.0;         // m, constant (the sensor draws its turn-on bias itself)
  double precision = 0.0;    // quantization step of the reported range; 0 = none
  double dropout = 0.0;      // probability a return is lost (reported as no return)
  double outlier = 0.0;      // probability a return is replaced by a spurious one, U(range_min, r)
  bool clamp = false;        // noisy ranges are clamped into [range_min, range_max]
};

// The measured range of a beam whose true range is `true_range`; +inf (no return, REP-117)
// when it is out of range or dropped. No-return beams never get noise. Draws from `rng`, in
// this order: the dropout, the outlier (and its uniform), the Gaussian (only when sigma > 0);
// a probability of 0 draws nothing.
double applyRangeNoise(const RangeNoiseSpec& spec, double true_range, core::SeededRng& rng);

}  // namespace slamsim::sensors

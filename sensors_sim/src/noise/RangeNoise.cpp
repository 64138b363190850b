#include "sensors_sim/noise/RangeNoise.h"

#include <algorithm>

#include "sensors_sim/noise/ScalarNoise.h"

namespace slamsim::sensors {

double applyRangeNoise(const RangeNoiseSpec& spec, double r, core::SeededRng& rng) {
  constexpr double kNoReturn = std::numeric_limits<double>::infinity();
  if (r < spec.range_min || r > spec.range_max) return kNoReturn;
  if (rng.bernoulli(spec.dropout)) return kNoReturn;
  if (rng.bernoulli(spec.outlier)) return spec.range_min + rng.uniform() * (r - spec.range_min);
  const double sigma = spec.sigma + spec.sigma_per_m * r;
  double value = r + spec.bias;
  if (sigma > 0.0) value += sigma * rng.gaussian();
  value = quantize(value, spec.precision);
  return spec.clamp ? std::max(spec.range_min, std::min(spec.range_max, value)) : value;
}

}  // namespace slamsim::sensors

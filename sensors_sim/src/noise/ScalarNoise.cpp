#include "sensors_sim/noise/ScalarNoise.h"

#include <algorithm>
#include <cmath>

namespace slamsim::sensors {

bool ScalarNoiseSpec::isZero() const {
  return mean == 0.0 && stddev == 0.0 && bias_mean == 0.0 && bias_stddev == 0.0 &&
         dynamic_bias_stddev == 0.0 && random_walk == 0.0 && scale_factor == 0.0 &&
         precision == 0.0;
}

ScalarNoise::ScalarNoise(const ScalarNoiseSpec& spec, core::SeededRng& rng)
    : spec_(spec), rng_(rng) {
  constant_bias_ = spec.bias_mean + spec.bias_stddev * rng_.gaussian();
  if (spec.dynamic_bias_correlation_time > 0.0) {
    dynamic_bias_ = spec.dynamic_bias_stddev * rng_.gaussian();  // start in steady state
  }
}

double ScalarNoise::apply(double truth, double dt) {
  if (spec_.dynamic_bias_correlation_time > 0.0 && spec_.dynamic_bias_stddev > 0.0 && dt > 0.0) {
    // Exact discretisation of a first-order Gauss-Markov process with stationary sigma.
    const double phi = std::exp(-dt / spec_.dynamic_bias_correlation_time);
    dynamic_bias_ = phi * dynamic_bias_ +
                    spec_.dynamic_bias_stddev * std::sqrt(1.0 - phi * phi) * rng_.gaussian();
  }
  if (spec_.random_walk > 0.0 && dt > 0.0) {
    walk_bias_ += spec_.random_walk * std::sqrt(dt) * rng_.gaussian();
  }
  double value = (1.0 + spec_.scale_factor) * truth + spec_.mean + bias();
  if (spec_.stddev > 0.0) value += spec_.stddev * rng_.gaussian();
  value = quantize(value, spec_.precision);
  return std::clamp(value, spec_.min, spec_.max);
}

double quantize(double value, double step) {
  return step > 0.0 ? std::round(value / step) * step : value;
}

}  // namespace slamsim::sensors

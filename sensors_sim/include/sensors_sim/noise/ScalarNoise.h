#pragma once

#include <limits>

#include "config/ConfigNode.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

// Noise on one scalar channel. Gazebo's SDF noise is the baseline (mean, stddev, bias_mean,
// bias_stddev, dynamic bias with a correlation time, precision); beyond it: a random-walk bias,
// a scale factor and saturation. Kalibr-style IMU densities map onto it (see ImuSensor).
struct ScalarNoiseSpec {
  double mean = 0.0;
  double stddev = 0.0;     // white noise per sample
  double bias_mean = 0.0;  // constant (turn-on) bias ~ N(bias_mean, bias_stddev^2), drawn once
  double bias_stddev = 0.0;
  double dynamic_bias_stddev = 0.0;            // first-order Gauss-Markov bias, stationary sigma
  double dynamic_bias_correlation_time = 0.0;  // s; 0 turns it off
  double random_walk = 0.0;                    // bias random walk, units per sqrt(s)
  double scale_factor = 0.0;                   // y = (1 + scale_factor) x + ...
  double precision = 0.0;                      // quantization step; 0 = none
  double min = -std::numeric_limits<double>::infinity();  // saturation
  double max = std::numeric_limits<double>::infinity();

  bool isZero() const;
  // The keys of a `noise:` section (config/ConfigFields.h); saturation is not one of them.
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("mean", mean);
    f("stddev", stddev, Range::nonNegative());
    f("bias_mean", bias_mean);
    f("bias_stddev", bias_stddev, Range::nonNegative());
    f("dynamic_bias_stddev", dynamic_bias_stddev, Range::nonNegative());
    f("dynamic_bias_correlation_time", dynamic_bias_correlation_time, Range::nonNegative());
    f("random_walk", random_walk, Range::nonNegative());
    f("scale_factor", scale_factor, Range::closed(-0.5, 0.5));
    f("precision", precision, Range::nonNegative());
  }
};

class ScalarNoise {
 public:
  // Draws the turn-on bias from `rng` now.
  ScalarNoise(const ScalarNoiseSpec& spec, core::SeededRng& rng);

  // The measured value of `truth`, `dt` seconds after the previous call (drives the biases).
  double apply(double truth, double dt);
  double bias() const { return constant_bias_ + dynamic_bias_ + walk_bias_; }

 private:
  ScalarNoiseSpec spec_;
  core::SeededRng& rng_;
  double constant_bias_ = 0.0;
  double dynamic_bias_ = 0.0;
  double walk_bias_ = 0.0;
};

// Rounds to a multiple of `step` (no-op when step is 0).
double quantize(double value, double step);

}  // namespace slamsim::sensors

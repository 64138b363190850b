#pragma once

#include <cstdint>
#include <string>

namespace slamsim::sensors {

// The random stream of one sensor: xoshiro256** seeded through SplitMix64 from the scenario seed
// and the sensor's name, so adding a sensor never changes another sensor's noise. Its own
// uniform and Gaussian samplers give the same numbers with every standard library (unlike
// std::normal_distribution).
class NoiseRng {
 public:
  NoiseRng(std::uint64_t scenario_seed, const std::string& stream_name);

  std::uint64_t next();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Standard normal by Marsaglia's polar method (the second value of each pair is kept).
  double gaussian();
  bool bernoulli(double probability) { return probability > 0.0 && uniform() < probability; }

 private:
  std::uint64_t state_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace slamsim::sensors

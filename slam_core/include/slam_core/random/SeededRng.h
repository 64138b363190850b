#pragma once

#include <cstdint>
#include <string>

namespace slamsim::core {

// A seeded random stream: xoshiro256** seeded through SplitMix64 from a seed and the stream's
// name (a sensor's, a particle filter's), so adding a stream never changes another one's
// numbers. Its own uniform and Gaussian samplers give the same numbers with every standard
// library (unlike std::normal_distribution).
class SeededRng {
 public:
  SeededRng(std::uint64_t seed, const std::string& stream_name);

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

}  // namespace slamsim::core

#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace slamsim::test {

// Box–Muller on top of mt19937_64, whose output the standard fixes (std::normal_distribution
// is not the same on every standard library), for synthetic measurement noise in tests.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()(double sigma) {
    const double u1 = 1.0 - uniform();  // (0, 1], so the log is finite
    const double u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 rng_;
};

}  // namespace slamsim::test

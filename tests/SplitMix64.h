#pragma once

#include <cstdint>

namespace slamsim::test {

// SplitMix64: a fixed, portable random sequence for picking test cells, origins and angles
// (the same on every platform and standard library, unlike std::uniform_real_distribution).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }
};

}  // namespace slamsim::test

#pragma once

#include <array>
#include <cstdint>

namespace slamsim::core {

// Cumulative tick counts of the four wheel encoders (front-left, front-right, rear-left,
// rear-right); positive counts drive the robot forward.
struct WheelEncoderSample {
  double time = 0.0;
  std::array<std::int64_t, 4> ticks{};
  int ticks_per_rev = 0;
};

}  // namespace slamsim::core

#pragma once

#include <array>
#include <cstdint>

#include "config/ConfigNode.h"
#include "sim/Scene.h"
#include "slam_core/messages/WheelEncoderSample.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

struct WheelEncoderConfig {
  double rate = 50.0;
  int ticks_per_rev = 0;     // 0 = robot.yaml's (a 520 gear motor's 1320)
  double missed_tick = 0.0;  // probability that one tick is not counted

  // The keys of `sensors.encoders` (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("ticks_per_rev", ticks_per_rev, config::Range::closed(0, 1e7));
    f.group("noise", [&](auto& noise) {
      noise("missed_tick", missed_tick, config::Range::closed(0.0, 1.0));
    });
  }
  // Checks the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
};

// Quadrature encoders on the four hubs: the tick count follows the hub joint angle (relative to
// the chassis), so wheel slip on the floor shows up as odometry error, as on a real robot.
class WheelEncoderSensor {
 public:
  WheelEncoderSensor(const WheelEncoderConfig& config, const sim::Scene& scene, std::uint64_t seed);

  core::WheelEncoderSample sample(double time);
  // Ticks the hub angles give, without missed ticks.
  std::array<std::int64_t, 4> trueTicks() const;
  int ticksPerRev() const { return ticks_per_rev_; }

 private:
  WheelEncoderConfig config_;
  const sim::Scene& scene_;
  core::SeededRng rng_;
  int ticks_per_rev_;
  std::array<std::int64_t, 4> last_true_{};
  std::array<std::int64_t, 4> counted_{};
};

}  // namespace slamsim::sensors

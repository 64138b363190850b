#include "sensors_sim/WheelEncoderSensor.h"

#include <cmath>
#include <cstdlib>

#include "config/ConfigNode.h"

namespace slamsim::sensors {

void WheelEncoderConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
}

WheelEncoderSensor::WheelEncoderSensor(const WheelEncoderConfig& config, const sim::Scene& scene,
                                       std::uint64_t seed)
    : config_(config),
      scene_(scene),
      rng_(seed, "encoders"),
      ticks_per_rev_(config.ticks_per_rev > 0 ? config.ticks_per_rev
                                              : scene.robot().ticks_per_rev) {
  last_true_ = trueTicks();
  counted_ = last_true_;
}

std::array<std::int64_t, 4> WheelEncoderSensor::trueTicks() const {
  std::array<std::int64_t, 4> ticks{};
  for (int i = 0; i < 4; ++i) {
    const double angle = scene_.data()->qpos[scene_.wheelQposAddress(i)];
    ticks[i] = static_cast<std::int64_t>(std::floor(angle / (2.0 * M_PI) * ticks_per_rev_));
  }
  return ticks;
}

core::WheelEncoderSample WheelEncoderSensor::sample(double time) {
  const std::array<std::int64_t, 4> now = trueTicks();
  for (int i = 0; i < 4; ++i) {
    const std::int64_t delta = now[i] - last_true_[i];
    std::int64_t counted = delta;
    if (config_.missed_tick > 0.0) {
      for (std::int64_t k = 0; k < std::llabs(delta); ++k) {
        if (rng_.bernoulli(config_.missed_tick)) counted += delta > 0 ? -1 : 1;
      }
    }
    counted_[i] += counted;
  }
  last_true_ = now;
  core::WheelEncoderSample s;
  s.time = time;
  s.ticks = counted_;
  s.ticks_per_rev = ticks_per_rev_;
  return s;
}

}  // namespace slamsim::sensors

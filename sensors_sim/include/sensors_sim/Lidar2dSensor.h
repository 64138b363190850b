#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "config/ConfigNode.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/noise/RangeNoise.h"
#include "sim/Scene.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

// A spinning planar lidar; defaults after the RPLIDAR A1 of the research platform.
struct Lidar2dConfig {
  double rate = 16.0;  // rotations per second
  int beams = 360;
  double angle_min = -M_PI;  // first beam, sensor frame (x forward, counter-clockwise)
  double fov = 2.0 * M_PI;   // beams are spread over [angle_min, angle_min + fov)
  double range_min = 0.15;
  double range_max = 12.0;
  std::string mount = "lidar";
  bool motion_distortion = true;  // each beam sampled at its own time within the rotation
  // Noise: range sigma = range_sigma + range_sigma_per_m * r; constant bias drawn at start.
  double range_sigma = 0.0;
  double range_sigma_per_m = 0.0;
  double bias_mean = 0.0;
  double bias_stddev = 0.0;
  double precision = 0.0;  // quantization of reported ranges
  double dropout = 0.0;    // probability a return is lost (reported as no return)
  double outlier = 0.0;    // probability a return is replaced by a spurious one, U(range_min, r)

  // The keys of `sensors.lidar2d` (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("beams", beams, Range::closed(1, 100000));
    f("angle_min", angle_min, Range::closed(-M_PI, M_PI));
    f("fov", fov, Range{0.0, 2.0 * M_PI, true, false});
    f("range_min", range_min, Range::nonNegative());
    f("range_max", range_max, Range::positive());
    f("mount", mount);
    f("motion_distortion", motion_distortion);
    f.group("noise", [&](auto& noise) {
      noise("range_sigma", range_sigma, Range::nonNegative());
      noise("range_sigma_per_m", range_sigma_per_m, Range::nonNegative());
      noise("bias_mean", bias_mean);
      noise("bias_stddev", bias_stddev, Range::nonNegative());
      noise("precision", precision, Range::nonNegative());
      noise("dropout", dropout, Range::closed(0.0, 1.0));
      noise("outlier", outlier, Range::closed(0.0, 1.0));
    });
  }
  // Checks across keys, and the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
};

class Lidar2dSensor {
 public:
  // Casts its beams with `rays` (a run's sensors share one), or with a caster of its own.
  Lidar2dSensor(const Lidar2dConfig& config, const sim::Scene& scene, std::uint64_t seed,
                RayCaster rays);
  Lidar2dSensor(const Lidar2dConfig& config, const sim::Scene& scene, std::uint64_t seed);

  // Call after each physics step (with motion distortion) or at each scan time (without):
  // measures every beam due by `time` and returns the scan that completed, if one did.
  std::optional<core::LidarScan> update(double time);
  // True when the next update() at `time` measures the first beam of a new scan.
  bool scanStartsBy(double time) const { return next_beam_ == 0 && scan_.time <= time + 1e-9; }
  // Noise-free ranges of all beams at the current state (tests, and the undistorted scan).
  std::vector<double> instantaneousRanges() const;
  // Rate at which update() must be called.
  double updateRate(double physics_rate) const;
  const Lidar2dConfig& config() const { return config_; }

 private:
  double beamAngle(int beam) const { return config_.angle_min + beam * increment_; }
  double trueRange(int beam) const;
  void startScan(std::int64_t index);

  Lidar2dConfig config_;
  const sim::Scene& scene_;
  int site_;
  RayCaster rays_;
  core::SeededRng rng_;
  double increment_;
  RangeNoiseSpec noise_;  // with the turn-on bias drawn at construction
  std::int64_t scan_index_ = 0;
  int next_beam_ = 0;
  core::LidarScan scan_;
};

}  // namespace slamsim::sensors

#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/noise/RangeNoise.h"
#include "sim/Scene.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

struct Lidar3dConfig {
  enum class Pattern { kSpinning, kRosette };
  Pattern pattern = Pattern::kSpinning;
  double rate = 10.0;  // scans per second
  std::string mount = "lidar";
  double range_min = 0.3;
  double range_max = 100.0;
  // Spinning multi-ring pattern (VLP-16-like): rings evenly spread over the vertical field,
  // azimuth_steps firings per rotation, all rings of one firing at the same time.
  int rings = 16;
  double vertical_min_deg = -15.0;
  double vertical_max_deg = 15.0;
  int azimuth_steps = 1800;
  // Non-repetitive rosette (Livox-Horizon-like): two counter-rotating Risley prisms trace a
  // rose inside an elliptic field of view that never retraces itself.
  double fov_horizontal_deg = 81.7;
  double fov_vertical_deg = 25.1;
  int points_per_scan = 24000;
  // Noise: range sigma = range_sigma + range_sigma_per_m * r, and lost returns.
  double range_sigma = 0.0;
  double range_sigma_per_m = 0.0;
  double dropout = 0.0;

  int pointsPerScan() const {
    return pattern == Pattern::kSpinning ? rings * azimuth_steps : points_per_scan;
  }
  // The keys of `sensors.lidar3d` (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.choice("pattern", pattern,
             {{"spinning", Pattern::kSpinning}, {"rosette", Pattern::kRosette}});
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("mount", mount);
    f("range_min", range_min, Range::nonNegative());
    f("range_max", range_max, Range::positive());
    f("rings", rings, Range::closed(1, 256));
    f("vertical_min_deg", vertical_min_deg, Range::closed(-90.0, 90.0));
    f("vertical_max_deg", vertical_max_deg, Range::closed(-90.0, 90.0));
    f("azimuth_steps", azimuth_steps, Range::closed(1, 100000));
    f("fov_horizontal_deg", fov_horizontal_deg, Range{0.0, 180.0, true, false});
    f("fov_vertical_deg", fov_vertical_deg, Range{0.0, 180.0, true, false});
    f("points_per_scan", points_per_scan, Range::closed(1, 2000000));
    f.group("noise", [&](auto& noise) {
      noise("range_sigma", range_sigma, Range::nonNegative());
      noise("range_sigma_per_m", range_sigma_per_m, Range::nonNegative());
      noise("dropout", dropout, Range::closed(0.0, 1.0));
    });
  }
  // Checks across keys, and the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
};

// A 3D lidar whose rays are cast at the physics step in which each one falls, so a moving
// robot sees the motion distortion a real scanner does; every point keeps its own time.
class Lidar3dSensor {
 public:
  // Casts its rays with `rays` (a run's sensors share one), or with a caster of its own.
  Lidar3dSensor(const Lidar3dConfig& config, const sim::Scene& scene, std::uint64_t seed,
                RayCaster rays);
  Lidar3dSensor(const Lidar3dConfig& config, const sim::Scene& scene, std::uint64_t seed);

  // Call after every physics step; returns the scan that completed, if one did.
  std::optional<core::PointCloud> update(double time);
  // Direction (sensor frame) and time offset within its scan of the n-th point overall.
  Eigen::Vector3d direction(std::int64_t n, std::uint16_t* ring) const;
  double pointTime(std::int64_t n) const;  // absolute time

 private:
  Lidar3dConfig config_;
  const sim::Scene& scene_;
  int site_;
  RayCaster rays_;
  core::SeededRng rng_;
  RangeNoiseSpec noise_;
  std::int64_t next_point_ = 0;  // index of the next point overall
  core::PointCloud cloud_;
  // Per-step scratch, reused so the every-step call allocates nothing in steady state.
  std::vector<Eigen::Vector3d> batch_local_;  // sensor frame
  std::vector<Eigen::Vector3d> batch_dirs_;   // world frame
  std::vector<std::uint16_t> batch_rings_;
  std::vector<double> batch_ranges_;
};

}  // namespace slamsim::sensors

#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/Survey.h"
#include "sim/Scene.h"
#include "slam_core/messages/TotalStationObservation.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

struct TotalStationConfig {
  // A station of survey.yaml (default the first), or several separated by commas: setups
  // along the route, each measurement taken from the first listed that sees the target.
  std::string station;
  std::string mount = "prism";  // the robot's 360-degree prism
  double rate = 10.0;           // tracking rate, Hz
  double latency = 0.0;         // s between measuring and delivering
  double max_range = 500.0;     // m
  double angle_sigma_arcsec = 1.0;
  double distance_sigma_mm = 2.0;
  double distance_sigma_ppm = 2.0;
  bool survey_control_points = true;  // one-off measurement of every control point at t = 0

  // The keys of `sensors.total_station` (config/ConfigFields.h). Whether the station exists in
  // the world's survey.yaml is the scenario loader's check.
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("station", station);
    f("mount", mount);
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("latency", latency, Range::closed(0.0, 10.0));
    f("max_range", max_range, Range::positive());
    f("survey_control_points", survey_control_points);
    f.group("noise", [&](auto& noise) {
      noise("angle_sigma_arcsec", angle_sigma_arcsec, Range::nonNegative());
      noise("distance_sigma_mm", distance_sigma_mm, Range::nonNegative());
      noise("distance_sigma_ppm", distance_sigma_ppm, Range::nonNegative());
    });
  }
  // Checks the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
};

// The setups named by TotalStationConfig::station ("TS1, TS2" -> {"TS1", "TS2"}; "" -> {}).
std::vector<std::string> stationNames(const std::string& list);

// A robotic total station at a surveyed setup tracking the robot's prism. Each measurement is
// the true polar triple plus Gaussian noise (angles in arc-seconds, distance a mm + b ppm);
// a ray cast from the instrument to the target that hits anything first (the robot's own
// geoms aside) blocks the measurement, as does a target beyond max_range.
class TotalStationSensor {
 public:
  // Tests lines of sight with `rays` (a run's sensors share one), or with a caster of its own.
  TotalStationSensor(const TotalStationConfig& config, const Survey& survey,
                     const sim::Scene& scene, std::uint64_t seed, RayCaster rays);
  TotalStationSensor(const TotalStationConfig& config, const Survey& survey,
                     const sim::Scene& scene, std::uint64_t seed);

  // Call after every physics step: measures when a tracking time has come and returns the
  // observations whose latency has elapsed by `time` (control-point surveys come first).
  std::vector<core::TotalStationObservation> update(double time);
  // Polar measurement of a world point from the first setup that sees it; false when every
  // setup has it out of sight or range.
  bool measure(const Eigen::Vector3d& target, const std::string& name, double time, bool add_noise,
               core::TotalStationObservation& out);
  Eigen::Vector3d prismPosition() const;
  // Tracking attempts on the prism, and those lost to occlusion or range.
  std::int64_t attempts() const { return attempts_; }
  std::int64_t lost() const { return lost_; }

 private:
  bool sees(const Survey::Station& station, const Eigen::Vector3d& target) const;
  void observe(const Survey::Station& station, const Eigen::Vector3d& target,
               const std::string& name, double time, bool add_noise,
               core::TotalStationObservation& out);

  TotalStationConfig config_;
  Survey survey_;
  std::vector<Survey::Station> stations_;
  const sim::Scene& scene_;
  int prism_site_;
  RayCaster rays_;
  core::SeededRng rng_;
  std::int64_t next_index_ = 0;
  bool surveyed_ = false;
  std::int64_t attempts_ = 0;
  std::int64_t lost_ = 0;
  std::deque<core::TotalStationObservation> pending_;
};

}  // namespace slamsim::sensors

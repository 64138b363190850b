#include "sensors_sim/TotalStationSensor.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "config/ConfigNode.h"
#include "sim/MujocoModel.h"

namespace slamsim::sensors {
namespace {

constexpr double kArcsec = M_PI / (180.0 * 3600.0);

double wrapTwoPi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

}  // namespace

void TotalStationConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
}

TotalStationSensor::TotalStationSensor(const TotalStationConfig& config, const Survey& survey,
                                       const sim::Scene& scene, std::uint64_t seed)
    : TotalStationSensor(config, survey, scene, seed, RayCaster(scene.model(), scene.data())) {}

TotalStationSensor::TotalStationSensor(const TotalStationConfig& config, const Survey& survey,
                                       const sim::Scene& scene, std::uint64_t seed, RayCaster rays)
    : config_(config),
      survey_(survey),
      scene_(scene),
      prism_site_(scene.mountSite(config.mount)),
      rays_(std::move(rays)),
      rng_(seed, "total_station") {
  for (const std::string& name : stationNames(config.station)) {
    const Survey::Station* s = survey.station(name);
    if (s == nullptr) throw sim::SimError("total station: no station '" + name + "' in the survey");
    stations_.push_back(*s);
  }
  if (stations_.empty()) {
    if (survey.stations.empty()) throw sim::SimError("total station: the survey lists no station");
    stations_.push_back(survey.stations.front());
  }
}

std::vector<std::string> stationNames(const std::string& list) {
  std::vector<std::string> names;
  std::string name;
  std::istringstream in(list);
  while (std::getline(in, name, ',')) {
    const size_t first = name.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    names.push_back(name.substr(first, name.find_last_not_of(" \t") - first + 1));
  }
  return names;
}

Eigen::Vector3d TotalStationSensor::prismPosition() const {
  const mjtNum* p = scene_.data()->site_xpos + 3 * prism_site_;
  return {p[0], p[1], p[2]};
}

bool TotalStationSensor::sees(const Survey::Station& station, const Eigen::Vector3d& target) const {
  const Eigen::Vector3d delta = target - station.position;
  const double distance = delta.norm();
  if (distance > config_.max_range || distance < 1e-6) return false;
  // Line of sight: anything hit more than 1 cm before the target blocks it (control points sit
  // on surfaces, so the ray may hit their own surface at the target).
  const double hit = rays_.cast(station.position, delta / distance);
  return hit < 0.0 || hit >= distance - 0.01;
}

bool TotalStationSensor::measure(const Eigen::Vector3d& target, const std::string& name,
                                 double time, bool add_noise, core::TotalStationObservation& out) {
  for (const Survey::Station& station : stations_) {
    if (!sees(station, target)) continue;
    observe(station, target, name, time, add_noise, out);
    return true;
  }
  return false;
}

void TotalStationSensor::observe(const Survey::Station& station, const Eigen::Vector3d& target,
                                 const std::string& name, double time, bool add_noise,
                                 core::TotalStationObservation& out) {
  const Eigen::Vector3d delta = target - station.position;
  const double distance = delta.norm();
  double hz = wrapTwoPi(station.zero_azimuth - std::atan2(delta.y(), delta.x()));
  double v = std::atan2(std::hypot(delta.x(), delta.y()), delta.z());  // zenith angle
  double s = distance;
  if (add_noise) {
    const double angle_sigma = config_.angle_sigma_arcsec * kArcsec;
    hz = wrapTwoPi(hz + angle_sigma * rng_.gaussian());
    v += angle_sigma * rng_.gaussian();
    s += (config_.distance_sigma_mm * 1e-3 + config_.distance_sigma_ppm * 1e-6 * distance) *
         rng_.gaussian();
  }
  out.time = time;
  out.station = station.name;
  out.target = name;
  out.horizontal_angle = hz;
  out.vertical_angle = v;
  out.slope_distance = s;
  const double azimuth = station.zero_azimuth - hz;
  const double horizontal = s * std::sin(v);
  out.position =
      station.position + Eigen::Vector3d(horizontal * std::cos(azimuth),
                                         horizontal * std::sin(azimuth), s * std::cos(v));
}

std::vector<core::TotalStationObservation> TotalStationSensor::update(double time) {
  const double eps = 1e-9;
  if (!surveyed_) {
    surveyed_ = true;
    if (config_.survey_control_points) {
      for (const Survey::ControlPoint& cp : survey_.control_points) {
        core::TotalStationObservation o;
        if (measure(cp.position, cp.name, time, true, o)) pending_.push_back(o);
      }
    }
  }
  while (static_cast<double>(next_index_) / config_.rate <= time + eps) {
    core::TotalStationObservation o;
    ++attempts_;
    if (measure(prismPosition(), "prism", time, true, o)) {
      pending_.push_back(o);
    } else {
      ++lost_;
    }
    ++next_index_;
  }
  std::vector<core::TotalStationObservation> ready;
  while (!pending_.empty() && pending_.front().time + config_.latency <= time + eps) {
    ready.push_back(pending_.front());
    pending_.pop_front();
  }
  return ready;
}

}  // namespace slamsim::sensors

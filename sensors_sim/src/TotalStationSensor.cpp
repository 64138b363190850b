#include "sensors_sim/TotalStationSensor.h"

#include <cmath>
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
  const Survey::Station* s = config.station.empty()
                                 ? (survey.stations.empty() ? nullptr : &survey.stations.front())
                                 : survey.station(config.station);
  if (s == nullptr)
    throw sim::SimError("total station: no station '" + config.station + "' in the survey");
  station_ = *s;
}

Eigen::Vector3d TotalStationSensor::prismPosition() const {
  const mjtNum* p = scene_.data()->site_xpos + 3 * prism_site_;
  return {p[0], p[1], p[2]};
}

bool TotalStationSensor::measure(const Eigen::Vector3d& target, const std::string& name,
                                 double time, bool add_noise, core::TotalStationObservation& out) {
  const Eigen::Vector3d delta = target - station_.position;
  const double distance = delta.norm();
  if (distance > config_.max_range || distance < 1e-6) return false;
  // Line of sight: anything hit more than 1 cm before the target blocks it (control points sit
  // on surfaces, so the ray may hit their own surface at the target).
  const double hit = rays_.cast(station_.position, delta / distance);
  if (hit >= 0.0 && hit < distance - 0.01) return false;

  double hz = wrapTwoPi(station_.zero_azimuth - std::atan2(delta.y(), delta.x()));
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
  out.station = station_.name;
  out.target = name;
  out.horizontal_angle = hz;
  out.vertical_angle = v;
  out.slope_distance = s;
  const double azimuth = station_.zero_azimuth - hz;
  const double horizontal = s * std::sin(v);
  out.position =
      station_.position + Eigen::Vector3d(horizontal * std::cos(azimuth),
                                          horizontal * std::sin(azimuth), s * std::cos(v));
  return true;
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

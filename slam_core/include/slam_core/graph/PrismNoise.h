#pragma once

#include <Eigen/Core>

#include "config/ConfigNode.h"
#include "slam_core/messages/SlamMessage.h"

namespace slamsim::core {

// What a pipeline assumes of a total station's prism positions: the instrument's polar noise
// (a pipeline is not told the simulated sensor's configuration; the defaults are the shipped
// scenarios' instrument, 1" and 2 mm + 2 ppm) and an isotropic term for what the position
// factor's model leaves out (the stamp against the scans', the front end's motion between a
// keyframe and the observation, the mast's sway). Its default: with 5 mm, 30 % of
// building_parking's prism factors lay beyond the 95 % bound of their chi-square, about what a
// sigma twice as large gives; the front end's scan-to-scan jitter is of that order.
struct PrismNoise {
  double angle_sigma_arcsec = 1.0;
  double distance_sigma_mm = 2.0;
  double distance_sigma_ppm = 2.0;
  double model_sigma = 0.01;  // m

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("angle_sigma_arcsec", angle_sigma_arcsec, Range::nonNegative());
    f("distance_sigma_mm", distance_sigma_mm, Range::nonNegative());
    f("distance_sigma_ppm", distance_sigma_ppm, Range::nonNegative());
    f("model_sigma", model_sigma, Range::closed(1e-4, 10.0));
  }
};

// The covariance of an observation's position in the world frame: the slope distance's sigma
// along the line of sight, the horizontal angle's across it in the horizontal plane (times the
// horizontal distance), the zenith angle's across it in the vertical plane (times the slope
// distance), plus model_sigma² on every axis (so it is never singular).
Eigen::Matrix3d prismCovariance(const TotalStationMessage& message, const PrismNoise& noise);

}  // namespace slamsim::core

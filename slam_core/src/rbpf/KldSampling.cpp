#include "slam_core/rbpf/KldSampling.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>

namespace slamsim::core {

double normalUpperQuantile(double delta) {
  return boost::math::quantile(boost::math::complement(boost::math::normal(), delta));
}

double chiSquareUpperQuantile(int dof, double delta) {
  return boost::math::quantile(
      boost::math::complement(boost::math::chi_squared(static_cast<double>(dof)), delta));
}

double wilsonHilfertyUpperQuantile(int dof, double delta) {
  const double a = 2.0 / (9.0 * dof);
  const double cube = 1.0 - a + std::sqrt(a) * normalUpperQuantile(delta);
  return dof * cube * cube * cube;
}

int kldParticleCount(int occupied_bins, double epsilon, double delta, bool wilson_hilferty) {
  if (occupied_bins <= 1) return 1;
  const int dof = occupied_bins - 1;
  const double quantile = wilson_hilferty ? wilsonHilfertyUpperQuantile(dof, delta)
                                          : chiSquareUpperQuantile(dof, delta);
  return static_cast<int>(std::ceil(quantile / (2.0 * epsilon)));
}

bool PoseBins::add(const Pose2& pose) {
  const auto bin = [](double v, double size) { return static_cast<long>(std::floor(v / size)); };
  return bins_
      .emplace(bin(pose.x, bin_xy_), bin(pose.y, bin_xy_),
               bin(normalizeAngle(pose.yaw), bin_theta_))
      .second;
}

}  // namespace slamsim::core

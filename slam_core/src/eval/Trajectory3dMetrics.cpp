#include "slam_core/eval/Trajectory3dMetrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamsim::core {
namespace {

constexpr double kDriftStretch = 100.0;  // m

Eigen::Isometry3d isometry(const StampedPose3& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.normalized().toRotationMatrix();
  t.translation() = p.position;
  return t;
}

double rms(double sum_of_squares, size_t n) { return std::sqrt(sum_of_squares / n); }

}  // namespace

Trajectory3dErrors evaluateTrajectory3d(const std::vector<StampedPose3>& estimate,
                                        const std::vector<StampedPose3>& truth) {
  if (estimate.size() != truth.size() || estimate.size() < 2) {
    throw std::invalid_argument("evaluateTrajectory3d: needs two equally long trajectories");
  }
  const size_t n = estimate.size();
  Trajectory3dErrors e;
  e.poses = n;

  double sum = 0.0;
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for (size_t i = 0; i < n; ++i) {
    const double d = (estimate[i].position - truth[i].position).norm();
    sum += d * d;
    e.ate_max = std::max(e.ate_max, d);
    from.col(i) = estimate[i].position;
    to.col(i) = truth[i].position;
  }
  e.ate_rmse = rms(sum, n);
  const Eigen::Matrix4d align = Eigen::umeyama(from, to, false);
  double aligned = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p =
        align.topLeftCorner<3, 3>() * from.col(i) + align.topRightCorner<3, 1>();
    aligned += (p - to.col(i)).squaredNorm();
  }
  e.ate_rmse_aligned = rms(aligned, n);

  // Distance travelled up to each pose.
  std::vector<double> along(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    along[i] = along[i - 1] + (truth[i].position - truth[i - 1].position).norm();
  }
  e.distance = along.back();
  e.end_error = (estimate.back().position - truth.back().position).norm();
  e.error_rate = e.distance > 0.0 ? e.end_error / e.distance : 0.0;

  const double stretch = std::min(kDriftStretch, e.distance);
  double drift = 0.0;
  size_t stretches = 0;
  size_t j = 0;
  for (size_t i = 0; i < n && stretch > 0.0; ++i) {
    j = std::max(j, i);
    while (j < n && along[j] - along[i] < stretch - 1e-9) ++j;
    if (j >= n) break;
    const Eigen::Isometry3d true_step = isometry(truth[i]).inverse() * isometry(truth[j]);
    const Eigen::Isometry3d est_step = isometry(estimate[i]).inverse() * isometry(estimate[j]);
    const double error = (true_step.inverse() * est_step).translation().norm();
    drift += error / (along[j] - along[i]) * kDriftStretch;
    ++stretches;
  }
  e.drift_per_100m = stretches > 0 ? drift / stretches : 0.0;
  return e;
}

}  // namespace slamsim::core

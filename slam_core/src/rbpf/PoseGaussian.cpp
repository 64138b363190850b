#include "slam_core/rbpf/PoseGaussian.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace slamsim::core {

PoseGaussian fitPoseGaussian(const std::vector<Pose2>& samples,
                             const std::vector<double>& log_values) {
  PoseGaussian g;
  const double top = *std::max_element(log_values.begin(), log_values.end());
  const double reference_yaw = samples.front().yaw;
  std::vector<Eigen::Vector3d> points(samples.size());
  std::vector<double> tau(samples.size());
  double sum = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < samples.size(); ++j) {
    points[j] = {samples[j].x, samples[j].y, normalizeAngle(samples[j].yaw - reference_yaw)};
    tau[j] = std::exp(log_values[j] - top);  // scaled by exp(-top) so that nothing underflows
    sum += tau[j];
    mean += tau[j] * points[j];
  }
  mean /= sum;
  for (size_t j = 0; j < samples.size(); ++j) {
    const Eigen::Vector3d d = points[j] - mean;
    g.covariance += tau[j] * d * d.transpose();
  }
  g.covariance /= sum;
  g.mean = {mean.x(), mean.y(), normalizeAngle(reference_yaw + mean.z())};
  g.log_normaliser = top + std::log(sum);
  return g;
}

Pose2 samplePoseGaussian(const PoseGaussian& gaussian, SeededRng& rng, double min_variance) {
  // Through the eigen-decomposition: a square root even when the fit is degenerate.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(gaussian.covariance);
  const Eigen::Vector3d variances = eig.eigenvalues().cwiseMax(min_variance);
  const Eigen::Vector3d normal(rng.gaussian(), rng.gaussian(), rng.gaussian());
  const Eigen::Vector3d offset = eig.eigenvectors() * (variances.cwiseSqrt().cwiseProduct(normal));
  return {gaussian.mean.x + offset.x(), gaussian.mean.y + offset.y(),
          normalizeAngle(gaussian.mean.yaw + offset.z())};
}

}  // namespace slamsim::core

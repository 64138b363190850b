#pragma once

#include <Eigen/Core>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::core {

// A Gaussian over (x, y, yaw), fitted to a function known at sample poses: the improved
// proposal of Grisetti et al. 2007 (eqs. 18-20). With tau_j = exp(log_values[j]) the value at
// pose x_j,
//   mean = sum tau_j x_j / eta,  covariance = sum tau_j (x_j - mean)(x_j - mean)^T / eta,
//   eta = sum tau_j,
// and log(eta) is kept as the particle's weight factor. Headings are averaged as offsets from
// the first sample, so samples on both sides of +-pi fit correctly.
struct PoseGaussian {
  Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double log_normaliser = 0.0;  // log(eta)
};

// Requires at least one sample and as many values; values may be any finite log-likelihoods.
PoseGaussian fitPoseGaussian(const std::vector<Pose2>& samples,
                             const std::vector<double>& log_values);

// A draw from the Gaussian. A covariance that is not positive definite (all samples on a line)
// is clamped to `min_variance` along its degenerate directions.
Pose2 samplePoseGaussian(const PoseGaussian& gaussian, SeededRng& rng, double min_variance = 1e-12);

}  // namespace slamsim::core

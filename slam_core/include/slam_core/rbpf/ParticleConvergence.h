#pragma once

#include <optional>
#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// How far a weighted particle set spreads: the weighted RMS distance of the positions from
// their weighted mean, and the weighted RMS heading offset from the circular mean heading.
struct ParticleSpread {
  double position = 0.0;  // m
  double heading = 0.0;   // rad
};
// The weighted mean of a particle set: positions averaged, headings by their circular mean.
Pose2 weightedMeanPose(const std::vector<Pose2>& poses,
                       const std::vector<double>& normalised_weights);
ParticleSpread weightedSpread(const std::vector<Pose2>& poses,
                              const std::vector<double>& normalised_weights);

// When a filter's particles converged: the first time both spreads are at or below their
// thresholds and stay there for `hold` seconds (every later sample within the hold too). A
// run that ends within the hold of its last entry below the thresholds has not converged.
class ConvergenceDetector {
 public:
  ConvergenceDetector(double position_threshold, double heading_threshold, double hold)
      : position_threshold_(position_threshold),
        heading_threshold_(heading_threshold),
        hold_(hold) {}

  void add(double time, const ParticleSpread& spread);
  // The time convergence began, known once the hold has passed.
  std::optional<double> convergedAt() const { return converged_at_; }

 private:
  double position_threshold_;
  double heading_threshold_;
  double hold_;
  std::optional<double> below_since_;
  std::optional<double> converged_at_;
};

}  // namespace slamsim::core

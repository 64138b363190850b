#pragma once

#include <cstddef>
#include <set>
#include <tuple>
#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// KLD-sampling (Fox 2003): the number of particles that keeps the Kullback-Leibler distance
// between the particle approximation and the true posterior below `epsilon` with probability
// 1 - `delta`, when the particles occupy k bins of the state space:
//   n = chi2_{k-1, 1-delta} / (2 epsilon).
struct KldSettings {
  double epsilon = 0.05;
  double delta = 0.01;
  double bin_xy = 0.1;                   // m, bin size in x and y
  double bin_theta = 10.0 * M_PI / 180;  // rad, bin size in heading
  int min_particles = 20;
  int max_particles = 0;  // 0: the filter's initial count
  // Exact chi-square quantile (Boost.Math), or Fox's Wilson-Hilferty approximation.
  bool wilson_hilferty = false;
};

// The (1 - delta) quantile of the standard normal distribution: z with Phi(z) = 1 - delta.
double normalUpperQuantile(double delta);
// The (1 - delta) quantile of the chi-square distribution with `dof` degrees of freedom.
double chiSquareUpperQuantile(int dof, double delta);
// Fox's approximation of the same quantile: dof (1 - 2/(9 dof) + sqrt(2/(9 dof)) z)^3 with z the
// normal quantile (not delta itself).
double wilsonHilfertyUpperQuantile(int dof, double delta);

// Particles needed for k occupied bins, not yet clamped to [min, max]: ceil(quantile / 2eps).
// One bin (k <= 1) needs no more than one particle.
int kldParticleCount(int occupied_bins, double epsilon, double delta, bool wilson_hilferty);

// The set of (x, y, theta) bins a sample of poses occupies, in a deterministic order.
class PoseBins {
 public:
  PoseBins(double bin_xy, double bin_theta) : bin_xy_(bin_xy), bin_theta_(bin_theta) {}
  // Whether the pose fell into a bin no earlier pose occupied.
  bool add(const Pose2& pose);
  int occupied() const { return static_cast<int>(bins_.size()); }

 private:
  double bin_xy_;
  double bin_theta_;
  std::set<std::tuple<long, long, long>> bins_;
};

}  // namespace slamsim::core

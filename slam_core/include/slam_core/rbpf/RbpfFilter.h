#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/random/SeededRng.h"
#include "slam_core/rbpf/KldSampling.h"
#include "slam_core/rbpf/ParticleConvergence.h"
#include "slam_core/rbpf/RbpfScanMatcher.h"
#include "slam_core/rbpf/SharedTileMap.h"

namespace slamsim::core {

// Odometry noise of GMapping's motion model (ROS gmapping's srr, srt, str, stt, with the
// meanings its documentation gives): standard deviations per unit of the increment.
struct RbpfMotionNoise {
  double srr = 0.1;  // translation per translation (m/m)
  double srt = 0.2;  // translation per rotation (m/rad)
  double str = 0.1;  // rotation per translation (rad/m)
  double stt = 0.2;  // rotation per rotation (rad/rad)
};

// When the filter resamples, and how many particles it keeps.
enum class ResamplingScheme {
  // GMapping: resample only when N_eff < resample_threshold * N, keeping N (Grisetti 2007).
  kSelective,
  // Selective resampling decides when, KLD-sampling (Fox 2003) how many: a resampling draws
  // particles until their occupied bins are covered.
  kSelectiveWithKld,
  // Updates alternate between the selective step and KLD-sampling, which then resamples
  // whatever N_eff is.
  kAlternatingKld,
};

struct RbpfFilterSettings {
  int particles = 30;
  double resample_threshold = 0.5;  // of N
  double ogain = 3.0;               // likelihood tempering: weights use gain 1 / (ogain * N)
  double resolution = 0.05;         // m, map cells
  RbpfMotionNoise motion;
  RbpfMatcherSettings matcher;
  // Where the improved proposal evaluates the likelihood around the matched pose: a grid of
  // +-range in steps of step (ROS gmapping's llsamplerange, llsamplestep, lasamplerange,
  // lasamplestep). Half the ROS defaults: GMapping's tempered likelihood is nearly flat over
  // the grid, so the fitted Gaussian is about as wide as the grid and every draw adds that
  // width as noise to the particle's pose and map (docs/SLAM.md).
  double linear_sample_range = 0.005;
  double linear_sample_step = 0.005;
  double angular_sample_range = 0.0025;
  double angular_sample_step = 0.0025;
  ResamplingScheme scheme = ResamplingScheme::kSelective;
  KldSettings kld;
  // Uncertainty of the start: particles drawn around the origin with these deviations. The
  // first scan is mapped from the origin in every particle's map (the map's frame is anchored
  // there), so the particles start uncertain of where they are in that first map.
  double initial_sigma_xy = 0.0;
  double initial_sigma_theta = 0.0;
};

// A node of a particle's trajectory: its pose at one processed scan. Particles that resampling
// duplicated share the nodes of their common past.
struct RbpfPathNode {
  Pose2 pose;
  size_t scan = 0;  // index of the scan the pose belongs to
  std::shared_ptr<const RbpfPathNode> parent;
  // Long chains are released iteratively, not by recursion through every node.
  ~RbpfPathNode();
};

struct RbpfParticle {
  Pose2 pose;
  double log_weight = 0.0;      // since the last resampling
  double log_weight_sum = 0.0;  // over the whole run: picks the best particle, like GMapping
  SharedTileMap map;
  std::shared_ptr<const RbpfPathNode> path;
};

// What one update did, for the run's particle log.
struct RbpfUpdateRecord {
  double time = 0.0;
  size_t particles = 0;        // before resampling
  double effective = 0.0;      // N_eff before resampling
  ParticleSpread spread;       // weighted, before resampling
  std::string resampling;      // none | selective | kld
  size_t particles_after = 0;  // after resampling
  size_t failed_matches = 0;   // particles whose match scored below minimumScore
};

// The Rao-Blackwellized particle filter of GMapping with Grisetti et al.'s improved proposal
// (2007): for each particle, the odometry increment is sampled from the motion model; the scan
// is matched against the particle's own map from there (hill climbing) to find the mode of the
// observation likelihood; the likelihood times the motion model is evaluated on a small grid
// around the mode and a Gaussian fitted to it; the particle's new pose is drawn from that
// Gaussian and its weight multiplied by the Gaussian's normaliser eta. A match below
// minimumScore falls back to the motion model's sample, weighted by its likelihood. Then the
// scan goes into every particle's map, and the filter resamples as its scheme says.
class RbpfFilter {
 public:
  RbpfFilter(const RbpfFilterSettings& settings, const Pose2& origin, std::uint64_t seed);

  // A scan processed after the robot moved by `odometry_increment` (in the frame of the
  // previous processed scan's odometry pose). The first call only builds the maps.
  RbpfUpdateRecord update(const RbpfScan& scan, const Pose2& odometry_increment, double time,
                          size_t scan_index);

  const std::vector<RbpfParticle>& particles() const { return particles_; }
  size_t bestIndex() const;
  std::vector<double> normalisedWeights() const;
  // Bytes of the distinct map tiles all particles hold together.
  size_t mapBytes() const;
  size_t resamplings() const { return resamplings_; }

 private:
  Pose2 sampleMotion(const Pose2& pose, const Pose2& increment);

  void improvedProposal(RbpfParticle& particle, const Pose2& predicted, const Pose2& increment,
                        const RbpfScan& scan, RbpfUpdateRecord& record);
  void resample(const std::vector<size_t>& chosen);
  std::vector<size_t> kldSample(const std::vector<double>& weights);

  RbpfFilterSettings settings_;
  RbpfScanMatcher matcher_;
  SeededRng rng_;
  Pose2 origin_;
  // The proposal's sample grid around the mode, fixed by the settings.
  std::vector<double> linear_offsets_;
  std::vector<double> angular_offsets_;
  std::vector<RbpfParticle> particles_;
  size_t updates_ = 0;
  size_t resamplings_ = 0;
};

}  // namespace slamsim::core

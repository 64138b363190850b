#include "slam_core/rbpf/RbpfFilter.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "slam_core/rbpf/LowVarianceResampler.h"
#include "slam_core/rbpf/PoseGaussian.h"

namespace slamsim::core {
namespace {

// Deviations of the motion model never fall below these, so that a tiny increment does not
// make the motion term of the proposal a spike.
constexpr double kMinMotionSigmaXy = 0.005;     // m
constexpr double kMinMotionSigmaTheta = 0.005;  // rad

struct MotionSigmas {
  double x, y, theta;
};

MotionSigmas motionSigmas(const RbpfMotionNoise& n, const Pose2& d) {
  const double sxy = 0.3 * n.srr;  // sideways slip, as GMapping models it
  const double turn = std::fabs(d.yaw), dist = std::hypot(d.x, d.y);
  return {std::max(kMinMotionSigmaXy, n.srr * std::fabs(d.x) + n.srt * turn + sxy * std::fabs(d.y)),
          std::max(kMinMotionSigmaXy, n.srr * std::fabs(d.y) + n.srt * turn + sxy * std::fabs(d.x)),
          std::max(kMinMotionSigmaTheta, n.stt * turn + n.str * dist)};
}

// log of the motion model's density at `candidate`, up to a constant: the offset from the
// noiseless prediction in its frame, whitened by the deviations of the increment.
double logMotionDensity(const MotionSigmas& s, const Pose2& predicted, const Pose2& candidate) {
  const Pose2 r = predicted.between(candidate);
  return -0.5 * ((r.x / s.x) * (r.x / s.x) + (r.y / s.y) * (r.y / s.y) +
                 (r.yaw / s.theta) * (r.yaw / s.theta));
}

// Offsets -range, ..., 0, ..., +range in steps of `step` (just 0 when the range is 0).
std::vector<double> sampleOffsets(double range, double step) {
  std::vector<double> out;
  const int half = step > 0.0 ? static_cast<int>(std::floor(range / step + 1e-9)) : 0;
  for (int i = -half; i <= half; ++i) out.push_back(i * step);
  return out;
}

}  // namespace

RbpfPathNode::~RbpfPathNode() {
  std::shared_ptr<const RbpfPathNode> next = std::move(parent);
  while (next && next.use_count() == 1) {
    // Nodes are created non-const (make_shared<RbpfPathNode>), so taking the parent is legal.
    std::shared_ptr<const RbpfPathNode> after = std::move(const_cast<RbpfPathNode&>(*next).parent);
    next = std::move(after);
  }
}

RbpfFilter::RbpfFilter(const RbpfFilterSettings& settings, const Pose2& origin, std::uint64_t seed)
    : settings_(settings),
      matcher_(settings.matcher),
      rng_(seed, "rbpf"),
      origin_(origin),
      linear_offsets_(sampleOffsets(settings.linear_sample_range, settings.linear_sample_step)),
      angular_offsets_(sampleOffsets(settings.angular_sample_range, settings.angular_sample_step)) {
  if (settings_.kld.max_particles <= 0) settings_.kld.max_particles = settings.particles;
  particles_.resize(static_cast<size_t>(settings.particles));
  for (RbpfParticle& p : particles_) {
    p.map = SharedTileMap(settings.resolution);
    p.pose = origin;
    if (settings.initial_sigma_xy > 0.0 || settings.initial_sigma_theta > 0.0) {
      p.pose = origin.compose({settings.initial_sigma_xy * rng_.gaussian(),
                               settings.initial_sigma_xy * rng_.gaussian(),
                               settings.initial_sigma_theta * rng_.gaussian()});
    }
  }
}

Pose2 RbpfFilter::sampleMotion(const Pose2& pose, const Pose2& increment) {
  const MotionSigmas s = motionSigmas(settings_.motion, increment);
  const Pose2 noisy{increment.x + s.x * rng_.gaussian(), increment.y + s.y * rng_.gaussian(),
                    increment.yaw + s.theta * rng_.gaussian()};
  return pose.compose(noisy);
}

void RbpfFilter::improvedProposal(RbpfParticle& particle, const Pose2& predicted,
                                  const Pose2& increment, const RbpfScan& scan,
                                  RbpfUpdateRecord& record) {
  // Grisetti et al. 2007, algorithm 1: the scan matcher starts from the odometry prediction.
  // (OpenSLAM's GMapping starts it from a motion-model sample instead.)
  double score = 0.0;
  const Pose2 mode = matcher_.optimize(particle.map, predicted, scan, &score);
  if (score <= settings_.matcher.minimum_score) {
    // No trustworthy match: a sample of the motion model, weighted by its likelihood.
    ++record.failed_matches;
    const Pose2 start = sampleMotion(particle.pose, increment);
    const double l = matcher_.logLikelihood(particle.map, start, scan);
    particle.pose = start;
    particle.log_weight += l;
    particle.log_weight_sum += l;
    return;
  }
  const MotionSigmas sigmas = motionSigmas(settings_.motion, increment);
  std::vector<Pose2> samples;
  std::vector<double> values;
  for (double dx : linear_offsets_) {
    for (double dy : linear_offsets_) {
      for (double dt : angular_offsets_) {
        const Pose2 x{mode.x + dx, mode.y + dy, normalizeAngle(mode.yaw + dt)};
        samples.push_back(x);
        values.push_back(matcher_.logLikelihood(particle.map, x, scan) +
                         logMotionDensity(sigmas, predicted, x));
      }
    }
  }
  const PoseGaussian g = fitPoseGaussian(samples, values);
  particle.pose = samplePoseGaussian(g, rng_);
  particle.log_weight += g.log_normaliser;
  particle.log_weight_sum += g.log_normaliser;
}

std::vector<double> RbpfFilter::normalisedWeights() const {
  double top = -std::numeric_limits<double>::infinity();
  for (const RbpfParticle& p : particles_) top = std::max(top, p.log_weight);
  const double gain = 1.0 / (settings_.ogain * settings_.particles);
  std::vector<double> w(particles_.size());
  double sum = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    w[i] = std::exp(gain * (particles_[i].log_weight - top));
    sum += w[i];
  }
  for (double& v : w) v /= sum;
  return w;
}

size_t RbpfFilter::bestIndex() const {
  size_t best = 0;
  for (size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].log_weight_sum > particles_[best].log_weight_sum) best = i;
  }
  return best;
}

size_t RbpfFilter::mapBytes() const {
  std::unordered_set<const SharedTileMap::Tile*> tiles;  // only its size is used
  for (const RbpfParticle& p : particles_) {
    p.map.forEachTile([&tiles](const SharedTileMap::Tile* t) { tiles.insert(t); });
  }
  return tiles.size() * SharedTileMap::kTileBytes;
}

std::vector<size_t> RbpfFilter::kldSample(const std::vector<double>& weights) {
  // Fox 2003, table 1: draw one particle at a time from the weighted set, note the bin it
  // falls into, and stop once the draws reach the count the occupied bins call for.
  const KldSettings& kld = settings_.kld;
  std::vector<double> cumulative(weights.size());
  double total = 0.0;
  for (size_t i = 0; i < weights.size(); ++i) cumulative[i] = (total += weights[i]);
  PoseBins bins(kld.bin_xy, kld.bin_theta);
  std::vector<size_t> chosen;
  size_t required = static_cast<size_t>(kld.min_particles);
  while (chosen.size() < static_cast<size_t>(kld.max_particles)) {
    const double u = rng_.uniform() * total;
    const size_t i = std::min<size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin(),
        weights.size() - 1);
    chosen.push_back(i);
    if (bins.add(particles_[i].pose)) {
      required = std::max<size_t>(
          kld.min_particles,
          kldParticleCount(bins.occupied(), kld.epsilon, kld.delta, kld.wilson_hilferty));
    }
    if (chosen.size() >= required) break;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

void RbpfFilter::resample(const std::vector<size_t>& chosen) {
  std::vector<RbpfParticle> next;
  next.reserve(chosen.size());
  for (size_t i : chosen) {
    next.push_back(particles_[i]);  // the map's tiles and the path's nodes are shared
    next.back().log_weight = 0.0;
  }
  particles_ = std::move(next);
  ++resamplings_;
}

RbpfUpdateRecord RbpfFilter::update(const RbpfScan& scan, const Pose2& odometry_increment,
                                    double time, size_t scan_index) {
  RbpfUpdateRecord record;
  record.time = time;
  record.particles = particles_.size();
  record.resampling = "none";
  if (updates_ > 0) {
    for (RbpfParticle& p : particles_) {
      const Pose2 predicted = p.pose.compose(odometry_increment);
      improvedProposal(p, predicted, odometry_increment, scan, record);
    }
  }
  const std::vector<double> weights = normalisedWeights();
  record.effective = effectiveSampleSize(weights);
  std::vector<Pose2> poses;
  for (const RbpfParticle& p : particles_) poses.push_back(p.pose);
  record.spread = weightedSpread(poses, weights);
  if (updates_ == 0) {
    // The first scan anchors the map at the origin: one map, shared by every particle.
    RbpfScanMatcher::insert(particles_.front().map, origin_, scan);
    for (RbpfParticle& p : particles_) p.map = particles_.front().map;
  }
  // The scan goes into the maps before resampling, so the copies resampling makes share
  // every tile until their next scans differ.
  for (RbpfParticle& p : particles_) {
    if (updates_ > 0) RbpfScanMatcher::insert(p.map, p.pose, scan);
    auto node = std::make_shared<RbpfPathNode>();
    node->pose = p.pose;
    node->scan = scan_index;
    node->parent = p.path;
    p.path = std::move(node);
  }
  if (updates_ > 0) {
    const bool kld_turn =
        settings_.scheme == ResamplingScheme::kAlternatingKld && updates_ % 2 == 0;
    const bool degenerate = record.effective < settings_.resample_threshold * particles_.size();
    if (kld_turn || (degenerate && settings_.scheme == ResamplingScheme::kSelectiveWithKld)) {
      resample(kldSample(weights));
      record.resampling = "kld";
    } else if (degenerate) {
      resample(lowVarianceResample(weights, particles_.size(), rng_));
      record.resampling = "selective";
    }
  }
  record.particles_after = particles_.size();
  ++updates_;
  return record;
}

}  // namespace slamsim::core

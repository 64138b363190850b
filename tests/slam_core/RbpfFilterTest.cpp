// The Rao-Blackwellized particle filter in the synthetic room: seeded reproducibility, the
// prior spread, KLD-sampling's particle counts and the tiles resampled particles share.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "SyntheticRoom.h"
#include "slam_core/rbpf/RbpfFilter.h"

namespace slamsim::core {
namespace {

// The room's walls lie on multiples of 5 cm, exactly on cell borders, where rounding splits a
// wall's hits between two rows of cells; the filter's map frame is the room's moved by a
// fraction of a cell, so the walls lie inside cells as real walls do.
const Pose2 kMapFrame{0.013, 0.027, 0.0};

// In the map frame: straight along +x, 10 cm per scan, heading 5 degrees. Every pose sits at
// the centre of a 10 cm x 10 cm x 10 degree KLD bin, so a cloud of a few centimetres occupies
// one bin.
Pose2 linePose(int k) { return {1.55 + 0.1 * k, 2.05, 5.0 * M_PI / 180}; }

RbpfScan lineScan(int k) {
  return RbpfScan::prepare(test::roomScanAt(kMapFrame.inverse().compose(linePose(k))), Pose2{},
                           30.0, 30.0, 0.05, std::nullopt);
}

// One update at scan k of the line, with the exact odometry increment since scan k - 1.
RbpfUpdateRecord step(RbpfFilter& filter, int k) {
  const Pose2 increment = k == 0 ? Pose2{} : linePose(k - 1).between(linePose(k));
  return filter.update(lineScan(k), increment, 0.1 * k, static_cast<size_t>(k));
}

RbpfFilterSettings smallFilter(int particles) {
  RbpfFilterSettings s;
  s.particles = particles;
  return s;
}

std::set<const SharedTileMap::Tile*> tilesOf(const SharedTileMap& map) {
  std::set<const SharedTileMap::Tile*> tiles;
  map.forEachTile([&](const SharedTileMap::Tile* t) { tiles.insert(t); });
  return tiles;
}

// A chain of a million nodes (a long run's path). A recursive release survives 200000 nodes on
// an 8 MB stack at -O3 (its frames are small) but not 500000, so the chain is longer than that.
TEST(RbpfFilterTest, LongPathChainIsReleasedWithoutRecursion) {
  auto head = std::make_shared<RbpfPathNode>();
  for (size_t i = 1; i < 1000000; ++i) {
    auto node = std::make_shared<RbpfPathNode>();
    node->scan = i;
    node->parent = std::move(head);
    head = std::move(node);
  }
  head.reset();  // a recursive release would overflow the stack here
  SUCCEED();
}

// Two branches sharing their past: releasing one must stop at the shared node.
TEST(RbpfFilterTest, ReleasingOneBranchKeepsTheSharedPast) {
  std::shared_ptr<const RbpfPathNode> common;
  for (size_t i = 0; i < 1000; ++i) {
    auto node = std::make_shared<RbpfPathNode>();
    node->scan = i;
    node->parent = common;
    common = std::move(node);
  }
  auto a = std::make_shared<RbpfPathNode>();
  a->scan = 1000;
  a->parent = common;
  auto b = std::make_shared<RbpfPathNode>();
  b->scan = 1000;
  b->parent = common;
  common.reset();
  a.reset();
  size_t length = 0;
  size_t expected_scan = 1000;
  for (const RbpfPathNode* n = b.get(); n; n = n->parent.get()) {
    EXPECT_EQ(n->scan, expected_scan);
    if (expected_scan > 0) --expected_scan;
    ++length;
  }
  EXPECT_EQ(length, 1001u);
}

TEST(RbpfFilterTest, StartsWithUniformWeightsAtTheOrigin) {
  const Pose2 origin{1.0, 2.0, 0.7};
  const RbpfFilter filter(smallFilter(7), origin, 1);
  ASSERT_EQ(filter.particles().size(), 7u);
  for (const RbpfParticle& p : filter.particles()) {
    EXPECT_EQ(p.pose.x, origin.x);
    EXPECT_EQ(p.pose.y, origin.y);
    EXPECT_EQ(p.pose.yaw, origin.yaw);
  }
  for (double w : filter.normalisedWeights()) EXPECT_DOUBLE_EQ(w, 1.0 / 7);
  EXPECT_EQ(filter.mapBytes(), 0u);
  EXPECT_EQ(filter.resamplings(), 0u);
}

// The prior: offsets in the origin's frame with the configured deviations.
TEST(RbpfFilterTest, InitialSigmaSpreadsTheParticles) {
  RbpfFilterSettings s = smallFilter(2000);
  s.initial_sigma_xy = 0.1;
  s.initial_sigma_theta = 0.05;
  const Pose2 origin{1.0, 2.0, 0.7};
  const RbpfFilter filter(s, origin, 3);
  double sx = 0, sy = 0, st = 0, sxx = 0, syy = 0, stt = 0;
  for (const RbpfParticle& p : filter.particles()) {
    const Pose2 d = origin.between(p.pose);
    sx += d.x;
    sy += d.y;
    st += d.yaw;
    sxx += d.x * d.x;
    syy += d.y * d.y;
    stt += d.yaw * d.yaw;
  }
  const double n = 2000;
  // Means within 5 standard errors; deviations within 10% (their standard error is 1.6%).
  EXPECT_NEAR(sx / n, 0.0, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(sy / n, 0.0, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(st / n, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sxx / n), 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(syy / n), 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(stt / n), 0.05, 0.005);
}

// An uncertain start: the first scan is mapped once, from the origin, and every particle
// holds that one map; at the next scans the particles match against it and the cloud
// gathers around the true pose, so the spread falls well below the prior's.
TEST(RbpfFilterTest, UncertainStartSharesTheFirstMapAndGathers) {
  RbpfFilterSettings s = smallFilter(30);
  s.initial_sigma_xy = 0.03;
  s.initial_sigma_theta = 0.02;
  RbpfFilter filter(s, linePose(0), 11);
  const RbpfUpdateRecord first = step(filter, 0);
  EXPECT_GT(first.spread.position, 0.02);
  const std::set<const SharedTileMap::Tile*> tiles = tilesOf(filter.particles().front().map);
  for (const RbpfParticle& p : filter.particles()) EXPECT_EQ(tilesOf(p.map), tiles);
  EXPECT_EQ(filter.mapBytes(), tiles.size() * SharedTileMap::kTileBytes);
  // The map is the scan from the origin: it matches best there, not at a particle's pose.
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  const double at_origin = matcher.score(filter.particles().front().map, linePose(0), lineScan(0));
  for (const RbpfParticle& p : filter.particles()) {
    if (p.pose.distanceTo(linePose(0)) > 0.04) {
      EXPECT_GT(at_origin, matcher.score(p.map, p.pose, lineScan(0)));
    }
  }
  RbpfUpdateRecord last;
  for (int k = 1; k <= 3; ++k) last = step(filter, k);
  EXPECT_LT(last.spread.position, 0.5 * first.spread.position);
  const RbpfParticle& best = filter.particles()[filter.bestIndex()];
  EXPECT_LT(best.pose.distanceTo(linePose(3)), 0.03);
}

TEST(RbpfFilterTest, SameSeedSameParticlesOtherSeedOthers) {
  RbpfFilter a(smallFilter(6), linePose(0), 11), b(smallFilter(6), linePose(0), 11),
      c(smallFilter(6), linePose(0), 12);
  for (int k = 0; k < 5; ++k) {
    step(a, k);
    step(b, k);
    step(c, k);
  }
  ASSERT_EQ(a.particles().size(), b.particles().size());
  bool any_differs = false;
  for (size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles()[i].pose.x, b.particles()[i].pose.x) << i;
    EXPECT_EQ(a.particles()[i].pose.y, b.particles()[i].pose.y) << i;
    EXPECT_EQ(a.particles()[i].pose.yaw, b.particles()[i].pose.yaw) << i;
    EXPECT_EQ(a.particles()[i].log_weight_sum, b.particles()[i].log_weight_sum) << i;
    if (i < c.particles().size()) {
      any_differs = any_differs || a.particles()[i].pose.x != c.particles()[i].pose.x ||
                    a.particles()[i].pose.yaw != c.particles()[i].pose.yaw;
    }
  }
  EXPECT_TRUE(any_differs);
}

// Exact odometry in a room it maps as it goes: the best particle stays on the true path, and
// its path holds one node per update with the scan indices given. (Within 5 cm and 0.02 rad: on
// this line the particles run 1-3 cm ahead of the truth and up to 13 mrad off, because the
// likelihood the proposal fits is a staircase of beams switching between found and not found
// rather than a smooth peak.)
TEST(RbpfFilterTest, BestParticleFollowsTheTruePath) {
  RbpfFilter filter(smallFilter(10), linePose(0), 5);
  constexpr int kScans = 10;
  for (int k = 0; k < kScans; ++k) {
    const RbpfUpdateRecord r = step(filter, k);
    EXPECT_DOUBLE_EQ(r.time, 0.1 * k);
    EXPECT_EQ(r.particles, 10u);
    EXPECT_EQ(r.failed_matches, 0u);
    const RbpfParticle& best = filter.particles()[filter.bestIndex()];
    EXPECT_LT(best.pose.distanceTo(linePose(k)), 0.05) << k;
    EXPECT_LT(std::abs(normalizeAngle(best.pose.yaw - linePose(k).yaw)), 0.02) << k;
  }
  size_t nodes = 0;
  size_t scan = kScans;
  for (const RbpfPathNode* n = filter.particles()[filter.bestIndex()].path.get(); n;
       n = n->parent.get()) {
    EXPECT_EQ(n->scan, --scan);
    EXPECT_LT(n->pose.distanceTo(linePose(static_cast<int>(n->scan))), 0.05);
    ++nodes;
  }
  EXPECT_EQ(nodes, static_cast<size_t>(kScans));
  double sum = 0.0;
  for (double w : filter.normalisedWeights()) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

// The best particle is the one with the largest accumulated weight.
TEST(RbpfFilterTest, BestIndexHasTheLargestAccumulatedWeight) {
  RbpfFilter filter(smallFilter(8), linePose(0), 21);
  for (int k = 0; k < 3; ++k) step(filter, k);
  const size_t best = filter.bestIndex();
  for (const RbpfParticle& p : filter.particles()) {
    EXPECT_LE(p.log_weight_sum, filter.particles()[best].log_weight_sum);
  }
}

RbpfFilterSettings kldFilter(ResamplingScheme scheme) {
  RbpfFilterSettings s = smallFilter(30);
  s.scheme = scheme;
  s.kld.min_particles = 10;
  s.kld.max_particles = 30;
  return s;
}

// A cloud of a few centimetres in one bin: one bin needs 1 particle, clamped up to
// min_particles. With the alternating schedule update 0 builds the maps, 1 is selective, 2 is
// KLD whatever N_eff is.
TEST(RbpfFilterTest, AlternatingKldShrinksAConcentratedCloudToTheMinimum) {
  RbpfFilter filter(kldFilter(ResamplingScheme::kAlternatingKld), linePose(0), 7);
  EXPECT_EQ(step(filter, 0).resampling, "none");
  const RbpfUpdateRecord first = step(filter, 1);
  EXPECT_NE(first.resampling, "kld");
  EXPECT_EQ(first.particles_after, 30u);
  const RbpfUpdateRecord second = step(filter, 2);
  EXPECT_EQ(second.resampling, "kld");
  EXPECT_EQ(second.particles, 30u);
  EXPECT_EQ(second.particles_after, 10u);
  EXPECT_EQ(filter.particles().size(), 10u);
  EXPECT_EQ(filter.resamplings(), first.resampling == "selective" ? 2u : 1u);
  // The next (selective) update keeps the reduced count.
  EXPECT_EQ(step(filter, 3).particles_after, 10u);
}

// Particles spread over metres and radians occupy many bins (too far from the first map for
// its matches to gather them): KLD asks for more than the maximum, so the count stays there.
TEST(RbpfFilterTest, AlternatingKldKeepsTheMaximumForASpreadCloud) {
  RbpfFilterSettings s = kldFilter(ResamplingScheme::kAlternatingKld);
  s.initial_sigma_xy = 1.0;
  s.initial_sigma_theta = 1.0;
  RbpfFilter filter(s, linePose(0), 7);
  step(filter, 0);
  step(filter, 1);
  const RbpfUpdateRecord kld = step(filter, 2);
  EXPECT_EQ(kld.resampling, "kld");
  EXPECT_EQ(kld.particles_after, 30u);
}

// On-selective schedule: KLD-sampling replaces the selective step, so it runs exactly when
// N_eff falls below the threshold. A threshold of 1 resamples as soon as the weights differ
// (identical particles, as after the exact first step, weigh the same); 0 never.
TEST(RbpfFilterTest, KldOnSelectiveRunsOnlyWhenTheWeightsDegenerate) {
  RbpfFilterSettings always = kldFilter(ResamplingScheme::kSelectiveWithKld);
  always.resample_threshold = 1.0;
  RbpfFilter resampling(always, linePose(0), 7);
  size_t kld_steps = 0;
  for (int k = 0; k < 3; ++k) {
    const RbpfUpdateRecord r = step(resampling, k);
    EXPECT_NE(r.resampling, "selective") << k;
    kld_steps += r.resampling == "kld";
  }
  EXPECT_GE(kld_steps, 1u);
  EXPECT_EQ(resampling.particles().size(), 10u);

  RbpfFilterSettings never = kldFilter(ResamplingScheme::kSelectiveWithKld);
  never.resample_threshold = 0.0;
  RbpfFilter keeping(never, linePose(0), 7);
  for (int k = 0; k < 4; ++k) {
    const RbpfUpdateRecord r = step(keeping, k);
    EXPECT_EQ(r.resampling, "none") << k;
    EXPECT_EQ(r.particles_after, 30u) << k;
  }
  EXPECT_EQ(keeping.resamplings(), 0u);
}

// KldSettings::max_particles = 0 (the default) means the filter's initial count: a filter built
// directly with a KLD scheme never resamples to an empty set.
TEST(RbpfFilterTest, KldMaximumZeroMeansTheInitialCount) {
  RbpfFilterSettings s = smallFilter(30);
  s.scheme = ResamplingScheme::kAlternatingKld;
  s.kld.min_particles = 10;
  ASSERT_EQ(s.kld.max_particles, 0);  // the default
  s.initial_sigma_xy = 1.0;           // many bins: KLD asks for the maximum
  s.initial_sigma_theta = 1.0;
  RbpfFilter filter(s, linePose(0), 7);
  for (int k = 0; k < 3; ++k) step(filter, k);
  EXPECT_EQ(filter.particles().size(), 30u);
}

TEST(RbpfFilterTest, SelectiveSchemeKeepsTheParticleCount) {
  RbpfFilter filter(smallFilter(30), linePose(0), 7);
  for (int k = 0; k < 5; ++k) {
    const RbpfUpdateRecord r = step(filter, k);
    EXPECT_NE(r.resampling, "kld");
    EXPECT_EQ(r.particles_after, 30u);
  }
  EXPECT_EQ(filter.particles().size(), 30u);
}

// A threshold of 1 resamples as soon as the weights differ, and a tiny ogain makes them differ
// a lot: resampling duplicates particles, and the duplicates share their map tiles and path
// nodes with their source.
TEST(RbpfFilterTest, ResampledDuplicatesShareMapTiles) {
  RbpfFilterSettings s = smallFilter(8);
  s.resample_threshold = 1.0;
  s.ogain = 0.001;
  RbpfFilter filter(s, linePose(0), 9);
  RbpfUpdateRecord r;
  for (int k = 0; k < 4 && r.resampling != "selective"; ++k) r = step(filter, k);
  ASSERT_EQ(r.resampling, "selective");
  EXPECT_EQ(filter.resamplings(), 1u);
  const size_t single_map = tilesOf(filter.particles()[0].map).size() * SharedTileMap::kTileBytes;
  ASSERT_GT(single_map, 0u);
  EXPECT_LT(filter.mapBytes(), 8 * single_map);
  // Particles with the same tiles are copies of one source; mapBytes counts each source's tiles
  // once, and the copies share the source's path node too.
  std::map<std::set<const SharedTileMap::Tile*>, std::set<const RbpfPathNode*>> sources;
  for (const RbpfParticle& p : filter.particles()) sources[tilesOf(p.map)].insert(p.path.get());
  EXPECT_LT(sources.size(), 8u);
  size_t bytes = 0;
  for (const auto& [tiles, paths] : sources) {
    bytes += tiles.size() * SharedTileMap::kTileBytes;
    EXPECT_EQ(paths.size(), 1u);
  }
  EXPECT_EQ(filter.mapBytes(), bytes);
}

}  // namespace
}  // namespace slamsim::core

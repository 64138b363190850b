#include "slam_core/loop_closure/LoopClosureSearch.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "slam_core/graph/PathUncertainty.h"
#include "slam_core/graph/PoseGraph2d.h"
#include "slam_core/scan_matching/BranchAndBoundMatcher.h"
#include "slam_core/scan_matching/LocalMap2d.h"
#include "slam_core/scan_matching/PointToLineIcp.h"

namespace slamsim::core {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Fewer points than this say too little about the place to close a loop on.
constexpr size_t kMinQueryPoints = 20;

}  // namespace

std::vector<Eigen::Vector2d> pointsWithinRange(const std::vector<Eigen::Vector2d>& points,
                                               double max_range) {
  std::vector<Eigen::Vector2d> near;
  near.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    if (p.norm() <= max_range) near.push_back(p);
  }
  return near;
}

// A finished submap: its points in the frame of its anchor node, what queries are matched
// against.
struct LoopClosureSearch::Submap {
  int anchor = 0;                                    // node id
  int last = 0;                                      // newest node id in it
  std::vector<Eigen::Vector2d> points;               // anchor frame
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // anchor frame
  std::unique_ptr<BranchAndBoundMatcher> matcher;    // see matcherOf()
  std::uint64_t matcher_used = 0;
  std::unique_ptr<LocalMap2d> icp_map;
};

LoopClosureSearch::LoopClosureSearch(const LoopClosureSettings& settings, double submap_resolution)
    : settings_(settings), submap_resolution_(submap_resolution) {}

LoopClosureSearch::~LoopClosureSearch() = default;
LoopClosureSearch::LoopClosureSearch(LoopClosureSearch&&) noexcept = default;
LoopClosureSearch& LoopClosureSearch::operator=(LoopClosureSearch&&) noexcept = default;

void LoopClosureSearch::addSubmap(int anchor, int last, std::vector<Eigen::Vector2d> points) {
  auto s = std::make_unique<Submap>();
  s->anchor = anchor;
  s->last = last;
  s->points = std::move(points);
  for (const Eigen::Vector2d& p : s->points) s->centre += p;
  if (!s->points.empty()) s->centre /= static_cast<double>(s->points.size());
  s->icp_map = std::make_unique<LocalMap2d>(1, submap_resolution_);
  s->icp_map->addKeyScan(s->points);
  submaps_.push_back(std::move(s));
}

LoopClosureSearch::Window LoopClosureSearch::windowFor(int anchor,
                                                       const PathUncertainty* uncertainty) const {
  const double k = settings_.window_sigmas;
  Window w{settings_.linear_window, settings_.angular_window};
  if (uncertainty == nullptr) return w;
  const std::optional<double> position = uncertainty->positionSigma(anchor);
  const std::optional<double> heading = uncertainty->headingSigma(anchor);
  // Beyond the uncertainty's bound: as uncertain as the caps allow.
  const double linear = position ? k * *position : settings_.max_linear_window;
  const double angular = heading ? k * *heading : settings_.max_angular_window;
  w.linear = std::clamp(linear, settings_.linear_window,
                        std::max(settings_.linear_window, settings_.max_linear_window));
  w.angular = std::clamp(angular, settings_.angular_window,
                         std::max(settings_.angular_window, settings_.max_angular_window));
  return w;
}

std::vector<LoopClosureSearch::Candidate> LoopClosureSearch::candidates(
    const LoopClosureQuery& query, const std::vector<Pose2>& node_poses,
    const PathUncertainty* uncertainty) const {
  const Pose2& here = node_poses[query.node];
  std::vector<std::pair<double, Candidate>> near;
  for (size_t i = 0; i < submaps_.size(); ++i) {
    const Submap& s = *submaps_[i];
    if (query.node - s.last < settings_.min_keyframe_gap) continue;
    const Window window = windowFor(s.anchor, uncertainty);
    // What a scan sees of the submap, plus where the uncertainty lets the submap lie.
    const double radius = settings_.search_radius + (window.linear - settings_.linear_window);
    const Pose2 centre = node_poses[s.anchor].compose({s.centre.x(), s.centre.y(), 0.0});
    const double d = here.distanceTo(centre);
    if (d <= radius) near.push_back({d, Candidate{static_cast<int>(i), window}});
  }
  // Nearest first; ties (equal distances) in submap order, so the choice is deterministic.
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (near.size() > static_cast<size_t>(settings_.max_candidates)) {
    near.resize(settings_.max_candidates);
  }
  std::vector<Candidate> out;
  out.reserve(near.size());
  for (const auto& [distance, candidate] : near) out.push_back(candidate);
  return out;
}

std::optional<LoopClosureConstraint> LoopClosureSearch::search(const LoopClosureQuery& query,
                                                               const std::vector<Pose2>& node_poses,
                                                               const PathUncertainty* uncertainty) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Candidate> tried = candidates(query, node_poses, uncertainty);
  if (!tried.empty()) ++stats_.searches;
  const std::vector<Eigen::Vector2d> points = pointsWithinRange(query.points, settings_.max_range);
  std::optional<LoopClosureConstraint> accepted;
  if (points.size() >= kMinQueryPoints) {
    for (const Candidate& c : tried) {
      accepted = tryCandidate(query, points, *submaps_[c.submap], node_poses, c.window);
      if (accepted) break;
    }
  }
  stats_.seconds += secondsSince(start);
  return accepted;
}

std::optional<LoopClosureConstraint> LoopClosureSearch::tryCandidate(
    const LoopClosureQuery& query, const std::vector<Eigen::Vector2d>& points, Submap& submap,
    const std::vector<Pose2>& node_poses, const Window& window) {
  // The guess: where the current estimates put the query's sensor in the submap's frame.
  const Pose2 guess =
      node_poses[submap.anchor].between(node_poses[query.node]).compose(query.sensor_in_node);
  const std::optional<Match> matched = match(points, submap, guess, window);
  if (!matched) return std::nullopt;
  const std::optional<Pose2> verified = verify(points, submap, matched->sensor);
  if (!verified) return std::nullopt;
  LoopClosureConstraint c;
  c.from = submap.anchor;
  c.to = query.node;
  c.relative = verified->compose(query.sensor_in_node.inverse());
  c.information = diagonalInformation(settings_.sigma_translation, settings_.sigma_rotation);
  c.score = matched->score;
  return c;
}

const BranchAndBoundMatcher& LoopClosureSearch::matcherOf(Submap& submap) {
  // A living-room lap revisits a handful of places; 32 sets of grids cover several laps' worth
  // of candidates (a 10 x 8 m submap's grids take about 0.4 MB).
  constexpr int kKeptMatchers = 32;
  submap.matcher_used = ++matcher_uses_;
  if (submap.matcher) return *submap.matcher;
  BranchAndBoundSettings bnb;
  bnb.resolution = submap_resolution_;
  bnb.sigma = submap_resolution_;
  submap.matcher = std::make_unique<BranchAndBoundMatcher>(submap.points, bnb);
  ++stats_.matcher_builds;
  if (++matchers_built_ > kKeptMatchers) {
    Submap* oldest = nullptr;
    for (const auto& s : submaps_) {
      if (s->matcher && (oldest == nullptr || s->matcher_used < oldest->matcher_used)) {
        oldest = s.get();
      }
    }
    oldest->matcher.reset();
    --matchers_built_;
  }
  return *submap.matcher;
}

std::optional<LoopClosureSearch::Match> LoopClosureSearch::match(
    const std::vector<Eigen::Vector2d>& points, Submap& submap, const Pose2& guess,
    const Window& window) {
  Match m;
  const BranchAndBoundMatcher& matcher = matcherOf(submap);
  if (!matcher.match(points, guess, window.linear, window.angular, settings_.threshold, &m.sensor,
                     &m.score)) {
    return std::nullopt;
  }
  ++stats_.matches;
  const bool widened = window.linear > settings_.linear_window + 1e-9 ||
                       window.angular > settings_.angular_window + 1e-9;
  if (widened && settings_.ambiguity_margin > 0.0) {
    // Any rival within the margin of the best, away from it, makes the place ambiguous.
    const ExcludedPoses around_best{m.sensor, settings_.ambiguity_linear,
                                    settings_.ambiguity_angular};
    const double rival_bar = std::max(0.0, m.score - settings_.ambiguity_margin);
    Pose2 rival;
    if (matcher.match(points, guess, window.linear, window.angular, rival_bar, &rival, nullptr,
                      &around_best)) {
      ++stats_.rejected_as_ambiguous;
      return std::nullopt;
    }
  }
  return m;
}

std::optional<Pose2> LoopClosureSearch::verify(const std::vector<Eigen::Vector2d>& points,
                                               const Submap& submap, const Pose2& matched) {
  if (!settings_.verify) return matched;
  const IcpResult refined = matchPointToLine(points, *submap.icp_map, matched);
  if (!refined.ok || refined.pose.distanceTo(matched) > settings_.max_refinement) {
    ++stats_.rejected_by_refinement;
    return std::nullopt;
  }
  return refined.pose;
}

}  // namespace slamsim::core

#include "slam_core/scan_matching/BranchAndBoundMatcher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace slamsim::core {
namespace {

constexpr double kMaxValue = 255.0;

// Translations are whole cells: one discretised scan per yaw serves every translation, and a
// candidate's score is a sum of cell lookups.
struct SearchWindow {
  int linear_cells = 0;   // translations i, j in [-linear_cells, linear_cells]
  int angular_steps = 0;  // yaws center.yaw + (k - angular_steps) step, k in [0, yaws())
  double angular_step = 0.0;
  int side() const { return 2 * linear_cells + 1; }
  int yaws() const { return 2 * angular_steps + 1; }
};

// A node of the search tree: the yaws [k, k + 2^a) (clipped to the window) times the
// translations [i, i + 2^h) x [j, j + 2^h), h being the level it is scored on. `sum` bounds the
// summed cell values of every pose in it; it is the exact sum when a = h = 0.
struct Candidate {
  int k = 0, a = 0, i = 0, j = 0;
  uint32_t sum = 0;
  int64_t key = 0;  // order of (k, j, i) of the node's first pose, for ties
};

bool searchedFirst(const Candidate& a, const Candidate& b) {
  return a.sum != b.sum ? a.sum > b.sum : a.key < b.key;
}

// floor() of a coordinate in cells. Clamped so that a far outlier cannot overflow int (it lands
// off the grid either way); truncation and a correction instead of std::floor, which is a library
// call without SSE4.1 and dominated the search.
int cellIndex(double cells) {
  const double v = std::min(std::max(cells, -1e8), 1e8);
  const int t = static_cast<int>(v);
  return t - (v < t);
}

// Likelihood exp(-d^2 / 2 sigma^2) of the nearest map point at each cell centre, cut at 3 sigma:
// the minimum d^2 is splatted around each point, the exponential taken once per cell.
MaxGrid likelihoodGrid(const std::vector<Eigen::Vector2d>& points,
                       const BranchAndBoundSettings& settings, Eigen::Vector2d* origin) {
  MaxGrid grid;
  if (points.empty()) return grid;
  const double res = settings.resolution;
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double cutoff = 3.0 * settings.sigma;
  const int radius = static_cast<int>(std::ceil(cutoff / res));
  // Cells farther than the kernel from every point hold 0 and score like cells off the grid.
  const int margin = radius + 1;
  *origin = lo - Eigen::Vector2d::Constant(margin * res);
  grid.width = static_cast<int>(std::ceil((hi.x() - lo.x()) / res)) + 2 * margin + 1;
  grid.height = static_cast<int>(std::ceil((hi.y() - lo.y()) / res)) + 2 * margin + 1;
  const size_t cells = static_cast<size_t>(grid.width) * grid.height;
  const float far = static_cast<float>(cutoff * cutoff);
  std::vector<float> nearest(cells, std::numeric_limits<float>::infinity());
  for (const Eigen::Vector2d& p : points) {
    const int c0 = cellIndex((p.x() - origin->x()) / res);
    const int r0 = cellIndex((p.y() - origin->y()) / res);
    for (int r = std::max(0, r0 - radius); r <= std::min(grid.height - 1, r0 + radius); ++r) {
      const double dy = origin->y() + (r + 0.5) * res - p.y();
      for (int c = std::max(0, c0 - radius); c <= std::min(grid.width - 1, c0 + radius); ++c) {
        const double dx = origin->x() + (c + 0.5) * res - p.x();
        float& cell = nearest[static_cast<size_t>(r) * grid.width + c];
        cell = std::min(cell, static_cast<float>(dx * dx + dy * dy));
      }
    }
  }
  grid.cells.resize(cells);
  const double inv_two_sigma2 = 1.0 / (2.0 * settings.sigma * settings.sigma);
  for (size_t n = 0; n < cells; ++n) {
    grid.cells[n] =
        nearest[n] > far
            ? 0
            : static_cast<uint8_t>(std::lround(kMaxValue * std::exp(-nearest[n] * inv_two_sigma2)));
  }
  return grid;
}

// Level h from level h - 1: a 2^h block is four 2^(h-1) blocks offset by s = 2^(h-1), so two
// separable max passes (rows, then columns) give O(cells) per level, the same result as a sliding
// window maximum of width 2^h over the likelihood grid.
MaxGrid nextLevel(const MaxGrid& below, int h) {
  const int s = 1 << (h - 1);
  MaxGrid up;
  up.pad = (1 << h) - 1;
  up.width = below.width + s;  // the likelihood grid's width plus the larger pad
  up.height = below.height + s;
  // Row pass: x over the new range, y over the old one.
  std::vector<uint8_t> rows(static_cast<size_t>(up.width) * below.height);
  for (int row = 0; row < below.height; ++row) {
    const uint8_t* in = below.cells.data() + static_cast<size_t>(row) * below.width;
    uint8_t* out = rows.data() + static_cast<size_t>(row) * up.width;
    for (int col = 0; col < up.width; ++col) {
      // New column col is cell x = col - up.pad, i.e. old columns col - s and col.
      const uint8_t left = col - s >= 0 ? in[col - s] : 0;
      const uint8_t right = col < below.width ? in[col] : 0;
      out[col] = std::max(left, right);
    }
  }
  up.cells.resize(static_cast<size_t>(up.width) * up.height);
  for (int row = 0; row < up.height; ++row) {
    const uint8_t* low =
        row - s >= 0 ? rows.data() + static_cast<size_t>(row - s) * up.width : nullptr;
    const uint8_t* high =
        row < below.height ? rows.data() + static_cast<size_t>(row) * up.width : nullptr;
    uint8_t* out = up.cells.data() + static_cast<size_t>(row) * up.width;
    for (int col = 0; col < up.width; ++col) {
      out[col] = std::max(low ? low[col] : uint8_t{0}, high ? high[col] : uint8_t{0});
    }
  }
  return up;
}

// `center_cells`: the window centre from the grid origin, in cells.
SearchWindow searchWindow(const std::vector<Eigen::Vector2d>& points, double resolution,
                          const MaxGrid& grid, const Eigen::Vector2d& center_cells,
                          double linear_window, double angular_window) {
  SearchWindow window;
  double max_range = 0.0;
  for (const Eigen::Vector2d& p : points) max_range = std::max(max_range, p.norm());
  // A translation farther from every cell of the grid than the scan reaches puts every point off
  // it: capping there keeps a huge window (a "search everywhere") finite.
  const double far_x =
      std::max(std::abs(center_cells.x()), std::abs(grid.width - center_cells.x()));
  const double far_y =
      std::max(std::abs(center_cells.y()), std::abs(grid.height - center_cells.y()));
  const double useful = std::max(far_x, far_y) * resolution + max_range + resolution;
  // The epsilon keeps a window that is a whole number of cells from losing its last one.
  window.linear_cells = static_cast<int>(
      std::floor(std::min(std::max(0.0, linear_window), useful) / resolution + 1e-9));
  const double half = std::min(std::max(0.0, angular_window), M_PI);
  const double step = angularSearchStep(resolution, max_range);
  if (half > 0.0 && step > 0.0) {
    // Shrunk to divide the window: both of its edges are searched.
    window.angular_steps = static_cast<int>(std::ceil(half / step - 1e-9));
    window.angular_step = half / window.angular_steps;
  }
  return window;
}

// The cells a scan point can fall in, at translation (0, 0), for any yaw of a group of yaws.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Max of a level over the cells [x0, x1 + 2^h) x [y0, y1 + 2^h) shifted by (i, j): blocks of the
// level starting every 2^h cells from x0 up to x1 (and from y0 to y1) cover it.
uint8_t maxOverBox(const MaxGrid& level, int size, const CellBox& box, int i, int j) {
  uint8_t value = 0;
  for (int y = box.y0;; y = std::min(y + size, box.y1)) {
    for (int x = box.x0;; x = std::min(x + size, box.x1)) {
      value = std::max(value, level.at(x + i, y + j));
      if (x == box.x1) break;
    }
    if (y == box.y1) break;
  }
  return value;
}

// Depth-first branch and bound (Hess et al. 2016, Algorithm 3) over yaws and translations. The
// paper scores every yaw of the window on the top level; with the step of eq. (7) that is
// thousands of yaws for long ranges and a wide window, and that first pass alone would exceed the
// time budget. So a node of level h also groups 2^h yaws: the farthest point sweeps about 2^h
// cells over them (one per step), and the node is bounded on level h over the box each point
// sweeps, widened by the block. Splitting a node halves its translations and its yaws, down to
// single poses on level 0 (measured against grouping 2^(h-1) or 2^(h-2) yaws per level: fewest
// lookups). Children are searched best first; a node is dropped when its bound cannot beat the
// best pose so far. `best_` starts as the bar set by min_score with an infinite key, so a pose
// must reach min_score to be kept.
class BranchAndBound {
 public:
  BranchAndBound(const std::vector<MaxGrid>& levels, const std::vector<Eigen::Vector2d>& points,
                 const Pose2& center, const SearchWindow& window, const Eigen::Vector2d& origin,
                 double resolution, uint32_t min_sum, const ExcludedPoses* excluded)
      : levels_(levels),
        center_(center),
        window_(window),
        offset_((Eigen::Vector2d(center.x, center.y) - origin) / resolution),
        slot_(static_cast<size_t>(window.yaws()), -1),
        box_slot_(static_cast<size_t>(window.yaws()) * levels.size(), -1),
        resolution_(resolution) {
    if (excluded) excluded_ = *excluded;
    best_.sum = min_sum;
    best_.key = std::numeric_limits<int64_t>::max();
    // In cells from here on: a cell index is then one floor, no division.
    points_.reserve(points.size());
    ranges_.reserve(points.size());
    for (const Eigen::Vector2d& p : points) {
      points_.push_back(p / resolution);
      ranges_.push_back(points_.back().norm());
    }
  }

  void run() {
    const int top = static_cast<int>(levels_.size()) - 1;
    const int size = 1 << top, n = window_.linear_cells;
    std::vector<Candidate> candidates;
    for (int k = 0; k < window_.yaws(); k += size) {
      const int group = groupLog(k, top);
      const CellBox* boxes = group > 0 ? sweptBoxes(k, group) : nullptr;
      for (int j = -n; j <= n; j += size) {
        for (int i = -n; i <= n; i += size) {
          const Candidate c = boxes ? swept(top, k, group, boxes, i, j) : exact(top, k, i, j);
          if (!pruned(c)) candidates.push_back(c);
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(), searchedFirst);
    branch(top, candidates.data(), candidates.size());
  }

  void exhaustive() {
    const int n = window_.linear_cells;
    for (int k = 0; k < window_.yaws(); ++k) {
      for (int j = -n; j <= n; ++j) {
        for (int i = -n; i <= n; ++i) {
          const Candidate c = exact(0, k, i, j);
          if (!pruned(c) && !isExcluded(c)) accept(c);
        }
      }
    }
  }

  bool found() const { return found_; }
  const Candidate& best() const { return best_; }

 private:
  // Keys order (k, j, i) like the exhaustive scan, so both keep the same pose among equals.
  int64_t key(int k, int i, int j) const {
    const int64_t side = window_.side();
    return (static_cast<int64_t>(k) * side + (j + window_.linear_cells)) * side +
           (i + window_.linear_cells);
  }

  // A node cannot hold a pose better than best_: lower bound, or equal and no earlier key.
  bool pruned(const Candidate& c) const {
    return c.sum < best_.sum || (c.sum == best_.sum && c.key >= best_.key);
  }

  void accept(const Candidate& c) {
    best_ = c;
    found_ = true;
  }

  // A single pose (a leaf) the caller asked to leave out.
  bool isExcluded(const Candidate& c) const {
    if (!excluded_) return false;
    const double dx = center_.x + c.i * resolution_ - excluded_->around.x;
    const double dy = center_.y + c.j * resolution_ - excluded_->around.y;
    const double dyaw = normalizeAngle(yaw(c.k) - excluded_->around.yaw);
    return std::abs(dx) <= excluded_->linear && std::abs(dy) <= excluded_->linear &&
           std::abs(dyaw) <= excluded_->angular;
  }

  double yaw(double k) const {
    return center_.yaw + (k - window_.angular_steps) * window_.angular_step;
  }

  // The group of 2^a yaws from k shrinks to a single yaw (a = 0) at the window's end.
  int groupLog(int k, int a) const { return k + 1 < window_.yaws() ? a : 0; }

  // Cells of the points for yaw k at translation (0, 0), interleaved x, y; computed on first use
  // (most yaws of a wide window are pruned as groups and never discretised).
  const int* cells(int k) {
    int& slot = slot_[static_cast<size_t>(k)];
    if (slot < 0) {
      slot = static_cast<int>(cells_.size());
      const double c = std::cos(yaw(k)), s = std::sin(yaw(k));
      for (const Eigen::Vector2d& p : points_) {
        cells_.push_back(cellIndex(c * p.x() - s * p.y() + offset_.x()));
        cells_.push_back(cellIndex(s * p.x() + c * p.y() + offset_.y()));
      }
    }
    return cells_.data() + slot;
  }

  Candidate exact(int h, int k, int i, int j) {
    const MaxGrid& level = levels_[static_cast<size_t>(h)];
    const int* xy = cells(k);
    const int dx = i + level.pad, dy = j + level.pad;
    const auto width = static_cast<unsigned>(level.width);
    const auto height = static_cast<unsigned>(level.height);
    const uint8_t* values = level.cells.data();
    uint32_t sum = 0;
    for (size_t n = 0; n < points_.size(); ++n) {
      const auto col = static_cast<unsigned>(xy[2 * n] + dx);
      const auto row = static_cast<unsigned>(xy[2 * n + 1] + dy);
      if (col < width && row < height) sum += values[static_cast<size_t>(row) * width + col];
    }
    return {k, 0, i, j, sum, key(k, i, j)};
  }

  // The boxes of the group of 2^a yaws from k, one per point; computed on first use, as a group
  // is met again under each translation block it is searched with. Each point of a yaw in the
  // group stays within the chord 2 rho sin(phi / 2) of its position at the group's middle yaw, phi
  // the half-width of the group; the margin absorbs rounding.
  const CellBox* sweptBoxes(int k, int a) {
    // Groups of 2^a yaws start at multiples of 2^a: one slot per (a, k / 2^a).
    int& slot = box_slot_[static_cast<size_t>(a) * window_.yaws() + (k >> a)];
    if (slot >= 0) return box_cells_.data() + slot;
    slot = static_cast<int>(box_cells_.size());
    const int last = std::min(k + (1 << a), window_.yaws()) - 1;
    const double middle = yaw(0.5 * (k + last));
    const double half = 0.5 * (last - k) * window_.angular_step;
    const double chord = 2.0 * std::sin(0.5 * half);
    const double c = std::cos(middle), s = std::sin(middle);
    for (size_t n = 0; n < points_.size(); ++n) {
      const Eigen::Vector2d& p = points_[n];
      const double x = c * p.x() - s * p.y() + offset_.x(), y = s * p.x() + c * p.y() + offset_.y();
      const double reach = chord * ranges_[n] + 1e-6;
      box_cells_.push_back(
          {cellIndex(x - reach), cellIndex(y - reach), cellIndex(x + reach), cellIndex(y + reach)});
    }
    return box_cells_.data() + slot;
  }

  // Bound of a group of yaws from its boxes. This loop is most of the search time: the common
  // case, a box on the grid and at most a block wide (the step of eq. (7) keeps every sweep of 2^h
  // yaws under 2^h cells), takes four lookups and no bounds checks.
  Candidate swept(int h, int k, int a, const CellBox* boxes, int i, int j) const {
    const MaxGrid& level = levels_[static_cast<size_t>(h)];
    const int size = 1 << h, dx = i + level.pad, dy = j + level.pad;
    const auto width = static_cast<unsigned>(level.width);
    const auto height = static_cast<unsigned>(level.height);
    const uint8_t* values = level.cells.data();
    uint32_t sum = 0;
    for (size_t n = 0; n < points_.size(); ++n) {
      const CellBox& box = boxes[n];
      const auto c0 = static_cast<unsigned>(box.x0 + dx), c1 = static_cast<unsigned>(box.x1 + dx);
      const auto r0 = static_cast<unsigned>(box.y0 + dy), r1 = static_cast<unsigned>(box.y1 + dy);
      if (box.x1 - box.x0 <= size && box.y1 - box.y0 <= size && c0 < width && c1 < width &&
          r0 < height && r1 < height) {
        const uint8_t* low = values + static_cast<size_t>(r0) * width;
        const uint8_t* high = values + static_cast<size_t>(r1) * width;
        sum += std::max(std::max(low[c0], low[c1]), std::max(high[c0], high[c1]));
      } else {
        sum += maxOverBox(level, size, box, i, j);
      }
    }
    return {k, a, i, j, sum, key(k, i, j)};
  }

  // `candidates` are nodes of level h sorted by searchedFirst: once one is pruned, so is the
  // rest, since best_ only gets better.
  void branch(int h, const Candidate* candidates, size_t count) {
    for (size_t c = 0; c < count; ++c) {
      const Candidate& parent = candidates[c];
      if (pruned(parent)) return;
      if (h == 0) {
        // Bounds above stay valid without the excluded poses: they bound a superset.
        if (!isExcluded(parent)) accept(parent);
        continue;
      }
      // Translations halve; so do yaws while the group is wider than the next level's.
      const int child_h = h - 1, s = 1 << child_h, n = window_.linear_cells;
      const int child_a = std::min(parent.a, child_h);
      std::array<Candidate, 8> children;
      size_t kept = 0;
      const int end = std::min(parent.k + (1 << parent.a), window_.yaws());
      for (int k = parent.k; k < end; k += 1 << child_a) {
        const int group = groupLog(k, child_a);
        const CellBox* boxes = group > 0 ? sweptBoxes(k, group) : nullptr;
        for (int dj = 0; dj <= s; dj += s) {
          for (int di = 0; di <= s; di += s) {
            const int i = parent.i + di, j = parent.j + dj;
            if (i > n || j > n) continue;
            const Candidate child =
                boxes ? swept(child_h, k, group, boxes, i, j) : exact(child_h, k, i, j);
            if (pruned(child)) continue;
            // Insertion into the sorted prefix: at most eight children.
            size_t at = kept++;
            for (; at > 0 && searchedFirst(child, children[at - 1]); --at) {
              children[at] = children[at - 1];
            }
            children[at] = child;
          }
        }
      }
      branch(child_h, children.data(), kept);
    }
  }

  const std::vector<MaxGrid>& levels_;
  Pose2 center_;
  SearchWindow window_;
  Eigen::Vector2d offset_;               // window centre from the grid origin, cells
  std::vector<Eigen::Vector2d> points_;  // sensor frame, cells
  std::vector<double> ranges_;           // cells
  std::vector<int> slot_;                // per yaw: offset into cells_, or -1
  std::vector<int> cells_;
  std::vector<int> box_slot_;  // per (a, k / 2^a): offset into box_cells_, or -1
  std::vector<CellBox> box_cells_;
  double resolution_;
  std::optional<ExcludedPoses> excluded_;
  Candidate best_;
  bool found_ = false;
};
}  // namespace

double angularSearchStep(double resolution, double max_range) {
  if (max_range <= 0.0) return M_PI;
  // acos saturates at pi for a scan shorter than half a cell: any yaw then looks the same.
  const double cosine = 1.0 - resolution * resolution / (2.0 * max_range * max_range);
  return std::acos(std::max(-1.0, cosine));
}

BranchAndBoundMatcher::BranchAndBoundMatcher(const std::vector<Eigen::Vector2d>& map_points,
                                             const BranchAndBoundSettings& settings)
    : settings_(settings) {
  levels_.push_back(likelihoodGrid(map_points, settings_, &origin_));
  if (levels_.front().cells.empty()) return;
  for (int h = 1; h < std::max(1, settings_.depth); ++h) {
    levels_.push_back(nextLevel(levels_.back(), h));
  }
}

size_t BranchAndBoundMatcher::memoryBytes() const {
  size_t bytes = sizeof(*this);
  for (const MaxGrid& level : levels_) bytes += sizeof(MaxGrid) + level.cells.capacity();
  return bytes;
}

bool BranchAndBoundMatcher::match(const std::vector<Eigen::Vector2d>& scan_points,
                                  const Pose2& center, double linear_window, double angular_window,
                                  double min_score, Pose2* result, double* score,
                                  const ExcludedPoses* excluded) const {
  return search(scan_points, center, linear_window, angular_window, min_score, false, result, score,
                excluded);
}

bool BranchAndBoundMatcher::matchExhaustive(const std::vector<Eigen::Vector2d>& scan_points,
                                            const Pose2& center, double linear_window,
                                            double angular_window, double min_score, Pose2* result,
                                            double* score, const ExcludedPoses* excluded) const {
  return search(scan_points, center, linear_window, angular_window, min_score, true, result, score,
                excluded);
}

bool BranchAndBoundMatcher::matchFullSearch(const std::vector<Eigen::Vector2d>& scan_points,
                                            double min_score, Pose2* result, double* score) const {
  const MaxGrid& grid = levels_.front();
  const double res = settings_.resolution;
  const Pose2 center{origin_.x() + 0.5 * grid.width * res, origin_.y() + 0.5 * grid.height * res,
                     0.0};
  const double half_extent = 0.5 * std::max(grid.width, grid.height) * res;
  return match(scan_points, center, half_extent, M_PI, min_score, result, score);
}

bool BranchAndBoundMatcher::search(const std::vector<Eigen::Vector2d>& scan_points,
                                   const Pose2& center, double linear_window, double angular_window,
                                   double min_score, bool exhaustive, Pose2* result, double* score,
                                   const ExcludedPoses* excluded) const {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan_points.size());
  for (const Eigen::Vector2d& p : scan_points) {
    if (p.allFinite()) points.push_back(p);
  }
  if (levels_.front().cells.empty() || points.empty()) return false;
  const double res = settings_.resolution;
  const Eigen::Vector2d center_cells = (Eigen::Vector2d(center.x, center.y) - origin_) / res;
  const SearchWindow window =
      searchWindow(points, res, levels_.front(), center_cells, linear_window, angular_window);
  // Scores compare as integer sums; a pose reaches min_score when its sum reaches this.
  const double full = kMaxValue * static_cast<double>(points.size());
  const double bar = std::ceil(std::max(0.0, min_score) * full - 1e-6);
  if (bar > full) return false;
  BranchAndBound bnb(levels_, points, center, window, origin_, res, static_cast<uint32_t>(bar),
                     excluded);
  if (exhaustive) {
    bnb.exhaustive();
  } else {
    bnb.run();
  }
  if (!bnb.found()) return false;
  const Candidate& best = bnb.best();
  if (result) {
    *result = {center.x + best.i * res, center.y + best.j * res,
               normalizeAngle(center.yaw + (best.k - window.angular_steps) * window.angular_step)};
  }
  if (score) *score = best.sum / full;
  return true;
}

}  // namespace slamsim::core

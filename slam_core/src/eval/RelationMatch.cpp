#include "slam_core/eval/RelationMatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace slamsim::core {
namespace {

// The scans by stamp: (stamp, scan index) sorted, so that the nearest scan is found by bisection
// whatever the order of the log's stamps.
class StampIndex {
 public:
  explicit StampIndex(const std::vector<double>& stamps) {
    sorted_.reserve(stamps.size());
    for (size_t i = 0; i < stamps.size(); ++i) sorted_.emplace_back(stamps[i], i);
    std::sort(sorted_.begin(), sorted_.end());
  }

  struct Lookup {
    size_t scan = 0;
    double offset = std::numeric_limits<double>::infinity();  // s; infinite with no scans
    bool tie = false;                                         // another scan is exactly as near
  };

  // The nearest scan. Its stamp is the first at or after `stamp` or the last before it; a
  // repeat of either sits right beside it in the sorted order, so four entries decide.
  Lookup nearest(double stamp) const {
    Lookup best;
    const auto consider = [&](size_t k) {
      const double d = std::abs(sorted_[k].first - stamp);
      if (d < best.offset) {
        best = {sorted_[k].second, d, false};
      } else if (d == best.offset) {
        best.tie = true;
      }
    };
    const auto at =
        std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(stamp, size_t{0}));
    const size_t k = static_cast<size_t>(at - sorted_.begin());
    if (k < sorted_.size()) consider(k);
    if (k + 1 < sorted_.size()) consider(k + 1);
    if (k >= 1) consider(k - 1);
    if (k >= 2) consider(k - 2);
    return best;
  }

 private:
  std::vector<std::pair<double, size_t>> sorted_;
};

}  // namespace

double RelationMatch::usedFraction() const {
  return in_file == 0 ? 1.0 : static_cast<double>(matched.size()) / static_cast<double>(in_file);
}

RelationMatch matchRelations(const std::vector<Relation>& relations,
                             const std::vector<double>& scan_stamps, double tolerance) {
  const StampIndex index(scan_stamps);
  RelationMatch match;
  match.in_file = relations.size();
  for (const Relation& r : relations) {
    const StampIndex::Lookup a = index.nearest(r.t1);
    const StampIndex::Lookup b = index.nearest(r.t2);
    if (!(a.offset <= tolerance) || !(b.offset <= tolerance)) {
      ++match.unmatched;
    } else if (a.tie || b.tie) {
      ++match.ambiguous;
    } else {
      match.matched.push_back({a.scan, b.scan, r.motion});
      match.max_offset = std::max({match.max_offset, a.offset, b.offset});
    }
  }
  return match;
}

}  // namespace slamsim::core

#pragma once

#include <cstddef>
#include <vector>

#include "slam_core/eval/RelationsMetric.h"

namespace slamsim::core {

// Which relations of a relations file name scans of a log, and which scans they name. A
// relation is scored only when both its stamps were matched, so these counts say how much of
// the file a score stands on.
struct RelationMatch {
  std::vector<MatchedRelation> matched;  // in the file's order
  size_t in_file = 0;
  size_t unmatched = 0;     // relations with a stamp that no scan is within the tolerance of
  size_t ambiguous = 0;     // relations with a stamp two scans are equally near (a repeated stamp)
  double max_offset = 0.0;  // s, the largest distance of a matched stamp to its scan's

  double usedFraction() const;  // matched relations of those in the file (1 for an empty file)
};

// Matches each relation's stamps to the nearest of `scan_stamps` (one per scan, in the log's
// order, which need not be sorted: Intel's go backwards in places), when it is at most
// `tolerance` seconds away. Nearest, not equal: a relations file written with fewer decimals
// than the log still names the same scans. A stamp exactly as near to two scans (a stamp the
// log repeats) names neither, since nothing says which of them the ground truth was made for.
RelationMatch matchRelations(const std::vector<Relation>& relations,
                             const std::vector<double>& scan_stamps, double tolerance);

}  // namespace slamsim::core

#pragma once

#include <string>

#include "slam_core/graph/PoseGraph2d.h"

namespace slamsim::core {

// g2o's 2D text format, which g2o, g2o_viewer and GTSAM's readG2o load:
//   VERTEX_SE2 id x y theta
//   EDGE_SE2 from to dx dy dtheta i11 i12 i13 i22 i23 i33   (information, upper triangle)
// g2o has no loop-closure flag. The writer does not encode it; the reader marks as a loop
// closure every edge that does not join consecutive vertices (|to - from| != 1), the
// convention of the standard 2D datasets (Intel, M3500) and of graphs whose odometry edges
// chain keyframe i to i + 1. So the flag round-trips exactly for such graphs only.

// Vertex i is written with id i, then the edges in order; numbers with 17 significant digits,
// so reading them back gives the same doubles.
std::string formatG2o(const PoseGraph2d& graph);
// formatG2o written atomically (temp + rename). Throws IoError.
void writeG2o(const std::string& path, const PoseGraph2d& graph);

// Reads VERTEX_SE2 and EDGE_SE2 lines in any order; blank lines, '#' comments and every other
// tag (FIX, VERTEX_XY, ...) are skipped. Vertices are renumbered 0..n-1 in ascending file id
// (the identity for files formatG2o writes); edges keep file order. Throws IoError naming path
// and line for a bad number or id, a missing or extra field, a duplicate vertex id, an edge
// to an unknown vertex or onto itself, or an information that is not positive definite.
PoseGraph2d readG2o(const std::string& path);

}  // namespace slamsim::core

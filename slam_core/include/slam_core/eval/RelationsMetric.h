#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// One ground-truth relation of the Freiburg benchmark: the motion from the pose at t1 to the
// pose at t2, expressed in the t1 frame (file line `t1 t2 x y z roll pitch yaw`).
struct Relation {
  double t1 = 0.0;
  double t2 = 0.0;
  Pose2 motion;
};

// Reads a relations file; throws IoError naming file and line.
std::vector<Relation> readRelations(const std::string& path);
// The same from text in memory, `path` naming it in errors.
std::vector<Relation> parseRelations(const std::string& content, const std::string& path);

// A relation whose two stamps name scans of a trajectory (RelationMatch finds them): the
// indices of those scans, in the trajectory's order.
struct MatchedRelation {
  size_t first = 0;   // the scan at t1
  size_t second = 0;  // the scan at t2
  Pose2 motion;       // the relation's motion, from the first scan to the second
};

struct RelationsResult {
  size_t used = 0;  // relations scored
  // Mean and standard deviation (n - 1) of the absolute and the squared errors.
  double trans_mean = 0.0, trans_std = 0.0, trans_sq_mean = 0.0, trans_sq_std = 0.0;  // m, m^2
  double rot_mean = 0.0, rot_std = 0.0, rot_sq_mean = 0.0, rot_sq_std = 0.0;          // rad, rad^2
};

// The relations metric of Kuemmerle et al. (2009) as Hess et al. (2016) report it: for each
// relation, E = (P1^-1 P2) * R^-1; translational error |t(E)|, rotational error |angle(E)|.
// `poses` holds the estimated pose at each scan, `relations` the relations matched to those
// scans; an index past `poses` throws std::out_of_range.
RelationsResult evaluateRelations(const std::vector<Pose2>& poses,
                                  const std::vector<MatchedRelation>& relations);

}  // namespace slamsim::core

#include "slam_core/eval/RelationsMetric.h"

#include <cmath>
#include <sstream>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {
namespace {

void meanAndStd(const std::vector<double>& v, double* mean, double* stddev) {
  *mean = 0.0;
  *stddev = 0.0;
  if (v.empty()) return;
  for (double x : v) *mean += x;
  *mean /= static_cast<double>(v.size());
  if (v.size() < 2) return;
  double s = 0.0;
  for (double x : v) s += (x - *mean) * (x - *mean);
  *stddev = std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

std::vector<Relation> readRelations(const std::string& path) {
  return parseRelations(readFile(path), path);
}

std::vector<Relation> parseRelations(const std::string& content, const std::string& path) {
  std::istringstream in(content);
  std::vector<Relation> relations;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#') continue;
    std::istringstream fields(text);
    Relation r;
    double z, roll, pitch;
    if (!(fields >> r.t1 >> r.t2 >> r.motion.x >> r.motion.y >> z >> roll >> pitch >>
          r.motion.yaw)) {
      throw IoError(path + ":" + std::to_string(line) + ": expected `t1 t2 x y z roll pitch yaw`");
    }
    std::string extra;
    if (fields >> extra) {
      throw IoError(path + ":" + std::to_string(line) + ": more than 8 fields (`" + extra + "`)");
    }
    if (!std::isfinite(r.t1) || !std::isfinite(r.t2) || !std::isfinite(r.motion.x) ||
        !std::isfinite(r.motion.y) || !std::isfinite(r.motion.yaw)) {
      throw IoError(path + ":" + std::to_string(line) + ": values must be finite");
    }
    relations.push_back(r);
  }
  if (relations.empty())
    throw IoError(path + ": no relations (`t1 t2 x y z roll pitch yaw` lines)");
  return relations;
}

RelationsResult evaluateRelations(const std::vector<Pose2>& poses,
                                  const std::vector<MatchedRelation>& relations) {
  RelationsResult result;
  std::vector<double> trans, rot, trans_sq, rot_sq;
  for (const MatchedRelation& r : relations) {
    const Pose2 estimated = poses.at(r.first).between(poses.at(r.second));
    const Pose2 error = estimated.compose(r.motion.inverse());
    const double t = std::hypot(error.x, error.y);
    const double w = std::abs(normalizeAngle(error.yaw));
    trans.push_back(t);
    rot.push_back(w);
    trans_sq.push_back(t * t);
    rot_sq.push_back(w * w);
  }
  result.used = trans.size();
  meanAndStd(trans, &result.trans_mean, &result.trans_std);
  meanAndStd(trans_sq, &result.trans_sq_mean, &result.trans_sq_std);
  meanAndStd(rot, &result.rot_mean, &result.rot_std);
  meanAndStd(rot_sq, &result.rot_sq_mean, &result.rot_sq_std);
  return result;
}

}  // namespace slamsim::core

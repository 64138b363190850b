#include "slam_core/io/TumTrajectory.h"

#include <cstdio>
#include <sstream>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {

std::string formatTum(const std::vector<StampedPose3>& poses) {
  std::string out;
  out.reserve(poses.size() * 96);
  char line[256];
  for (const StampedPose3& p : poses) {
    const Eigen::Quaterniond& q = p.orientation;
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.time,
                  p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w());
    out += line;
  }
  return out;
}

void writeTum(const std::string& path, const std::vector<StampedPose3>& poses) {
  writeFileAtomically(path, formatTum(poses));
}

std::vector<StampedPose3> readTum(const std::string& path) {
  std::istringstream in(readFile(path));
  std::vector<StampedPose3> poses;
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (text.empty() || text[0] == '#') continue;
    std::istringstream fields(text);
    StampedPose3 p;
    double qx, qy, qz, qw;
    if (!(fields >> p.time >> p.position.x() >> p.position.y() >> p.position.z() >> qx >> qy >>
          qz >> qw)) {
      throw IoError(path + ":" + std::to_string(line_number) +
                    ": expected 8 numbers `t x y z qx qy qz qw`");
    }
    p.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
    poses.push_back(p);
  }
  return poses;
}

}  // namespace slamsim::core

#include "slam_core/io/PcdFile.h"

#include <cstring>
#include <sstream>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {

std::string encodePcd(const PointCloud& cloud) {
  const size_t n = cloud.points.size();
  std::ostringstream header;
  header << "# .PCD v0.7 - slamsim 3D lidar scan, time in s after the scan start\n"
         << "VERSION 0.7\nFIELDS x y z time ring\nSIZE 4 4 4 4 2\nTYPE F F F F U\n"
         << "COUNT 1 1 1 1 1\nWIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n
         << "\nDATA binary\n";
  std::string out = header.str();
  const size_t record = 18;
  const size_t start = out.size();
  out.resize(start + n * record);
  char* p = &out[start];
  for (const PointCloud::Point& q : cloud.points) {
    std::memcpy(p, &q.x, 4);
    std::memcpy(p + 4, &q.y, 4);
    std::memcpy(p + 8, &q.z, 4);
    std::memcpy(p + 12, &q.time, 4);
    std::memcpy(p + 16, &q.ring, 2);
    p += record;
  }
  return out;
}

std::string encodePcdPoints(const std::vector<Eigen::Vector3f>& points) {
  const size_t n = points.size();
  std::ostringstream header;
  header << "# .PCD v0.7 - slamsim 3D map\n"
         << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << n
         << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
  std::string out = header.str();
  const size_t start = out.size();
  out.resize(start + n * 12);
  char* p = &out[start];
  for (const Eigen::Vector3f& q : points) {
    std::memcpy(p, q.data(), 12);
    p += 12;
  }
  return out;
}

PointCloud decodePcd(const std::string& bytes) {
  const size_t data = bytes.find("DATA binary\n");
  const size_t points_at = bytes.find("\nPOINTS ");
  if (data == std::string::npos || points_at == std::string::npos) {
    throw IoError("PCD: not a binary slamsim PCD");
  }
  const size_t start = data + 12;
  // Digits only: stoul would take "-1" as the largest count, and throws its own exceptions.
  const size_t count_at = points_at + 8;
  const std::string count = bytes.substr(count_at, bytes.find('\n', count_at) - count_at);
  if (count.empty() || count.size() > 18 || count.find_first_not_of("0123456789") != count.npos) {
    throw IoError("PCD: bad POINTS count");
  }
  const size_t n = std::stoull(count);
  // Compared by division: n * 18 wraps around for a corrupt count.
  if (n > (bytes.size() - start) / 18) throw IoError("PCD: truncated point data");
  PointCloud cloud;
  cloud.points.resize(n);
  const char* p = bytes.data() + start;
  for (PointCloud::Point& q : cloud.points) {
    std::memcpy(&q.x, p, 4);
    std::memcpy(&q.y, p + 4, 4);
    std::memcpy(&q.z, p + 8, 4);
    std::memcpy(&q.time, p + 12, 4);
    std::memcpy(&q.ring, p + 16, 2);
    p += 18;
  }
  return cloud;
}

}  // namespace slamsim::core

#include "slam_core/io/CarmenLogReader.h"

#include <bzlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string readBzip2(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw IoError("cannot read " + path);
  int error = BZ_OK;
  BZFILE* bz = BZ2_bzReadOpen(&error, file, 0, 0, nullptr, 0);
  std::string out;
  char buffer[1 << 16];
  while (error == BZ_OK) {
    const int n = BZ2_bzRead(&error, bz, buffer, sizeof(buffer));
    if (n > 0) out.append(buffer, static_cast<size_t>(n));
  }
  const bool ok = error == BZ_STREAM_END;
  BZ2_bzReadClose(&error, bz);
  std::fclose(file);
  if (!ok) throw IoError(path + ": corrupt or truncated bzip2 data");
  return out;
}

// Splits a line into whitespace-separated tokens without copying.
std::vector<std::pair<const char*, size_t>> tokens(const char* begin, const char* end) {
  std::vector<std::pair<const char*, size_t>> out;
  const char* p = begin;
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    const char* start = p;
    while (p < end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
    if (p > start) out.emplace_back(start, static_cast<size_t>(p - start));
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::vector<std::pair<const char*, size_t>>& t, const std::string& where)
      : t_(t), where_(where) {}
  double number(size_t i) const {
    if (i >= t_.size()) throw IoError(where_ + ": line too short");
    char* end = nullptr;
    const std::string text(t_[i].first, t_[i].second);
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
      throw IoError(where_ + ": expected a number, got '" + text + "'");
    }
    return v;
  }
  // A count field: an integer in [lo, hi] that the line is long enough to hold (a count is
  // never trusted to size memory before that).
  size_t count(size_t i, double lo, double hi, const char* what) const {
    const double v = number(i);
    if (v != std::floor(v) || v < lo || v > hi) {
      throw IoError(where_ + ": " + what + " must be an integer in [" + std::to_string(long(lo)) +
                    ", " + std::to_string(long(hi)) + "], got '" +
                    std::string(t_[i].first, t_[i].second) + "'");
    }
    const size_t n = static_cast<size_t>(v);
    if (i + 1 + n > t_.size()) {
      throw IoError(where_ + ": line shorter than its " + std::to_string(n) + " " + what);
    }
    return n;
  }
  // A coordinate or range: finite and within `limit` in magnitude (beyond it a value is a
  // corrupt field, and would make maps grow without bound).
  double bounded(size_t i, double limit, const char* what) const {
    const double v = number(i);
    if (std::abs(v) > limit) {
      throw IoError(where_ + ": " + what + " " + std::string(t_[i].first, t_[i].second) +
                    " is out of range (|value| <= " + std::to_string(long(limit)) + ")");
    }
    return v;
  }
  Pose2 pose(size_t i) const {
    return {bounded(i, kMaxCoordinate, "coordinate"), bounded(i + 1, kMaxCoordinate, "coordinate"),
            bounded(i + 2, kMaxAngle, "angle")};
  }
  size_t size() const { return t_.size(); }

  static constexpr double kMaxCoordinate = 1e7;  // m
  static constexpr double kMaxAngle = 1e3;       // rad (angles are wrapped later)
  static constexpr double kMaxRange = 1e5;       // m
  static constexpr double kMaxBeams = 1e5;

 private:
  const std::vector<std::pair<const char*, size_t>>& t_;
  const std::string& where_;
};

void setFlaserAngles(LidarScan& scan, size_t n) {
  const bool inclusive = n == 181 || n == 361;
  scan.angle_min = -M_PI / 2.0;
  scan.angle_increment =
      inclusive ? M_PI / static_cast<double>(n - 1) : M_PI / static_cast<double>(n);
}

// A log whose laser stamps never move forward (all equal, or running backwards from the first)
// cannot be integrated by any filter.
void checkTimeAdvances(const CarmenLog& log, const std::string& source_name) {
  double first = 0.0, last = 0.0;
  bool any = false;
  for (const CarmenMessage& m : log.messages) {
    if (m.kind != CarmenMessage::Kind::kLaser) continue;
    if (!any) first = m.monotonic_time;
    last = m.monotonic_time;
    any = true;
  }
  if (log.lasers >= 2 && !(last > first)) {
    throw IoError(source_name + ": time never advances across its " + std::to_string(log.lasers) +
                  " laser messages (stamps all equal or running "
                  "backwards)");
  }
}

// Each reader fills `m` from its line's fields and returns the index of the line's timestamp.
size_t readOdom(const LineParser& f, const std::string& where, CarmenMessage& m) {
  if (f.size() < 10) throw IoError(where + ": ODOM needs 9 fields");
  m.kind = CarmenMessage::Kind::kOdometry;
  m.odometry = f.pose(1);
  m.velocity = {f.number(4), 0.0, f.number(5)};
  return 7;
}

size_t readFlaser(const LineParser& f, const std::string& where, CarmenMessage& m) {
  const size_t n = f.count(1, 1, LineParser::kMaxBeams, "readings");
  if (f.size() < 2 + n + 6 + 1)
    throw IoError(where + ": FLASER shorter than its " + std::to_string(n) + " readings");
  m.kind = CarmenMessage::Kind::kLaser;
  m.scan.ranges.resize(n);
  for (size_t k = 0; k < n; ++k) {
    m.scan.ranges[k] = f.bounded(2 + k, LineParser::kMaxRange, "range");
  }
  setFlaserAngles(m.scan, n);
  size_t i = 2 + n;
  m.laser = f.pose(i);
  m.odometry = f.pose(i + 3);
  i += 6;
  return i;
}

size_t readRobotLaser(const LineParser& f, const std::string& where, CarmenMessage& m) {
  m.kind = CarmenMessage::Kind::kLaser;
  m.scan.angle_min = f.bounded(2, 2 * M_PI, "start angle");
  m.scan.angle_increment = f.bounded(4, 2 * M_PI, "angular resolution");
  if (m.scan.angle_increment <= 0.0) {
    throw IoError(where + ": angular resolution must be > 0");
  }
  m.scan.range_max = f.bounded(5, LineParser::kMaxRange, "max range");
  const size_t n = f.count(8, 1, LineParser::kMaxBeams, "readings");
  m.scan.ranges.resize(n);
  for (size_t k = 0; k < n; ++k) {
    m.scan.ranges[k] = f.bounded(9 + k, LineParser::kMaxRange, "range");
  }
  size_t i = 9 + n;
  const size_t remissions = f.count(i, 0, LineParser::kMaxBeams, "remissions");
  i += 1 + remissions;
  m.laser = f.pose(i);
  m.odometry = f.pose(i + 3);
  m.velocity = {f.number(i + 6), 0.0, f.number(i + 7)};
  i += 11;
  return i;
}

size_t readTruePos(const LineParser& f, CarmenMessage& m) {
  m.kind = CarmenMessage::Kind::kTruePos;
  m.truth = f.pose(1);
  m.odometry = f.pose(4);
  return 7;
}

// Nothing for the kinds that are not read: rear lasers, PARAM, SYNC, NMEA, ...
std::optional<size_t> readMessage(const std::string& kind, const LineParser& f,
                                  const std::string& where, CarmenMessage& m, CarmenLog& log) {
  if (kind == "ODOM") {
    const size_t i = readOdom(f, where, m);
    ++log.odometry;
    return i;
  }
  if (kind == "FLASER" || kind == "ROBOTLASER1") {
    const size_t i = kind == "FLASER" ? readFlaser(f, where, m) : readRobotLaser(f, where, m);
    ++log.lasers;
    return i;
  }
  if (kind == "TRUEPOS") return readTruePos(f, m);
  return std::nullopt;
}

// The no-return value: the largest reading, if it is a repeated sentinel rather than a range.
void markNoReturns(CarmenLog& log) {
  double largest = 0.0;
  size_t readings = 0;
  for (const CarmenMessage& m : log.messages) {
    for (double r : m.scan.ranges) largest = std::max(largest, r), ++readings;
  }
  size_t at_largest = 0;
  for (const CarmenMessage& m : log.messages) {
    for (double r : m.scan.ranges) at_largest += r == largest;
  }
  const bool sentinel = readings > 0 && at_largest * 1000 >= readings;
  log.no_return_range = sentinel ? largest : 0.0;
  for (CarmenMessage& m : log.messages) {
    if (m.kind != CarmenMessage::Kind::kLaser) continue;
    double usable_max = 0.0;
    for (double& r : m.scan.ranges) {
      if (r <= 0.0 || (sentinel && r >= largest) ||
          (m.scan.range_max > 0 && r >= m.scan.range_max)) {
        r = LidarScan::kNoReturn;
      } else {
        usable_max = std::max(usable_max, r);
      }
    }
    if (m.scan.range_max <= 0.0) m.scan.range_max = sentinel ? largest : usable_max;
    m.scan.time = m.time;
    m.scan.beam_time.assign(m.scan.ranges.size(), 0.0);
  }
}

}  // namespace

CarmenLog parseCarmenLog(const std::string& text, const std::string& source_name) {
  CarmenLog log;
  int line_number = 0;
  double last_time = -std::numeric_limits<double>::infinity();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (eol == nullptr) eol = end;
    ++line_number;
    const auto t = tokens(p, eol);
    p = eol + 1;
    if (t.empty() || t[0].first[0] == '#') continue;
    const std::string kind(t[0].first, t[0].second);
    const std::string where = source_name + ":" + std::to_string(line_number);
    const LineParser f(t, where);
    CarmenMessage m;
    m.line = line_number;
    const std::optional<size_t> time_field = readMessage(kind, f, where, m, log);
    if (!time_field) continue;
    m.time = f.number(*time_field);
    last_time = std::max(last_time, m.time);
    m.monotonic_time = last_time;
    log.messages.push_back(std::move(m));
  }
  markNoReturns(log);
  checkTimeAdvances(log, source_name);
  return log;
}

CarmenLog readCarmenLog(const std::string& path) {
  const std::string text = endsWith(path, ".bz2") ? readBzip2(path) : readFile(path);
  return parseCarmenLog(text, path);
}

}  // namespace slamsim::core

#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/messages/OdometryReading.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/messages/RgbdFrame.h"
#include "slam_core/messages/TotalStationObservation.h"

namespace slamsim::core {

// A complete 2D scan and the pose of the laser that took it on the robot.
struct ScanMessage {
  static constexpr const char* kKindName = "lidar2d";
  static constexpr const char* kKindDescription = "2D scans";
  static constexpr char kLogTag = 'L';
  LidarScan scan;
  Pose2 laser_in_base;

  double stamp() const { return scan.time; }

  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.scan);
    visit(s.laser_in_base);
  }
};

// A complete 3D scan and the pose of its lidar on the robot.
struct CloudMessage {
  static constexpr const char* kKindName = "lidar3d";
  static constexpr const char* kKindDescription = "3D scans";
  static constexpr char kLogTag = 'C';
  PointCloud cloud;
  Eigen::Isometry3d sensor_in_base = Eigen::Isometry3d::Identity();

  double stamp() const { return cloud.time; }

  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.cloud);
    visit(s.sensor_in_base);
  }
};

// A total station's observation of a target (the robot's prism or a control point) and the
// position of the station that made it, in the world frame of its survey.
struct TotalStationMessage {
  static constexpr const char* kKindName = "total_station";
  static constexpr const char* kKindDescription = "total-station observations";
  static constexpr char kLogTag = 'P';
  TotalStationObservation observation;
  Eigen::Vector3d station_position = Eigen::Vector3d::Zero();

  double stamp() const { return observation.time; }

  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.observation);
    visit(s.station_position);
  }
};

// Every message the SLAM core takes in, as one type: what a run hands its pipeline, what the
// SLAM input log records, what transport faults delay or drop. Each alternative names its kind,
// its log tag, its stamp and its fields itself, so the log, the faults, the feed and the
// pipelines' consumers need no list of their own. A new kind of input: its type (here, beside
// the others, or in a header of its own), one line here and one in MessageKind, in the same
// place.
using SlamMessage = std::variant<OdometryReading, ImuSample, ScanMessage, CloudMessage,
                                 TotalStationMessage, RgbdFrame>;

// SlamMessage's alternatives by name, in the same order.
enum class MessageKind : std::uint8_t {
  kOdometry,
  kImu,
  kLidar2d,
  kLidar3d,
  kTotalStation,
  kRgbd,
};
inline constexpr int kMessageKindCount = static_cast<int>(std::variant_size_v<SlamMessage>);
static_assert(static_cast<int>(MessageKind::kRgbd) + 1 == kMessageKindCount,
              "one MessageKind per SlamMessage alternative");

inline MessageKind kindOf(const SlamMessage& message) {
  return static_cast<MessageKind>(message.index());
}
// The alternative of a kind.
template <MessageKind kind>
using MessageOf = std::variant_alternative_t<static_cast<size_t>(kind), SlamMessage>;
static_assert(std::is_same_v<MessageOf<MessageKind::kLidar2d>, ScanMessage>);
static_assert(std::is_same_v<MessageOf<MessageKind::kTotalStation>, TotalStationMessage>);

// The kind's name in files and messages (odometry, imu, lidar2d, lidar3d, total_station, rgbd),
// and what it is, for a sentence ("wheel odometry", "an IMU", "2D scans", ...).
const char* messageKindName(MessageKind kind);
const char* messageKindDescription(MessageKind kind);
// The kind with this SLAM input log tag, or nothing.
std::optional<MessageKind> messageKindOfLogTag(char tag);
char logTagOf(MessageKind kind);
// Every kind, in order.
const std::vector<MessageKind>& allMessageKinds();

// When the message was measured: a scan's first beam, a sample's or an observation's instant.
double stampOf(const SlamMessage& message);

// A set of message kinds: what a pipeline takes in, what a run passes on.
class MessageKinds {
 public:
  MessageKinds() = default;
  MessageKinds(std::initializer_list<MessageKind> kinds) {
    for (MessageKind k : kinds) add(k);
  }

  void add(MessageKind kind) { bits_ |= bit(kind); }
  bool contains(MessageKind kind) const { return (bits_ & bit(kind)) != 0; }
  bool empty() const { return bits_ == 0; }
  // The set's kinds in kind order.
  std::vector<MessageKind> list() const;
  MessageKinds operator|(const MessageKinds& other) const {
    MessageKinds out;
    out.bits_ = bits_ | other.bits_;
    return out;
  }
  bool operator==(const MessageKinds& other) const { return bits_ == other.bits_; }

 private:
  static std::uint32_t bit(MessageKind kind) { return 1u << static_cast<unsigned>(kind); }
  std::uint32_t bits_ = 0;
};

}  // namespace slamsim::core

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "slam_core/messages/SlamMessage.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::core {
namespace {

TEST(SlamMessageTest, KindsFollowTheAlternativesAndHaveDistinctNamesAndTags) {
  EXPECT_EQ(kindOf(SlamMessage(OdometryReading{})), MessageKind::kOdometry);
  EXPECT_EQ(kindOf(SlamMessage(ImuSample{})), MessageKind::kImu);
  EXPECT_EQ(kindOf(SlamMessage(ScanMessage{})), MessageKind::kLidar2d);
  EXPECT_EQ(kindOf(SlamMessage(CloudMessage{})), MessageKind::kLidar3d);
  EXPECT_EQ(kindOf(SlamMessage(TotalStationMessage{})), MessageKind::kTotalStation);
  EXPECT_EQ(kindOf(SlamMessage(RgbdFrame{})), MessageKind::kRgbd);
  std::set<std::string> names;
  std::set<char> tags = {'S', 'T'};  // the log's records that are not messages
  for (MessageKind k : allMessageKinds()) {
    EXPECT_TRUE(names.insert(messageKindName(k)).second) << messageKindName(k);
    EXPECT_TRUE(tags.insert(logTagOf(k)).second) << messageKindName(k);
    EXPECT_EQ(messageKindOfLogTag(logTagOf(k)), k);
  }
  EXPECT_EQ(allMessageKinds().size(), static_cast<size_t>(kMessageKindCount));
  EXPECT_FALSE(messageKindOfLogTag('S').has_value());
  EXPECT_STREQ(messageKindName(MessageKind::kTotalStation), "total_station");
  EXPECT_STREQ(messageKindDescription(MessageKind::kImu), "an IMU");
}

TEST(SlamMessageTest, StampIsTheMeasurementTime) {
  ScanMessage scan;
  scan.scan.time = 1.5;
  EXPECT_EQ(stampOf(scan), 1.5);
  TotalStationMessage sighting;
  sighting.observation.time = 2.25;
  EXPECT_EQ(stampOf(sighting), 2.25);
  CloudMessage cloud;
  cloud.cloud.time = 3.0;
  EXPECT_EQ(stampOf(cloud), 3.0);
  EXPECT_EQ(stampOf(ImuSample{4.0, {}, {}}), 4.0);
}

TEST(SlamMessageTest, KindSetsHoldWhatIsAdded) {
  MessageKinds set = {MessageKind::kImu, MessageKind::kLidar2d};
  EXPECT_TRUE(set.contains(MessageKind::kImu));
  EXPECT_FALSE(set.contains(MessageKind::kOdometry));
  EXPECT_FALSE(set.empty());
  EXPECT_TRUE(MessageKinds{}.empty());
  const MessageKinds both = set | MessageKinds{MessageKind::kOdometry};
  EXPECT_EQ(both.list(), (std::vector<MessageKind>{MessageKind::kOdometry, MessageKind::kImu,
                                                   MessageKind::kLidar2d}));
  set.add(MessageKind::kOdometry);
  EXPECT_TRUE(set == both);
}

// dispatch() calls the pipeline's method of the message's kind and passes its estimate on.
struct Recorder : SlamPipeline {
  std::string calls;
  void addOdometry(const OdometryReading&) override { calls += "O"; }
  void addImu(const ImuSample&) override { calls += "I"; }
  PoseEstimate addScan(const LidarScan& s, const Pose2& mount) override {
    calls += "L";
    return {s.time, mount};
  }
  StampedPose3 addCloud(const PointCloud& c, const Eigen::Isometry3d&) override {
    calls += "C";
    StampedPose3 p;
    p.time = c.time;
    return p;
  }
  void addTotalStation(const TotalStationMessage&) override { calls += "P"; }
  void addRgbd(const RgbdFrame&) override { calls += "R"; }
  std::vector<PoseEstimate> trajectory() const override { return {}; }
  OccupancyRaster map() const override { return {}; }
};

TEST(SlamMessageTest, DispatchReachesTheMethodOfTheKind) {
  Recorder r;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(dispatch(r, OdometryReading{})));
  dispatch(r, ImuSample{});
  ScanMessage scan;
  scan.scan.time = 7.0;
  scan.laser_in_base = {0.1, 0.2, 0.3};
  const OnlineEstimate e = dispatch(r, scan);
  ASSERT_TRUE(std::holds_alternative<PoseEstimate>(e));
  EXPECT_EQ(std::get<PoseEstimate>(e).time, 7.0);
  EXPECT_EQ(std::get<PoseEstimate>(e).pose.yaw, 0.3);
  CloudMessage cloud;
  cloud.cloud.time = 8.0;
  EXPECT_EQ(std::get<StampedPose3>(dispatch(r, cloud)).time, 8.0);
  dispatch(r, TotalStationMessage{});
  dispatch(r, RgbdFrame{});
  EXPECT_EQ(r.calls, "OILCPR");
}

}  // namespace
}  // namespace slamsim::core

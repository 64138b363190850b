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
  RgbdFrame frame;
  frame.time = 4.5;
  EXPECT_EQ(stampOf(frame), 4.5);
  EXPECT_EQ(stampOf(OdometryReading{0.5, {}, std::nullopt}), 0.5);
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

// add() hands each message to the pipeline's consumer of its kind and passes its estimate on.
struct Recorder : SlamPipeline {
  std::string calls;
  OnlineEstimate consume(const OdometryReading&) override { return note("O"); }
  OnlineEstimate consume(const ImuSample&) override { return note("I"); }
  OnlineEstimate consume(const ScanMessage& m) override {
    note("L");
    return PoseEstimate{m.scan.time, m.laser_in_base};
  }
  OnlineEstimate consume(const CloudMessage& m) override {
    note("C");
    StampedPose3 p;
    p.time = m.cloud.time;
    return p;
  }
  OnlineEstimate consume(const TotalStationMessage&) override { return note("P"); }
  OnlineEstimate consume(const RgbdFrame&) override { return note("R"); }
  std::vector<PoseEstimate> trajectory() const override { return {}; }
  OccupancyRaster map() const override { return {}; }
  OnlineEstimate note(const char* call) {
    calls += call;
    return {};
  }
};

TEST(SlamMessageTest, AddReachesTheConsumerOfTheKind) {
  Recorder r;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.add(OdometryReading{})));
  r.add(ImuSample{});
  ScanMessage scan;
  scan.scan.time = 7.0;
  scan.laser_in_base = {0.1, 0.2, 0.3};
  const OnlineEstimate e = r.add(scan);
  ASSERT_TRUE(std::holds_alternative<PoseEstimate>(e));
  EXPECT_EQ(std::get<PoseEstimate>(e).time, 7.0);
  EXPECT_EQ(std::get<PoseEstimate>(e).pose.yaw, 0.3);
  CloudMessage cloud;
  cloud.cloud.time = 8.0;
  EXPECT_EQ(std::get<StampedPose3>(r.add(cloud)).time, 8.0);
  EXPECT_EQ(r.addCloud(cloud.cloud, {}).time, 8.0);
  r.add(TotalStationMessage{});
  r.add(RgbdFrame{});
  EXPECT_EQ(r.calls, "OILCCPR");
}

// A pipeline that does not take a kind of message ignores it; asking one for the estimate of
// a scan kind it does not take is a programming error, reported as one.
TEST(SlamMessageTest, KindsAPipelineDoesNotTakeAreIgnored) {
  struct ScansOnly : SlamPipeline {
    OnlineEstimate consume(const ScanMessage& m) override { return PoseEstimate{m.scan.time, {}}; }
    std::vector<PoseEstimate> trajectory() const override { return {}; }
    OccupancyRaster map() const override { return {}; }
  } p;
  EXPECT_TRUE(std::holds_alternative<std::monostate>(p.add(ImuSample{})));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(p.add(CloudMessage{})));
  EXPECT_THROW(p.addCloud(PointCloud{}, {}), std::logic_error);
  EXPECT_EQ(p.addScan(LidarScan{}, {}).time, 0.0);
}

}  // namespace
}  // namespace slamsim::core

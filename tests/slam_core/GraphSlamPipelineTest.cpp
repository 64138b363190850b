#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticRoom.h"
#include "slam_core/eval/LoopClosureLabels.h"
#include "slam_core/io/G2oFile.h"
#include "slam_core/pipelines/GraphSlamPipeline.h"

namespace slamsim::core {
namespace {

// Two laps of a 1 m circle in the synthetic room, one scan every 5 cm, the odometry exact.
Pose2 circlePose(int i) {
  const double a = 0.05 * i;  // rad along the circle (5 cm steps)
  return {2.0 + std::cos(a), 2.0 + std::sin(a), normalizeAngle(a + M_PI / 2)};
}
constexpr int kScans = 2 * 126;

GraphSlamSettings smallRoomSettings() {
  GraphSlamSettings s;
  s.submap_keyframes = 6;  // a lap is 25 keyframes
  s.loop_closure.min_keyframe_gap = 15;
  s.optimize_every = 5;
  s.keyframe_distance = 0.22;  // 5 steps of the circle (a 0.249 m chord; 4 make 0.200 m)
  s.keyframe_angle = 10.0;
  return s;
}

struct LoopDrive {
  std::unique_ptr<GraphSlamPipeline> pipeline;
  std::vector<Pose2> truth;
  std::vector<PoseEstimate> online;
};

LoopDrive drive(const GraphSlamSettings& settings) {
  LoopDrive run;
  run.pipeline = std::make_unique<GraphSlamPipeline>(settings, circlePose(0));
  for (int i = 0; i < kScans; ++i) {
    const Pose2 pose = circlePose(i);
    run.truth.push_back(pose);
    run.pipeline->add(OdometryReading{0.1 * i, pose, std::nullopt});
    LidarScan scan = test::roomScanAt(pose);
    scan.time = 0.1 * i;
    run.online.push_back(run.pipeline->addScan(scan, {}));
  }
  run.pipeline->finish();
  return run;
}

TEST(GraphSlamPipelineTest, SecondLapClosesTrueLoopsAndKeepsThePath) {
  const LoopDrive run = drive(smallRoomSettings());
  const std::vector<LoopClosure> closures = run.pipeline->loopClosures();
  ASSERT_GE(closures.size(), 5u);
  const LoopClosureLabels labels = labelLoopClosures(closures, run.truth);
  EXPECT_EQ(labels.false_closures, 0u);
  for (const LoopClosure& c : closures) {
    const Pose2 error = run.truth[c.from_scan].between(run.truth[c.to_scan]).between(c.relative);
    EXPECT_LT(std::hypot(error.x, error.y), 0.02);
    EXPECT_LT(std::abs(error.yaw), 0.01);
  }
  const std::vector<PoseEstimate> t = run.pipeline->trajectory();
  ASSERT_EQ(t.size(), static_cast<size_t>(kScans));
  for (int i = 0; i < kScans; ++i) {
    EXPECT_LT(t[i].pose.distanceTo(run.truth[i]), 0.02) << i;
    EXPECT_DOUBLE_EQ(t[i].time, 0.1 * i);
  }
}

TEST(GraphSlamPipelineTest, GraphHasAVertexPerKeyframeAndAnEdgePerStepAndClosure) {
  const LoopDrive run = drive(smallRoomSettings());
  const PoseGraph2d& g = run.pipeline->graph();
  // 5 cm steps, a keyframe every 25 cm: every 5th scan, and the first.
  EXPECT_EQ(g.vertexCount(), static_cast<size_t>((kScans - 1) / 5 + 1));
  EXPECT_EQ(g.edgeCount(), g.vertexCount() - 1 + run.pipeline->loopClosures().size());
  size_t loop_edges = 0;
  for (const PoseGraphEdge& e : g.edges()) loop_edges += e.loop_closure ? 1 : 0;
  EXPECT_EQ(loop_edges, run.pipeline->loopClosures().size());
}

// graph.g2o holds the optimised graph, as g2o's tools read it.
TEST(GraphSlamPipelineTest, WritesItsGraphAsG2o) {
  const LoopDrive run = drive(smallRoomSettings());
  const std::vector<PipelineFile> files = run.pipeline->files();
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].name, "graph.g2o");
  EXPECT_EQ(files[0].content, formatG2o(run.pipeline->graph()));
  EXPECT_NE(files[0].content.find("VERTEX_SE2 0 "), std::string::npos);
  EXPECT_NE(files[0].content.find("EDGE_SE2 0 1 "), std::string::npos);
}

// A threshold no match reaches: no closure, and the path is the front end's.
TEST(GraphSlamPipelineTest, ThresholdAboveEveryScoreClosesNothing) {
  GraphSlamSettings s = smallRoomSettings();
  s.loop_closure.threshold = 1.0;
  const LoopDrive run = drive(s);
  EXPECT_TRUE(run.pipeline->loopClosures().empty());
  const std::vector<PoseEstimate> t = run.pipeline->trajectory();
  for (int i = 0; i < kScans; ++i) {
    EXPECT_NEAR(t[i].pose.x, run.online[i].pose.x, 1e-12);
    EXPECT_NEAR(t[i].pose.yaw, run.online[i].pose.yaw, 1e-12);
  }
}

// Search radius 0: no submap is ever near enough.
TEST(GraphSlamPipelineTest, SearchRadiusLimitsTheCandidates) {
  GraphSlamSettings s = smallRoomSettings();
  s.loop_closure.search_radius = 1e-6;
  s.loop_closure.max_linear_window = s.loop_closure.linear_window;  // the radius cannot grow
  EXPECT_TRUE(drive(s).pipeline->loopClosures().empty());
}

// The same input gives the same bits (across processes, cli.determinism checks the files).
TEST(GraphSlamPipelineTest, SameInputGivesTheSameBits) {
  const LoopDrive a = drive(smallRoomSettings());
  const LoopDrive b = drive(smallRoomSettings());
  ASSERT_EQ(a.online.size(), b.online.size());
  for (size_t i = 0; i < a.online.size(); ++i) {
    ASSERT_EQ(a.online[i].pose.x, b.online[i].pose.x) << i;
    ASSERT_EQ(a.online[i].pose.yaw, b.online[i].pose.yaw) << i;
  }
  const std::vector<PoseEstimate> ta = a.pipeline->trajectory(), tb = b.pipeline->trajectory();
  for (size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].pose.x, tb[i].pose.x);
    EXPECT_EQ(ta[i].pose.yaw, tb[i].pose.yaw);
  }
  EXPECT_EQ(a.pipeline->files()[0].content, b.pipeline->files()[0].content);
}

}  // namespace
}  // namespace slamsim::core

// `slamsim dataset` through the library: a synthetic CARMEN log of the synthetic room, run by
// every pipeline. Needs slam_core only (built with SLAMSIM_WITH_SIM=OFF too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "harness/dataset/DatasetRun.h"
#include "harness/dataset/MatcherOption.h"
#include "slam_core/SyntheticRoom.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {
namespace {

namespace fs = std::filesystem;

// The robot's true pose along a 1 m circle in the room, one scan every 5 cm: facing along the
// circle (as any base drives), or with a fixed heading, strafing (as only a Mecanum base can).
core::Pose2 truePose(int i, bool strafing = false) {
  const double a = 0.05 * i;
  return {2.0 + std::cos(a), 2.0 + std::sin(a),
          strafing ? 0.3 : core::normalizeAngle(a + M_PI / 2)};
}

// Odometry in its own frame (it starts at (10, -5, 1), not at the robot's map pose) with a
// 2 % scale error: what the pipelines must not depend on.
core::Pose2 odometryPose(int i, bool strafing = false) {
  const core::Pose2 odom_origin{10.0, -5.0, 1.0};
  core::Pose2 step = truePose(0, strafing).between(truePose(i, strafing));
  step.x *= 1.02;
  step.y *= 1.02;
  return odom_origin.compose(step);
}

constexpr int kScans = 180;
constexpr double kLaserX = 0.1;  // laser mounted 10 cm ahead of the base

// Each scan's stamp: 0.1 s apart, to the microsecond as in the Freiburg logs, and one that goes
// 30 ms backwards as Intel's do.
double stampOf(int i) {
  const double jitter = 1e-6 * ((i * 7919) % 997);
  return 100.0 + 0.1 * i + jitter - (i == 61 ? 0.13 : 0.0);
}

// FLASER lines: 180 beams, 1 degree steps from -90 degrees, the laser pose then the odometry.
std::string syntheticLog(bool strafing = false) {
  std::string text = "# synthetic room\n";
  char buf[64];
  for (int i = 0; i < kScans; ++i) {
    const core::Pose2 laser_true = truePose(i, strafing).compose({kLaserX, 0.0, 0.0});
    const core::Pose2 odom = odometryPose(i, strafing);
    const core::Pose2 laser_odom = odom.compose({kLaserX, 0.0, 0.0});
    text += "FLASER 180";
    for (int b = 0; b < 180; ++b) {
      const double a = laser_true.yaw + (-90.0 + b) * M_PI / 180.0;
      std::snprintf(buf, sizeof buf, " %.4f", core::test::castRoom(laser_true.x, laser_true.y, a));
      text += buf;
    }
    std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", laser_odom.x, laser_odom.y, laser_odom.yaw);
    text += buf;
    std::snprintf(buf, sizeof buf, " %.6f %.6f %.6f", odom.x, odom.y, odom.yaw);
    text += buf;
    std::snprintf(buf, sizeof buf, " %.6f host %.6f\n", stampOf(i), stampOf(i));
    text += buf;
  }
  return text;
}

class DatasetRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::binaryDir()) / "test_out" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    log_ = (dir_ / "room.clf").string();
    std::ofstream(log_) << syntheticLog();
  }
  // Relations every 10 scans from the true path, stamps written with `decimals` decimals and
  // moved by `shift` seconds; returns the path.
  std::string writeRelations(const fs::path& path, int decimals, double shift = 0.0) const {
    std::ofstream rel(path);
    for (int i = 0; i + 10 < kScans; i += 10) {
      const core::Pose2 m = truePose(i).between(truePose(i + 10));
      rel << std::fixed << std::setprecision(decimals) << stampOf(i) + shift << " "
          << stampOf(i + 10) + shift << std::setprecision(9) << " " << m.x << " " << m.y
          << " 0 0 0 " << m.yaw << "\n";
    }
    return path.string();
  }
  DatasetOptions options(const std::string& pipeline) const {
    DatasetOptions o;
    o.log_path = log_;
    o.pipeline = pipeline;
    return o;
  }
  fs::path dir_;
  std::string log_;
};

// Every pipeline that needs no IMU runs on the log: one pose per scan with the log's stamps,
// in the frame of the first odometry pose, and the shape of the true path.
TEST_F(DatasetRunTest, EveryPipelineWithoutImuRunsOnTheLog) {
  for (const std::string& name : core::PipelineRegistry::instance().names()) {
    const core::MessageKinds& needs = core::PipelineRegistry::instance().find(name).inputs.required;
    if (needs.contains(core::MessageKind::kImu) || needs.contains(core::MessageKind::kLidar3d)) {
      continue;
    }
    const DatasetResult r = runDataset(options(name));
    ASSERT_EQ(r.scans, kScans) << name;
    ASSERT_EQ(r.estimate.size(), static_cast<size_t>(kScans));
    ASSERT_EQ(r.estimate_online.size(), static_cast<size_t>(kScans));
    const core::Pose2 first = core::toPose2(r.estimate.front());
    EXPECT_NEAR(first.distanceTo(odometryPose(0)), 0.0, 1e-9) << name;
    EXPECT_NEAR(r.estimate.back().time, stampOf(kScans - 1), 1e-9);
    EXPECT_NEAR(r.estimate[61].time, stampOf(61), 1e-9);  // the stamp as written
    // The path's shape (not its frame): relative motion from the first scan matches the truth
    // to 2 cm, though the odometry's scale is 2 % off. The particle filters match a scan only
    // every metre and place the scans between by that odometry, on GMapping's coarser
    // matcher: 3.5 cm.
    const double tolerance = name.rfind("gmapping", 0) == 0 ? 0.035 : 0.02;
    for (int i = 0; i < kScans; i += 20) {
      const core::Pose2 est = first.between(core::toPose2(r.estimate[i]));
      const core::Pose2 truth = truePose(0).between(truePose(i));
      EXPECT_LT(est.distanceTo(truth), tolerance) << name << " scan " << i;
    }
    EXPECT_GT(r.map.width(), 1);
  }
}

// ekf_le on a log says nothing of the robot: the odometry model is told from the log. The
// circle driven facing along it is a differential drive's; driven with a fixed heading, the
// base strafes and is a Mecanum base. Either way the path keeps its shape; a named model is
// used as named.
TEST_F(DatasetRunTest, EkfLeTellsTheDriveFromTheLog) {
  auto differentialCounter = [](const DatasetResult& r) {
    for (const core::PipelineCounter& c : r.counters) {
      if (c.name == "differential_odometry") return c.value;
    }
    ADD_FAILURE() << "no differential_odometry counter";
    return -1.0;
  };
  for (const bool strafing : {false, true}) {
    DatasetOptions o = options("ekf_le");
    o.log_path = (dir_ / (strafing ? "strafing.clf" : "circle.clf")).string();
    std::ofstream(o.log_path) << syntheticLog(strafing);
    const DatasetResult r = runDataset(o);
    EXPECT_EQ(r.settings["odometry_model"], "auto");
    EXPECT_EQ(differentialCounter(r), strafing ? 0.0 : 1.0);
    const core::Pose2 first = core::toPose2(r.estimate.front());
    for (int i = 0; i < kScans; i += 20) {
      const core::Pose2 est = first.between(core::toPose2(r.estimate[i]));
      const core::Pose2 truth = truePose(0, strafing).between(truePose(i, strafing));
      EXPECT_LT(est.distanceTo(truth), 0.02) << "strafing " << strafing << " scan " << i;
    }
  }
  DatasetOptions named = options("ekf_le");
  named.overrides = {"odometry_model=mecanum"};
  EXPECT_EQ(differentialCounter(runDataset(named)), 0.0);
}

TEST_F(DatasetRunTest, PipelineThatNeedsA3dLidarIsABadInput) {
  try {
    runDataset(options("lidar_odom_3d"));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 3D scans"), std::string::npos) << e.what();
  }
}

TEST_F(DatasetRunTest, PipelineThatNeedsAnImuIsABadInput) {
  try {
    runDataset(options("ekf_lei"));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs an IMU"), std::string::npos) << e.what();
  }
}

TEST_F(DatasetRunTest, UnknownPipelineListsTheKnownOnes) {
  try {
    runDataset(options("magic"));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("graph"), std::string::npos) << e.what();
  }
}

TEST_F(DatasetRunTest, SettingsOverridesReachThePipelineAndItsEcho) {
  DatasetOptions o = options("graph");
  o.overrides = {"loop_closure.threshold=0.7"};
  EXPECT_EQ(runDataset(o).settings["loop_closure"]["threshold"], 0.7);
  o.overrides = {"loop_closure.threshold=2"};
  EXPECT_THROW(runDataset(o), config::ConfigError);
  o.overrides = {"no_such_key=1"};
  EXPECT_THROW(runDataset(o), config::ConfigError);
}

// A relations file beside the log (same stem) is scored without being named.
TEST_F(DatasetRunTest, RelationsBesideTheLogAreScored) {
  writeRelations(dir_ / "room.relations", 6);
  const DatasetResult r = runDataset(options("lidar_odom"));
  EXPECT_EQ(r.relations_path, (dir_ / "room.relations").string());
  ASSERT_TRUE(r.relations.has_value());
  EXPECT_EQ(r.relation_match->in_file, 17u);
  EXPECT_EQ(r.relation_match->matched.size(), 17u);
  EXPECT_EQ(r.relation_match->unmatched, 0u);
  EXPECT_EQ(r.relations->used, 17u);
  EXPECT_LT(r.relations->trans_mean, 0.01);
  EXPECT_GT(r.odometry_relations->trans_mean, 0.005);  // the odometry's 2 % scale error
}

// A file written with five decimals names the same scans: the same score, every relation used.
TEST_F(DatasetRunTest, RelationsRoundedToFiveDecimalsScoreTheSame) {
  DatasetOptions o = options("lidar_odom");
  o.relations_path = writeRelations(dir_ / "full.relations", 6);
  const DatasetResult full = runDataset(o);
  o.relations_path = writeRelations(dir_ / "rounded.relations", 5);
  const DatasetResult rounded = runDataset(o);
  ASSERT_TRUE(full.relations && rounded.relations);
  EXPECT_EQ(rounded.relations->used, full.relations->used);
  EXPECT_EQ(rounded.relation_match->in_file, rounded.relations->used);
  EXPECT_GT(rounded.relation_match->max_offset, 0.0);
  EXPECT_LE(rounded.relation_match->max_offset, 5e-6 + 1e-9);
  EXPECT_NEAR(rounded.relations->trans_mean, full.relations->trans_mean, 1e-12);
  EXPECT_NEAR(rounded.relations->rot_mean, full.relations->rot_mean, 1e-12);
  // Exact matching (tolerance 0) finds none of the rounded stamps, and refuses the file.
  o.stamp_tolerance = 0.0;
  EXPECT_THROW(runDataset(o), core::IoError);
}

// Relations of another log match no scan: refused, with the counts and the file named.
TEST_F(DatasetRunTest, RelationsOfAnotherLogAreRefused) {
  DatasetOptions o = options("lidar_odom");
  o.relations_path = writeRelations(dir_ / "other.relations", 6, 1000.0);
  try {
    runDataset(o);
    FAIL() << "expected an IoError";
  } catch (const core::IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(o.relations_path + ": 0 of 17 relations name scans of " + log_),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("17 with a stamp no scan is within 0.001 s"), std::string::npos) << what;
    EXPECT_NE(what.find("--min-relations-used 0.9"), std::string::npos) << what;
  }
}

// Below the fraction the file is refused; a lower fraction scores the relations that match.
TEST_F(DatasetRunTest, TooFewMatchingRelationsAreRefusedUnlessAllowed) {
  const fs::path path = dir_ / "half.relations";
  writeRelations(path, 6);
  {
    std::ofstream more(path, std::ios::app);  // 17 more, 50 s after the log's end
    for (int i = 0; i < 17; ++i) more << 200.0 + i << " " << 201.0 + i << " 1 0 0 0 0 0\n";
  }
  DatasetOptions o = options("lidar_odom");
  o.relations_path = path.string();
  EXPECT_THROW(runDataset(o), core::IoError);
  o.min_relations_used = 0.5;
  const DatasetResult r = runDataset(o);
  EXPECT_EQ(r.relation_match->in_file, 34u);
  EXPECT_EQ(r.relation_match->unmatched, 17u);
  EXPECT_EQ(r.relations->used, 17u);
  EXPECT_EQ(r.metricsJson(o)["relations"]["missing"], 17);
}

TEST_F(DatasetRunTest, OptionsOutOfRangeAreBadInputs) {
  DatasetOptions o = options("lidar_odom");
  for (double tolerance : {-0.001, std::nan(""), HUGE_VAL}) {
    o.stamp_tolerance = tolerance;
    EXPECT_THROW(runDataset(o), config::ConfigError) << tolerance;
  }
  o = options("lidar_odom");
  for (double fraction : {-0.1, 1.5, std::nan("")}) {
    o.min_relations_used = fraction;
    EXPECT_THROW(runDataset(o), config::ConfigError) << fraction;
  }
}

// --matcher reaches each pipeline's own scan-matcher setting, and is refused by the others.
TEST_F(DatasetRunTest, MatcherOptionMapsOntoEachPipelinesSetting) {
  const core::PipelineRegistry& registry = core::PipelineRegistry::instance();
  EXPECT_EQ(matcherOverride(registry.find("lidar_odom"), "correlative"), "matcher=correlative");
  EXPECT_EQ(matcherOverride(registry.find("graph"), "correlative"),
            "front_end.matcher=correlative");
  EXPECT_EQ(pipelinesWithMatcher(), (std::vector<std::string>{"lidar_odom", "graph"}));
  for (const char* name : {"ekf_le", "gmapping", "gmapping_improved", "lidar_odom_3d"}) {
    try {
      matcherOverride(registry.find(name), "icp");
      FAIL() << name << ": expected a ConfigError";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("pipeline ") + name +
                                           " has no scan-matcher setting (pipelines with one: "
                                           "lidar_odom, graph)"),
                std::string::npos)
          << e.what();
    }
  }
  DatasetOptions o = options("lidar_odom");
  o.matcher = "correlative";
  o.overrides = {"matcher=icp"};  // --matcher comes last and wins
  EXPECT_EQ(runDataset(o).settings["matcher"], "correlative");
  o = options("ekf_le");
  o.matcher = "icp";
  EXPECT_THROW(runDataset(o), config::ConfigError);
  o = options("graph");
  o.matcher = "magic";
  EXPECT_THROW(runDataset(o), config::ConfigError);
}

// The progress callback sees the data seconds grow to the log's length; the results are the
// same with it and without.
TEST_F(DatasetRunTest, ProgressCountsTheLogsSecondsAndChangesNothing) {
  DatasetOptions o = options("lidar_odom");
  std::vector<double> done;
  o.progress = [&](double d, double total) {
    done.push_back(d);
    EXPECT_NEAR(total, stampOf(kScans - 1) - stampOf(0), 1e-9);
  };
  const DatasetResult with = runDataset(o);
  ASSERT_GE(done.size(), 17u);
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
  EXPECT_EQ(done.back(), with.data_duration);
  const DatasetResult without = runDataset(options("lidar_odom"));
  ASSERT_EQ(with.estimate.size(), without.estimate.size());
  for (size_t i = 0; i < with.estimate.size(); ++i) {
    EXPECT_EQ(with.estimate[i].position, without.estimate[i].position) << i;
  }
}

TEST_F(DatasetRunTest, WritesEveryOutputFile) {
  const DatasetOptions o = options("graph");
  const DatasetResult r = runDataset(o);
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  writeDatasetOutputs(out.string(), o, r);
  for (const char* f : {"estimate.tum", "estimate_online.tum", "map.pgm", "map.yaml", "map.png",
                        "metrics.json", "report.html", "graph.g2o"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
}

}  // namespace
}  // namespace slamsim::harness

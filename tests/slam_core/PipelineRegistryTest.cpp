#include <gtest/gtest.h>

#include "SyntheticRoom.h"
#include "slam_core/odometry/DifferentialDriveOdometryModel.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::core {
namespace {

std::shared_ptr<const PipelineSettings> readSettings(const PipelineEntry& entry,
                                                     const std::string& yaml,
                                                     const std::vector<std::string>& set = {}) {
  const config::ConfigNode node = config::ConfigNode::loadString(yaml, "slam.yaml", set);
  auto settings = entry.read(node);
  node.done();
  return settings;
}

TEST(PipelineRegistryTest, KnowsEveryPipelineByName) {
  const std::vector<std::string> names = PipelineRegistry::instance().names();
  for (const char* n : {"lidar_odom", "ekf_le", "ekf_lei", "graph", "gmapping", "gmapping_improved",
                        "lidar_odom_3d", "tsm"}) {
    EXPECT_TRUE(PipelineRegistry::instance().has(n)) << n;
    EXPECT_EQ(PipelineRegistry::instance().find(n).name, n);
  }
  EXPECT_EQ(names.size(), 8u);
}

TEST(PipelineRegistryTest, UnknownNameListsTheKnownOnes) {
  try {
    PipelineRegistry::instance().find("magic");
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("magic"), std::string::npos);
    for (const std::string& n : PipelineRegistry::instance().names()) {
      EXPECT_NE(message.find(n), std::string::npos) << message;
    }
  }
}

TEST(PipelineRegistryTest, InputsEachPipelineNeeds) {
  const auto& r = PipelineRegistry::instance();
  using K = MessageKind;
  EXPECT_TRUE(r.find("ekf_lei").inputs.required.contains(K::kImu));
  EXPECT_TRUE(r.find("ekf_lei").inputs.required.contains(K::kOdometry));
  EXPECT_TRUE(r.find("ekf_le").inputs.required.contains(K::kOdometry));
  EXPECT_FALSE(r.find("ekf_le").inputs.used().contains(K::kImu));
  EXPECT_FALSE(r.find("lidar_odom").inputs.required.contains(K::kOdometry));
  EXPECT_TRUE(r.find("lidar_odom").inputs.used().contains(K::kOdometry));
  EXPECT_FALSE(r.find("graph").inputs.required.contains(K::kOdometry));
  // Every pipeline takes one lidar: the 2D one, or lidar_odom_3d and tsm the 3D one.
  for (const std::string& n : r.names()) {
    const PipelineInputs& in = r.find(n).inputs;
    EXPECT_NE(in.required.contains(K::kLidar2d), in.required.contains(K::kLidar3d)) << n;
    EXPECT_EQ(in.in3d(), in.required.contains(K::kLidar3d)) << n;
    // What it needs, it uses.
    for (MessageKind k : in.required.list()) EXPECT_TRUE(in.used().contains(k)) << n;
  }
  EXPECT_TRUE(r.find("lidar_odom_3d").inputs.required.contains(K::kLidar3d));
  EXPECT_FALSE(r.find("lidar_odom_3d").inputs.required.contains(K::kOdometry));
  // tsm alone takes the total station, and needs it; no pipeline takes the camera yet.
  for (const std::string& n : r.names()) {
    EXPECT_EQ(r.find(n).inputs.used().contains(K::kTotalStation), n == "tsm") << n;
    EXPECT_FALSE(r.find(n).inputs.used().contains(K::kRgbd)) << n;
  }
  EXPECT_TRUE(r.find("tsm").inputs.required.contains(K::kTotalStation));
  EXPECT_TRUE(r.find("tsm").inputs.required.contains(K::kLidar3d));
  EXPECT_TRUE(r.find("tsm").inputs.optional.contains(K::kOdometry));
  EXPECT_TRUE(r.find("tsm").inputs.optional.contains(K::kImu));
}

// Every pipeline's settings: read -> echo -> read gives the same echo, with defaults and with
// a key changed.
TEST(PipelineRegistryTest, SettingsRoundTripThroughTheirEcho) {
  for (const std::string& n : PipelineRegistry::instance().names()) {
    const PipelineEntry& entry = PipelineRegistry::instance().find(n);
    const std::string echoed = entry.read(config::ConfigNode::loadString("{}", "d"))->echo().dump();
    EXPECT_EQ(readSettings(entry, echoed)->echo().dump(), echoed) << n;
  }
  const PipelineEntry& graph = PipelineRegistry::instance().find("graph");
  const auto changed =
      readSettings(graph, "{}", {"loop_closure.threshold=0.7", "loop_closure.search_radius=3.5"});
  const nlohmann::ordered_json j = changed->echo();
  EXPECT_EQ(j["loop_closure"]["threshold"], 0.7);
  EXPECT_EQ(j["loop_closure"]["search_radius"], 3.5);
  EXPECT_EQ(readSettings(graph, j.dump())->echo(), j);

  // tsm: the prism's mount, its noise, the loss and a front-end key, changed and read back.
  const PipelineEntry& tsm = PipelineRegistry::instance().find("tsm");
  const nlohmann::ordered_json t =
      readSettings(tsm, "{prism_in_base: [0.1, -0.2, 0.5], prism_loss: huber}",
                   {"prism.model_sigma=0.02", "front_end.voxel_size=0.4", "optimize_every=3",
                    "gravity.enabled=false"})
          ->echo();
  EXPECT_EQ(t["prism_in_base"], nlohmann::ordered_json::parse("[0.1, -0.2, 0.5]"));
  EXPECT_EQ(t["prism_loss"], "huber");
  EXPECT_EQ(t["prism"]["model_sigma"], 0.02);
  EXPECT_EQ(t["front_end"]["voxel_size"], 0.4);
  EXPECT_EQ(t["optimize_every"], 3);
  EXPECT_EQ(t["gravity"]["enabled"], false);
  EXPECT_EQ(readSettings(tsm, t.dump())->echo(), t);
  EXPECT_EQ(readSettings(tsm, "{}")->echo()["prism_in_base"],
            nlohmann::ordered_json::parse("[-0.08, 0.0, 0.32]"));
}

TEST(PipelineRegistryTest, BadSettingsAreConfigErrors) {
  const PipelineEntry& graph = PipelineRegistry::instance().find("graph");
  EXPECT_THROW(readSettings(graph, "{}", {"loop_closure.threshold=1.5"}), config::ConfigError);
  EXPECT_THROW(readSettings(graph, "{}", {"loop_closure.typo=1"}), config::ConfigError);
  const PipelineEntry& tsm = PipelineRegistry::instance().find("tsm");
  EXPECT_THROW(readSettings(tsm, "{prism_in_base: [0.1, 0.2]}"), config::ConfigError);
  EXPECT_THROW(readSettings(tsm, "{prism_loss: magic}"), config::ConfigError);
  EXPECT_THROW(readSettings(tsm, "{front_end: {range_min: 5, range_max: 4}}"), config::ConfigError);
  EXPECT_THROW(readSettings(PipelineRegistry::instance().find("lidar_odom"), "{matcher: magic}"),
               config::ConfigError);
  const PipelineEntry& gmapping = PipelineRegistry::instance().find("gmapping_improved");
  EXPECT_EQ(readSettings(gmapping, "{online_pose: weighted_mean}")->echo()["online_pose"],
            "weighted_mean");
  EXPECT_EQ(readSettings(gmapping, "{}")->echo()["online_pose"], "best_particle");
  try {
    readSettings(gmapping, "{online_pose: mean}");
    ADD_FAILURE() << "online_pose: mean was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("online_pose"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("weighted_mean"), std::string::npos) << e.what();
  }
}

// ekf_le's and ekf_lei's odometry model: `auto` unless set, echoed with the differential
// drive's noise, read back the same; a model it does not know, a negative alpha or an unknown
// noise key is an error that names the key.
TEST(PipelineRegistryTest, EkfOdometryModelSettings) {
  for (const char* name : {"ekf_le", "ekf_lei"}) {
    const PipelineEntry& entry = PipelineRegistry::instance().find(name);
    const nlohmann::ordered_json defaults = readSettings(entry, "{}")->echo();
    EXPECT_EQ(defaults["odometry_model"], "auto") << name;
    EXPECT_EQ(defaults["differential_noise"]["alpha1"], DifferentialDriveNoise{}.alpha1);
    const nlohmann::ordered_json set =
        readSettings(entry, "{odometry_model: differential}",
                     {"differential_noise.alpha3=0.2", "differential_noise.lateral=0.5"})
            ->echo();
    EXPECT_EQ(set["odometry_model"], "differential");
    EXPECT_EQ(set["differential_noise"]["alpha3"], 0.2);
    EXPECT_EQ(set["differential_noise"]["lateral"], 0.5);
    EXPECT_EQ(set["differential_noise"]["alpha4"], DifferentialDriveNoise{}.alpha4);
    EXPECT_EQ(readSettings(entry, set.dump())->echo(), set) << name;
    EXPECT_EQ(readSettings(entry, "{odometry_model: mecanum}")->echo()["odometry_model"],
              "mecanum");
    try {
      readSettings(entry, "{odometry_model: omni}");
      ADD_FAILURE() << name << ": odometry_model: omni was accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("odometry_model"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("differential"), std::string::npos) << e.what();
    }
    try {
      readSettings(entry, "{}", {"differential_noise.alpha2=-1"});
      ADD_FAILURE() << name << ": a negative alpha2 was accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("differential_noise.alpha2"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(readSettings(entry, "{differential_noise: {alpha5: 1}}"), config::ConfigError);
  }
}

// Each pipeline, built from its entry, maps the synthetic room from a resting robot: one pose
// per scan, at the origin it was given.
TEST(PipelineRegistryTest, EveryPipelineRunsFromItsEntry) {
  const Pose2 origin{1.0, 2.0, 0.3};
  for (const std::string& n : PipelineRegistry::instance().names()) {
    const PipelineEntry& entry = PipelineRegistry::instance().find(n);
    if (entry.inputs.in3d()) continue;  // lidar_odom_3d: LidarOdometry3dTest
    auto settings = entry.read(config::ConfigNode::loadString("{}", "d"));
    std::unique_ptr<SlamPipeline> p = entry.create(*settings, origin, 0);
    for (int i = 0; i < 5; ++i) {
      p->add(OdometryReading{0.1 * i, {0.0, 0.0, 0.0}, Twist2{}});
      ImuSample imu;
      imu.time = 0.1 * i;
      imu.accel.z() = 9.81;
      p->add(imu);
      LidarScan scan = test::roomScanAt(origin);
      scan.time = 0.1 * i;
      const PoseEstimate online = p->addScan(scan, {});
      EXPECT_NEAR(online.pose.x, origin.x, 1e-3) << n;
      EXPECT_NEAR(online.pose.yaw, origin.yaw, 1e-3) << n;
    }
    p->finish();
    const std::vector<PoseEstimate> t = p->trajectory();
    ASSERT_EQ(t.size(), 5u) << n;
    EXPECT_NEAR(t.back().pose.y, origin.y, 1e-3) << n;
    EXPECT_GT(p->map().width(), 1) << n;
  }
}

}  // namespace
}  // namespace slamsim::core

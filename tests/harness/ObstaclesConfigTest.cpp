// `obstacles:` of a scenario over a world's obstacles.yaml: reading with defaults, overriding a
// world obstacle key by key, leaving one or all out, the echo reading back to the same
// obstacles, and bad input named by file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "harness/scenario/ObstaclesConfig.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;

const sim::ResourceLocator kResources(test::sourceDir());

// A world's obstacles.yaml in a folder of this test's own, removed at the end.
class ObstaclesConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this file side by side.
    dir_ = std::filesystem::path(test::binaryDir()) / "obstacles_config_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
    world_file_ = (dir_ / "obstacles.yaml").string();
    std::ofstream(world_file_)
        << "obstacles:\n"
           "  doorway: {kind: person, waypoints: [[1, 0], [1, 3]], speed: 1.2}\n"
           "  trolley:\n"
           "    kind: cart\n"
           "    waypoints: [[0, 0], [4, 0], [4, 2]]\n"
           "    mode: loop\n"
           "    size: [1.2, 0.7, 1.1]\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  ObstaclesConfig read(const std::string& yaml, const std::vector<std::string>& overrides = {},
                       const std::string& world_file = "") const {
    const ConfigNode root = ConfigNode::loadString(yaml, "scenario.yaml", overrides);
    ObstaclesConfig c = readObstacles(root.child("obstacles"), world_file);
    root.done();
    return c;
  }
  ObstaclesConfig readOverWorld(const std::string& yaml,
                                const std::vector<std::string>& overrides = {}) const {
    return read(yaml, overrides, world_file_);
  }
  // The message a bad entry is rejected with.
  std::string errorOf(const std::string& yaml) const {
    try {
      readOverWorld(yaml);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  std::filesystem::path dir_;
  std::string world_file_;
};

TEST_F(ObstaclesConfigTest, AScenarioEntryTakesDefaultsForWhatItLeavesOut) {
  const ObstaclesConfig c =
      read("obstacles:\n  walker: {kind: person, waypoints: [[0, 0], [2, 0]]}\n");
  ASSERT_EQ(c.active.size(), 1u);
  const sim::MovingObstacle& o = c.active.front();
  EXPECT_EQ(o.name, "walker");
  EXPECT_EQ(o.kind, sim::ObstacleKind::kPerson);
  EXPECT_EQ(o.mode, sim::PathMode::kBackAndForth);
  EXPECT_DOUBLE_EQ(o.speed, 1.0);
  EXPECT_DOUBLE_EQ(o.start_time, 0.0);
  EXPECT_FALSE(c.world_declares);
  EXPECT_EQ(c.toJson().dump(),
            R"({"world":true,"walker":{"kind":"person","waypoints":[[0.0,0.0],[2.0,0.0]],)"
            R"("mode":"back_and_forth","speed":1.0,"start_time":0.0,"offset":0.0,"z":0.0}})");
  EXPECT_FALSE(read("{}\n").echoed());  // nothing declared: nothing echoed, as before
}

TEST_F(ObstaclesConfigTest, TheWorldsObstaclesComeUnlessTheScenarioLeavesThemOut) {
  const ObstaclesConfig c = readOverWorld("{}\n");
  EXPECT_TRUE(c.world_declares);
  ASSERT_EQ(c.active.size(), 2u);
  EXPECT_EQ(c.active[0].name, "doorway");
  EXPECT_DOUBLE_EQ(c.active[0].speed, 1.2);
  EXPECT_EQ(c.active[1].kind, sim::ObstacleKind::kCart);
  EXPECT_EQ(c.active[1].mode, sim::PathMode::kLoop);
  EXPECT_DOUBLE_EQ(c.active[1].size[2], 1.1);
  const ObstaclesConfig none = readOverWorld("obstacles: {world: false}\n");
  EXPECT_TRUE(none.active.empty());
  EXPECT_TRUE(none.echoed());  // so that its echo keeps them out when read back
  EXPECT_EQ(none.toJson().dump(), R"({"world":false})");
}

TEST_F(ObstaclesConfigTest, AScenarioChangesAWorldObstacleKeyByKeyOrTurnsItOff) {
  const ObstaclesConfig c = readOverWorld(
      "obstacles:\n"
      "  doorway: {start_time: 5}\n"
      "  trolley: {enabled: false}\n"
      "  visitor: {kind: person, waypoints: [[2, 2], [3, 3]]}\n",
      {"obstacles.doorway.speed=0.8"});
  ASSERT_EQ(c.active.size(), 2u);
  EXPECT_EQ(c.active[0].name, "doorway");
  EXPECT_DOUBLE_EQ(c.active[0].start_time, 5.0);
  EXPECT_DOUBLE_EQ(c.active[0].speed, 0.8);
  EXPECT_EQ(c.active[0].waypoints.size(), 2u);  // the world's
  EXPECT_EQ(c.active[1].name, "visitor");
  ASSERT_EQ(c.disabled.size(), 1u);
  EXPECT_EQ(c.disabled[0].name, "trolley");
}

TEST_F(ObstaclesConfigTest, TheEchoReadsBackToTheSameObstacles) {
  for (const char* yaml :
       {"obstacles:\n  doorway: {start_time: 5}\n  trolley: {enabled: false}\n"
        "  visitor: {kind: cart, waypoints: [[2, 2], [3, 3]], size: [1, 1, 1]}\n",
        "obstacles: {world: false, v: {kind: person, waypoints: [[0, 0], [1, 1]]}}\n", "{}\n"}) {
    const nlohmann::ordered_json echo = readOverWorld(yaml).toJson();
    const ObstaclesConfig again = readOverWorld("obstacles: " + echo.dump() + "\n");
    EXPECT_EQ(again.toJson().dump(), echo.dump()) << yaml;
  }
}

TEST_F(ObstaclesConfigTest, BadEntriesAreNamedByFileLineAndKey) {
  EXPECT_EQ(errorOf("obstacles:\n  w: {kind: robot, waypoints: [[0, 0], [1, 0]]}\n"),
            "scenario.yaml:2:7: obstacles.w.kind: unknown value 'robot' (expected one of: "
            "person, cart)");
  EXPECT_EQ(errorOf("obstacles:\n  w: {waypoints: [[0, 0], [1, 0]]}\n"),
            "scenario.yaml:2:6: obstacles.w.kind: missing required key");
  EXPECT_EQ(errorOf("obstacles:\n  w: {kind: person}\n"),
            "scenario.yaml:2:6: obstacles.w.waypoints: missing required key");
  EXPECT_NE(errorOf("obstacles:\n  w: {kind: person, waypoints: [[0, 0]]}\n")
                .find("obstacles.w.waypoints: a path needs at least two waypoints"),
            std::string::npos);
  EXPECT_NE(
      errorOf("obstacles:\n  w: {kind: person, waypoints: [[0, 0], [1, 0]], size: [1, 1, 1]}\n")
          .find("obstacles.w.size: only a cart has a size"),
      std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  w: {kind: person, waypoints: [[0, 0], [1, 0]], speed: 0}\n")
                .find("obstacles.w.speed: must be in (0, 5]"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  w: {kind: person, waypoints: [[0, 0], [1, 0]], walk: 1}\n")
                .find("scenario.yaml:2:50: obstacles.w.walk: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  \"a b\": {kind: person, waypoints: [[0, 0], [1, 0]]}\n")
                .find("may hold only letters"),
            std::string::npos);
  // A world obstacle turned into a loop whose last waypoint is its first.
  EXPECT_NE(errorOf("obstacles:\n  doorway: {waypoints: [[0, 0], [1, 0], [0, 0]], mode: loop}\n")
                .find("obstacles.doorway.waypoints: a loop returns to its first waypoint"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  trolley: {size: [1, 0, 1]}\n").find("obstacles.trolley.size"),
            std::string::npos);
}

TEST_F(ObstaclesConfigTest, ABrokenWorldFileIsNamedWithItsLine) {
  std::ofstream(world_file_)
      << "obstacles:\n  doorway: {kind: person, waypoints: [[1, 0], [1, 0]]}\n";
  EXPECT_EQ(
      errorOf("{}\n"),
      world_file_ + ":2:27: obstacles.doorway.waypoints: waypoints 0 and 1 are the same point");
  std::ofstream(world_file_) << "people:\n  a: {}\n";
  EXPECT_NE(errorOf("{}\n").find(world_file_ + ":1:1: obstacles: missing required section"),
            std::string::npos);
  // Left out, it is not read at all.
  EXPECT_NO_THROW(readOverWorld("obstacles: {world: false}\n"));
}

TEST_F(ObstaclesConfigTest, AScenarioEchoesItsObstaclesInRunJson) {
  const std::string path = test::sourceDir() + "/scenarios/living_room_loop.yaml";
  EXPECT_FALSE(loadScenario(path, {}, kResources).toJson().contains("obstacles"));
  const ScenarioConfig c = loadScenario(
      path, {"obstacles={cat: {kind: cart, waypoints: [[2, 2], [4, 2]], speed: 0.3}}"}, kResources);
  ASSERT_EQ(c.obstacles.active.size(), 1u);
  EXPECT_EQ(c.toJson()["obstacles"]["cat"]["speed"], 0.3);
  EXPECT_EQ(c.toJson()["obstacles"]["cat"]["size"].dump(), "[0.9,0.6,1.0]");
}

}  // namespace
}  // namespace slamsim::harness

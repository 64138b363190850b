#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "sim/MujocoModel.h"
#include "sim/RobotDescription.h"

namespace slamsim::sim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A copy of the shipped robot in a directory of its own, to edit between loads.
class RobotDescriptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("robot_description_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path shipped = fs::path(test::sourceDir()) / "robots" / "mecanum";
    fs::copy_file(shipped / "robot.yaml", dir_ / "robot.yaml");
    fs::copy_file(shipped / "robot.xml", dir_ / "robot.xml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string yaml() const { return (dir_ / "robot.yaml").string(); }
  fs::path dir_;
};

TEST_F(RobotDescriptionTest, LoadsTheShippedRobotWithItsFootprint) {
  const RobotDescription robot = RobotDescription::load(yaml());
  EXPECT_DOUBLE_EQ(robot.wheel_radius, 0.04);
  EXPECT_LT(robot.footprint.min_x, -0.1);
  EXPECT_GT(robot.footprint.max_x, 0.1);
}

// A second load of unchanged files gives the same description; a changed file is read again.
TEST_F(RobotDescriptionTest, ReloadSeesEveryChangeToEitherFile) {
  const RobotDescription first = RobotDescription::load(yaml());
  const RobotDescription again = RobotDescription::load(yaml());
  EXPECT_EQ(again.wheel_joints, first.wheel_joints);
  EXPECT_DOUBLE_EQ(again.footprint.max_y, first.footprint.max_y);

  std::string text = read(dir_ / "robot.yaml");
  text.replace(text.find("wheel_radius: 0.04"), 18, "wheel_radius: 0.05");
  write(dir_ / "robot.yaml", text);
  EXPECT_DOUBLE_EQ(RobotDescription::load(yaml()).wheel_radius, 0.05);

  write(dir_ / "robot.xml", "<mujoco><worldbody></mujoco>");
  EXPECT_THROW(RobotDescription::load(yaml()), SimError);
  // A failed load is not remembered: fixing the file makes it load again.
  fs::copy_file(fs::path(test::sourceDir()) / "robots" / "mecanum" / "robot.xml",
                dir_ / "robot.xml", fs::copy_options::overwrite_existing);
  EXPECT_DOUBLE_EQ(RobotDescription::load(yaml()).wheel_radius, 0.05);
}

}  // namespace
}  // namespace slamsim::sim

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/TumTrajectory.h"

namespace slamsim::core {
namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(TumTrajectoryTest, FormatIsTimeXyzThenQuaternionXyzw) {
  StampedPose3 p;
  p.time = 1.5;
  p.position = {1.0, 2.0, 0.04};
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(formatTum({p}),
            "1.500000 1.000000 2.000000 0.040000 0.000000000 0.000000000 0.707106781 "
            "0.707106781\n");
}

TEST(TumTrajectoryTest, WriteThenReadRoundTrips) {
  std::vector<StampedPose3> poses(3);
  for (int i = 0; i < 3; ++i) {
    poses[i].time = 0.1 * i;
    poses[i].position = {i * 0.5, -i * 0.25, 0.04};
  }
  const std::string path = tempPath("round_trip.tum");
  writeTum(path, poses);
  const auto back = readTum(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_NEAR(back[2].position.x(), 1.0, 1e-9);
  EXPECT_NEAR(back[2].time, 0.2, 1e-9);
}

TEST(TumTrajectoryTest, BadLineNamesFileAndLine) {
  const std::string path = tempPath("bad.tum");
  writeFileAtomically(path, "# comment\n0 1 2 3 0 0 0 1\n0 1 2\n");
  try {
    readTum(path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum:3"), std::string::npos) << e.what();
  }
}

TEST(TumTrajectoryTest, AtomicWriteLeavesNoTemporaryFile) {
  const std::string path = tempPath("atomic.txt");
  writeFileAtomically(path, "hello");
  EXPECT_EQ(readFile(path), "hello");
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("atomic.txt.tmp"), std::string::npos);
  }
}

TEST(TumTrajectoryTest, UnwritableDirectoryIsAnIoError) {
  EXPECT_THROW(writeFileAtomically("/nonexistent-dir/x.tum", "x"), IoError);
}

}  // namespace
}  // namespace slamsim::core

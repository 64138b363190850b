#include <gtest/gtest.h>

#include "slam_core/odometry/OdometryBuffer.h"

namespace slamsim::core {
namespace {

TEST(OdometryBufferTest, NewestReadingAtOrBeforeTheTime) {
  OdometryBuffer buffer;
  EXPECT_FALSE(buffer.atOrBefore(1.0).has_value());
  EXPECT_FALSE(buffer.latest().has_value());
  for (int i = 0; i <= 10; ++i) buffer.add({0.02 * i, {0.01 * i, 0.0, 0.0}, std::nullopt});
  EXPECT_DOUBLE_EQ(buffer.atOrBefore(0.05)->pose.x, 0.02);          // the reading of t = 0.04
  EXPECT_DOUBLE_EQ(buffer.atOrBefore(0.06)->pose.x, 0.03);          // exactly at a reading
  EXPECT_DOUBLE_EQ(buffer.atOrBefore(0.06 - 1e-10)->pose.x, 0.03);  // within 1 ns
  EXPECT_FALSE(buffer.atOrBefore(-0.01).has_value());
  EXPECT_DOUBLE_EQ(buffer.latest()->time, 0.2);
}

TEST(OdometryBufferTest, DropsReadingsOlderThanTheHorizon) {
  OdometryBuffer buffer(1.0);
  for (int i = 0; i <= 100; ++i) buffer.add({0.1 * i, {static_cast<double>(i), 0.0, 0.0}, {}});
  EXPECT_FALSE(buffer.atOrBefore(5.0).has_value());  // 5 s before the newest: gone
  EXPECT_DOUBLE_EQ(buffer.atOrBefore(9.5)->pose.x, 95.0);
}

}  // namespace
}  // namespace slamsim::core

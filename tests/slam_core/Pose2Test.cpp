#include <gtest/gtest.h>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {
namespace {

TEST(Pose2Test, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalizeAngle(3.0 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(normalizeAngle(-M_PI / 2 - 4 * M_PI), -M_PI / 2, 1e-12);
  EXPECT_NEAR(normalizeAngle(0.25), 0.25, 1e-15);
}

TEST(Pose2Test, ComposeWithInverseIsIdentity) {
  const Pose2 a{1.5, -2.0, 0.7};
  const Pose2 id = a.compose(a.inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
}

TEST(Pose2Test, ComposeRotatesTheSecondTranslation) {
  const Pose2 a{1.0, 0.0, M_PI / 2};
  const Pose2 b = a.compose({1.0, 0.0, 0.0});
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.y, 1.0, 1e-12);
  EXPECT_NEAR(b.yaw, M_PI / 2, 1e-12);
}

TEST(Pose2Test, BetweenRecoversRelativeMotion) {
  const Pose2 a{2.0, 1.0, -0.3};
  const Pose2 motion{0.4, -0.1, 0.2};
  const Pose2 rel = a.between(a.compose(motion));
  EXPECT_NEAR(rel.x, motion.x, 1e-12);
  EXPECT_NEAR(rel.y, motion.y, 1e-12);
  EXPECT_NEAR(rel.yaw, motion.yaw, 1e-12);
}

}  // namespace
}  // namespace slamsim::core

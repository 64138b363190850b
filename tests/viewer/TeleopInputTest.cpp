#include <gtest/gtest.h>

#include "viewer/TeleopInput.h"

namespace slamsim::viewer {
namespace {

TEST(TeleopInputTest, NothingPressedGivesNoTwist) {
  const TeleopInput teleop(0.4, 1.0);
  EXPECT_FALSE(teleop.twist({}, std::nullopt).has_value());
  EXPECT_FALSE(teleop.twist({}, GamepadAxes{0.1, -0.1, 0.05}).has_value());  // dead zone
}

TEST(TeleopInputTest, KeysGiveFullSpeedOnTheirAxes) {
  const TeleopInput teleop(0.4, 1.0);
  TeleopKeys keys;
  keys.forward = true;
  keys.right = true;
  keys.turn_left = true;
  const core::Twist2 t = *teleop.twist(keys, std::nullopt);
  EXPECT_EQ(t.vx, 0.4);
  EXPECT_EQ(t.vy, -0.4);  // strafing right is -y in the body frame
  EXPECT_EQ(t.wz, 1.0);
  keys = {};
  keys.forward = keys.backward = true;  // opposite keys cancel: no input
  EXPECT_FALSE(teleop.twist(keys, std::nullopt).has_value());
}

TEST(TeleopInputTest, SticksScaleBeyondTheDeadZoneAndAddToKeys) {
  const TeleopInput teleop(0.4, 1.0);
  // Pushing the left stick fully up (GLFW: -1) drives forward at full speed.
  EXPECT_DOUBLE_EQ(teleop.twist({}, GamepadAxes{0.0, -1.0, 0.0})->vx, 0.4);
  // Halfway between the dead zone's edge and full deflection: half speed.
  const double half = TeleopInput::kDeadZone + 0.5 * (1.0 - TeleopInput::kDeadZone);
  EXPECT_NEAR(teleop.twist({}, GamepadAxes{-half, 0.0, 0.0})->vy, 0.2, 1e-12);  // stick left
  EXPECT_NEAR(teleop.twist({}, GamepadAxes{0.0, 0.0, half})->wz, -0.5, 1e-12);  // turn right
  TeleopKeys forward;
  forward.forward = true;
  EXPECT_DOUBLE_EQ(teleop.twist(forward, GamepadAxes{0.0, -1.0, 0.0})->vx, 0.4);  // clamped
}

}  // namespace
}  // namespace slamsim::viewer

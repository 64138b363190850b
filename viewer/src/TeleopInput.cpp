#include "viewer/TeleopInput.h"

#include <algorithm>
#include <cmath>

namespace slamsim::viewer {

namespace {

// A stick axis beyond the dead zone, rescaled so that motion starts from zero at its edge.
double stick(double axis) {
  const double a = std::clamp(axis, -1.0, 1.0);
  if (std::abs(a) <= TeleopInput::kDeadZone) return 0.0;
  return std::copysign((std::abs(a) - TeleopInput::kDeadZone) / (1.0 - TeleopInput::kDeadZone), a);
}

double keyAxis(bool positive, bool negative) {
  return (positive ? 1.0 : 0.0) - (negative ? 1.0 : 0.0);
}

}  // namespace

std::optional<core::Twist2> TeleopInput::twist(const TeleopKeys& keys,
                                               const std::optional<GamepadAxes>& pad) const {
  double forward = keyAxis(keys.forward, keys.backward);
  double left = keyAxis(keys.left, keys.right);
  double turn = keyAxis(keys.turn_left, keys.turn_right);
  bool touched = forward != 0.0 || left != 0.0 || turn != 0.0;
  if (pad) {
    // Sticks add to the keys; pushing up drives forward, left strafes and turns left.
    const double pf = -stick(pad->left_y), pl = -stick(pad->left_x), pt = -stick(pad->right_x);
    touched = touched || pf != 0.0 || pl != 0.0 || pt != 0.0;
    forward = std::clamp(forward + pf, -1.0, 1.0);
    left = std::clamp(left + pl, -1.0, 1.0);
    turn = std::clamp(turn + pt, -1.0, 1.0);
  }
  if (!touched) return std::nullopt;
  return core::Twist2{forward * speed_, left * speed_, turn * yaw_rate_};
}

}  // namespace slamsim::viewer

#include "harness/scenario/DriveSection.h"

#include <cmath>
#include <string>

namespace slamsim::harness {

void DriveSection::validate(const config::ConfigNode& drive, double duration) const {
  using config::formatNumber;
  for (size_t i = 0; i < commands.size(); ++i) {
    const sim::TimedTwist& c = commands[i];
    const std::string item = "commands[" + std::to_string(i) + "]";
    if (c.time < 0.0 || c.time > duration) {
      drive.fail(item, "time " + formatNumber(c.time) + " s lies outside the run (0 to duration)");
    }
    if (i > 0 && !(c.time > commands[i - 1].time)) {
      drive.fail(item, "time " + formatNumber(c.time) + " s is not later than the command before");
    }
    if (std::abs(c.twist.vx) > kMaxDriveSpeed || std::abs(c.twist.vy) > kMaxDriveSpeed) {
      drive.fail(item, "speeds must lie within +-" + formatNumber(kMaxDriveSpeed) + " m/s");
    }
    if (std::abs(c.twist.wz) > kMaxDriveYawRate) {
      drive.fail(item, "yaw rate must lie within +-" + formatNumber(kMaxDriveYawRate) + " rad/s");
    }
  }
  if (after_route && drive.has("control_rate")) {
    drive.fail("control_rate", "with a route, route.control_rate sets the rate for both");
  }
}

}  // namespace slamsim::harness

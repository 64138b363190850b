#include "sim/TwistSchedule.h"

#include <stdexcept>
#include <string>

namespace slamsim::sim {

namespace {
// Half a microsecond: far below any control period, far above a time's text rounding.
constexpr double kTickTolerance = 5e-7;
}  // namespace

TwistSchedule::TwistSchedule(std::vector<TimedTwist> commands) : commands_(std::move(commands)) {
  for (size_t i = 1; i < commands_.size(); ++i) {
    if (!(commands_[i].time > commands_[i - 1].time)) {
      throw std::invalid_argument("drive command " + std::to_string(i) +
                                  " is not later than the one before it");
    }
  }
}

core::Twist2 TwistSchedule::at(double time) {
  while (next_ < commands_.size() && commands_[next_].time <= time + kTickTolerance) {
    current_ = commands_[next_].twist;
    ++next_;
  }
  return current_;
}

}  // namespace slamsim::sim

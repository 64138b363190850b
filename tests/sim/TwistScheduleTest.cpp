#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/TwistSchedule.h"

namespace slamsim::sim {
namespace {

TEST(TwistScheduleTest, StandsStillBeforeTheFirstCommandAndHoldsEachUntilTheNext) {
  TwistSchedule s({{1.0, {0.4, 0.0, 0.0}}, {2.0, {0.0, -0.3, 0.5}}});
  EXPECT_EQ(s.at(0.0).vx, 0.0);
  EXPECT_EQ(s.at(0.99).vx, 0.0);
  EXPECT_EQ(s.at(1.0).vx, 0.4);
  EXPECT_EQ(s.at(1.7).vx, 0.4);
  const core::Twist2 second = s.at(2.5);
  EXPECT_EQ(second.vx, 0.0);
  EXPECT_EQ(second.vy, -0.3);
  EXPECT_EQ(second.wz, 0.5);
  EXPECT_EQ(s.at(100.0).wz, 0.5);  // the last command holds to the end
}

// A tick time read back from text may fall a hair short of the tick it was logged at.
TEST(TwistScheduleTest, TakesACommandUpAtItsTickDespiteTextRounding) {
  const double tick = 0.002 * 617;  // 1.234 as the clock computes it
  TwistSchedule s(std::vector<TimedTwist>{{1.234, {0.2, 0.0, 0.0}}});
  EXPECT_EQ(s.at(tick).vx, 0.2);
  TwistSchedule later(std::vector<TimedTwist>{{tick + 1e-6, {0.2, 0.0, 0.0}}});
  EXPECT_EQ(later.at(tick).vx, 0.0);  // a microsecond late is the next tick's
}

TEST(TwistScheduleTest, ManyCommandsDueInOneTickLeaveTheLast) {
  TwistSchedule s({{0.1, {1.0, 0, 0}}, {0.2, {2.0, 0, 0}}, {0.3, {3.0, 0, 0}}});
  EXPECT_EQ(s.at(0.5).vx, 3.0);
}

TEST(TwistScheduleTest, TimesThatDoNotIncreaseAreRefused) {
  EXPECT_THROW(TwistSchedule({{1.0, {}}, {1.0, {}}}), std::invalid_argument);
  EXPECT_THROW(TwistSchedule({{2.0, {}}, {1.0, {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace slamsim::sim

#include <gtest/gtest.h>

#include "sim/LockstepScheduler.h"
#include "sim/MujocoModel.h"

namespace slamsim::sim {
namespace {

TEST(LockstepSchedulerTest, OrderIsControllerPhysicsThenObserversByTimeAndRegistration) {
  LockstepScheduler clock(0.01);
  std::vector<std::string> log;
  clock.addController("ctrl", 50.0,
                      [&](double t) { log.push_back("c@" + std::to_string(int(t * 100))); });
  clock.addObserver("slow", 25.0,
                    [&](double t) { log.push_back("s@" + std::to_string(int(t * 100 + 0.5))); });
  clock.addObserver("fast", 50.0,
                    [&](double t) { log.push_back("f@" + std::to_string(int(t * 100 + 0.5))); });
  int steps = 0;
  clock.run(4, [&] {
    ++steps;
    log.push_back("p");
  });
  EXPECT_EQ(steps, 4);
  const std::vector<std::string> expected = {"s@0", "f@0",  // initial state at t = 0
                                             "c@0", "p",   "p",   "f@2", "c@2",
                                             "p",   "p",   "s@4", "f@4"};
  EXPECT_EQ(log, expected);
}

TEST(LockstepSchedulerTest, FractionalPeriodsLandOnTheFirstStepAtOrAfterTheSampleTime) {
  LockstepScheduler clock(0.001);
  std::vector<double> times;
  clock.addObserver("lidar", 16.0, [&](double t) { times.push_back(t); });
  clock.run(clock.stepsFor(0.2), [] {});
  ASSERT_EQ(times.size(), 4u);  // 0, 62.5 ms -> 63 ms, 125 ms, 187.5 ms -> 188 ms
  EXPECT_NEAR(times[1], 0.063, 1e-12);
  EXPECT_NEAR(times[2], 0.125, 1e-12);
  EXPECT_NEAR(times[3], 0.188, 1e-12);
}

TEST(LockstepSchedulerTest, TimeIsStepCountTimesDtWithoutDrift) {
  LockstepScheduler clock(0.002);
  clock.run(clock.stepsFor(1000.0), [] {});
  EXPECT_EQ(clock.stepCount(), 500000);
  EXPECT_DOUBLE_EQ(clock.time(), 1000.0);
}

TEST(LockstepSchedulerTest, RejectsRatesAbovePhysicsRate) {
  LockstepScheduler clock(0.002);
  EXPECT_THROW(clock.addObserver("imu", 1000.0, [](double) {}), SimError);
  EXPECT_NO_THROW(clock.addObserver("imu", 500.0, [](double) {}));
  EXPECT_THROW(LockstepScheduler(0.0), SimError);
}

}  // namespace
}  // namespace slamsim::sim

// Physics throughput of the Mecanum robot, and the real-time factor of the lockstep loop with
// route following, in the living room. Run with --benchmark_repetitions=5 and read the medians;
// docs/PERFORMANCE.md records the figures.
#include <benchmark/benchmark.h>

#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/RouteFollower.h"
#include "sim/Scene.h"

namespace {

using namespace slamsim;

const std::string kRoot = SLAMSIM_BENCH_SOURCE_DIR;

sim::RobotDescription robotWith(const std::string& mjcf) {
  sim::RobotDescription robot = sim::RobotDescription::load(kRoot + "/robots/mecanum/robot.yaml");
  if (!mjcf.empty()) robot.mjcf_path = kRoot + "/" + mjcf;
  return robot;
}

// The physics settings before contact pruning and the sparse Jacobian, for same-run ratios.
sim::PhysicsSettings previousPhysics() {
  sim::PhysicsSettings physics;
  physics.prune_contact_pairs = false;
  physics.jacobian = "auto";
  return physics;
}

// Open-loop driving back and forth: pure physics cost per step.
void physicsSteps(benchmark::State& state, const std::string& world, const std::string& mjcf,
                  double dt, sim::PhysicsSettings physics = {}) {
  physics.dt = dt;
  sim::Scene scene =
      sim::Scene::create(kRoot + "/" + world, robotWith(mjcf), {1.0, 1.2, 0.0}, physics);
  sim::MecanumDrive drive(scene);
  std::int64_t steps = 0;
  for (auto _ : state) {
    // 1000 steps a direction, so the robot stays in the open centre of the room.
    drive.command({(steps / 1000) % 2 == 0 ? 0.3 : -0.3, 0.0, 0.0});
    scene.step();
    ++steps;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * dt, benchmark::Counter::kIsRate);
}

void BM_PhysicsLivingRoom(benchmark::State& state) {
  physicsSteps(state, "worlds/living_room/world.xml", "", 0.002);
}
void BM_PhysicsLivingRoomPreviousSettings(benchmark::State& state) {
  physicsSteps(state, "worlds/living_room/world.xml", "", 0.002, previousPhysics());
}
void BM_PhysicsFlatFloor(benchmark::State& state) {
  physicsSteps(state, "tests/data/worlds/flat/world.xml", "", 0.002);
}
// The reference model of DESIGN.md: 12 rollers per wheel at a 1 ms step.
void BM_PhysicsLivingRoomBaseline12Rollers1ms(benchmark::State& state) {
  physicsSteps(state, "worlds/living_room/world.xml", "bench/data/mecanum_12_rollers.xml", 0.001);
}

// The whole lockstep loop of `slamsim run` without output: route follower at 100 Hz, drive,
// physics, ground truth at 50 Hz, over the first 30 s of the default scenario's route.
void lockstepRouteFollowing(benchmark::State& state, const sim::PhysicsSettings& physics) {
  sim::RouteSpec route;
  route.waypoints = {{6.8, 1.2}, {6.8, 4.0}, {3.7, 4.0}, {3.7, 7.1}, {0.95, 7.1}};
  const core::Pose2 start{0.95, 1.2, 0.0};
  const double sim_seconds = 30.0;
  double simulated = 0.0;
  for (auto _ : state) {
    sim::Scene scene =
        sim::Scene::create(kRoot + "/worlds/living_room/world.xml", robotWith(""), start, physics);
    sim::MecanumDrive drive(scene);
    sim::RouteFollower follower(route, start);
    sim::LockstepScheduler clock(0.002);
    std::vector<core::StampedPose3> ground_truth;
    clock.addController("route", 100.0,
                        [&](double) { drive.command(follower.update(scene.basePose2(), 0.01)); });
    clock.addObserver("gt", 50.0, [&](double t) { ground_truth.push_back(scene.basePose(t)); });
    clock.run(clock.stepsFor(sim_seconds), [&] { scene.step(); });
    benchmark::DoNotOptimize(ground_truth.data());
    simulated += sim_seconds;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
void BM_LockstepRouteFollowing(benchmark::State& state) { lockstepRouteFollowing(state, {}); }
void BM_LockstepRouteFollowingPreviousSettings(benchmark::State& state) {
  lockstepRouteFollowing(state, previousPhysics());
}

}  // namespace

BENCHMARK(BM_PhysicsLivingRoom)->MinTime(2.0);
BENCHMARK(BM_PhysicsLivingRoomPreviousSettings)->MinTime(2.0);
BENCHMARK(BM_PhysicsFlatFloor)->MinTime(2.0);
BENCHMARK(BM_PhysicsLivingRoomBaseline12Rollers1ms)->MinTime(2.0);
BENCHMARK(BM_LockstepRouteFollowing)->Unit(benchmark::kSecond)->MinTime(2.0);
BENCHMARK(BM_LockstepRouteFollowingPreviousSettings)->Unit(benchmark::kSecond)->MinTime(2.0);
BENCHMARK_MAIN();

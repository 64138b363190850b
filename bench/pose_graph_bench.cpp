// Optimisation time of the graph pipeline's back end against graph size: synthetic keyframe
// chains of laps around a 20 m square with noisy odometry edges, a loop closure from every
// 5th keyframe to the previous lap, and 2 % false closures, optimised as the pipeline does.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "slam_core/graph/PoseGraph2d.h"

namespace {

using slamsim::core::Pose2;
using slamsim::core::PoseGraph2d;
using slamsim::core::PoseGraphEdge;

// A fixed, portable pseudo-random sequence (splitmix64), so every run builds the same graph.
struct Sequence {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  }
  double noise(double sigma) { return sigma * (2.0 * uniform() - 1.0) * 1.7320508; }
};

Pose2 lapPose(int i, int per_lap) {
  const double s = 80.0 * (i % per_lap) / per_lap;  // metres along a 20 m square
  const int side = static_cast<int>(s / 20.0);
  const double t = s - 20.0 * side;
  const Pose2 corners[4] = {{0, 0, 0}, {20, 0, M_PI / 2}, {20, 20, M_PI}, {0, 20, -M_PI / 2}};
  return corners[side].compose({t, 0.0, 0.0});
}

PoseGraph2d makeGraph(int vertices) {
  const int per_lap = 320;  // 25 cm keyframes
  Sequence rng{42};
  PoseGraph2d g;
  Eigen::Matrix3d odometry = Eigen::Matrix3d::Zero();
  odometry.diagonal() << 1 / (0.015 * 0.015), 1 / (0.015 * 0.015), 1 / (0.0045 * 0.0045);
  Eigen::Matrix3d closure = Eigen::Matrix3d::Zero();
  closure.diagonal() << 1 / (0.05 * 0.05), 1 / (0.05 * 0.05), 1 / (0.01 * 0.01);
  Pose2 drifted = lapPose(0, per_lap);
  g.addVertex(drifted);
  for (int i = 1; i < vertices; ++i) {
    Pose2 step = lapPose(i - 1, per_lap).between(lapPose(i, per_lap));
    step = {step.x + rng.noise(0.015), step.y + rng.noise(0.015), step.yaw + rng.noise(0.0045)};
    drifted = drifted.compose(step);
    g.addVertex(drifted);
    g.addEdge({i - 1, i, step, odometry, false});
    if (i >= per_lap && i % 5 == 0) {
      Pose2 m = lapPose(i - per_lap, per_lap).between(lapPose(i, per_lap));
      if (rng.uniform() < 0.02) m = {m.x + 3.0, m.y - 2.0, m.yaw + 0.5};  // a false closure
      g.addEdge({i - per_lap, i, m, closure, true});
    }
  }
  return g;
}

// Cold: from the dead-reckoned chain (the first optimisation after a long loop).
void BM_OptimizeCold(benchmark::State& state) {
  const PoseGraph2d graph = makeGraph(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    PoseGraph2d g = graph;
    benchmark::DoNotOptimize(g.optimize());
  }
  state.counters["edges"] = static_cast<double>(graph.edgeCount());
}

// Warm: again from its own optimum (a re-optimisation after a few new keyframes).
void BM_OptimizeWarm(benchmark::State& state) {
  PoseGraph2d graph = makeGraph(static_cast<int>(state.range(0)));
  graph.optimize();
  for (auto _ : state) {
    PoseGraph2d g = graph;
    benchmark::DoNotOptimize(g.optimize());
  }
}

// Warm without the graduated schedule: what the pipeline runs when every new closure agrees
// with the estimate (most optimisations).
void BM_OptimizeWarmSingleSolve(benchmark::State& state) {
  PoseGraph2d graph = makeGraph(static_cast<int>(state.range(0)));
  graph.optimize();
  slamsim::core::PoseGraphOptions options;
  options.graduated_loss = false;
  for (auto _ : state) {
    PoseGraph2d g = graph;
    benchmark::DoNotOptimize(g.optimize(options));
  }
}

BENCHMARK(BM_OptimizeCold)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeWarm)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeWarmSingleSolve)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

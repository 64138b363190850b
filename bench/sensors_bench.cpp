// Cost of each simulated sensor in the living room, and of rays against the number of geoms in
// a world for both ray casters (MuJoCo 2.2.2's mj_ray tests every geom; Embree's hierarchy
// tests the few a ray crosses). docs/PERFORMANCE.md records the figures.
#include <benchmark/benchmark.h>

#include <sstream>
#include <vector>

#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/RgbdCamera.h"
#include "sim/Scene.h"

namespace {

using namespace slamsim;

const std::string kRoot = SLAMSIM_BENCH_SOURCE_DIR;

sim::Scene livingRoom() {
  const sim::RobotDescription robot =
      sim::RobotDescription::load(kRoot + "/robots/mecanum/robot.yaml");
  return sim::Scene::create(kRoot + "/worlds/living_room/world.xml", robot, {3.0, 2.0, 0.3}, {});
}

void BM_Lidar2dScan(benchmark::State& state) {
  sim::Scene scene = livingRoom();
  sensors::Lidar2dConfig config;  // 360 beams, RPLIDAR-A1-like
  config.motion_distortion = false;
  config.range_sigma = 0.01;
  sensors::Lidar2dSensor lidar(config, scene, 1);
  std::int64_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(lidar.update(static_cast<double>(k++) / config.rate));
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(k) * config.beams, benchmark::Counter::kIsRate);
}

void lidar3dScan(benchmark::State& state, sensors::Lidar3dConfig::Pattern pattern) {
  sim::Scene scene = livingRoom();
  sensors::Lidar3dConfig config;
  config.pattern = pattern;
  sensors::Lidar3dSensor lidar(config, scene, 1);
  double t = 0.0;
  std::int64_t scans = 0;
  for (auto _ : state) {
    // One scan: the sensor is driven step by step as in the lockstep loop.
    std::optional<core::PointCloud> cloud;
    while (!cloud) cloud = lidar.update(t += 0.002);
    benchmark::DoNotOptimize(cloud->points.data());
    ++scans;
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(scans) * config.pointsPerScan(), benchmark::Counter::kIsRate);
}
void BM_Lidar3dScanSpinning16x1800(benchmark::State& state) {
  lidar3dScan(state, sensors::Lidar3dConfig::Pattern::kSpinning);
}
void BM_Lidar3dScanRosette24k(benchmark::State& state) {
  lidar3dScan(state, sensors::Lidar3dConfig::Pattern::kRosette);
}

void BM_RgbdFrame640x480(benchmark::State& state) {
  sim::Scene scene = livingRoom();
  sensors::RgbdConfig config;
  config.depth_sigma_b = 1.425e-3;
  config.edge_threshold = 0.05;
  config.grazing_angle_deg = 80.0;
  sensors::RgbdCamera camera(config, scene, 1);
  for (auto _ : state) benchmark::DoNotOptimize(camera.capture(0.0).depth.data());
}

void BM_ImuSample(benchmark::State& state) {
  sim::Scene scene = livingRoom();
  sensors::ImuConfig config;
  config.accel.noise_density = 2e-3;
  config.gyro.noise_density = 1.7e-4;
  config.gyro.random_walk = 2e-5;
  sensors::ImuSensor imu(config, scene, 1);
  double t = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(imu.sample(t += 0.005));
}

// A room of `n` boxes on a grid, rays cast horizontally in all directions from its centre.
sim::MujocoModel boxGrid(int n) {
  std::ostringstream xml;
  xml << "<mujoco><worldbody><geom type=\"plane\" size=\"50 50 .1\"/>";
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    const double x = (i % side - side / 2.0) * 1.0 + 0.5, y = (i / side - side / 2.0) * 1.0 + 0.5;
    if (std::abs(x) < 0.6 && std::abs(y) < 0.6) continue;
    xml << "<geom type=\"box\" pos=\"" << x << " " << y << " 0.5\" size=\"0.2 0.2 0.5\"/>";
  }
  xml << "</worldbody></mujoco>";
  return sim::MujocoModel::fromXmlString(xml.str());
}

sensors::RayCasterBackend backendArg(const benchmark::State& state) {
  return state.range(1) == 0 ? sensors::RayCasterBackend::kMujoco
                             : sensors::RayCasterBackend::kEmbree;
}

// One ray per call. Args: geom count, backend (0 mj_ray, 1 Embree).
void BM_RayVsGeomCount(benchmark::State& state) {
  const sim::MujocoModel world = boxGrid(static_cast<int>(state.range(0)));
  const sensors::RayCaster rays(world.model(), world.data(), 1, backendArg(state));
  const Eigen::Vector3d origin(0.0, 0.0, 0.3);
  std::int64_t k = 0;
  for (auto _ : state) {
    const double a = 0.001 * static_cast<double>(k++);
    benchmark::DoNotOptimize(rays.cast(origin, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)));
  }
  state.counters["geoms"] = world.model()->ngeom;
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}

// One spinning lidar's firing sweep (16 x 1800 rays) per call, as the sensors cast them: one
// stream (Embree) or one mj_ray per ray. Args: geom count, backend.
void BM_RayStreamVsGeomCount(benchmark::State& state) {
  const sim::MujocoModel world = boxGrid(static_cast<int>(state.range(0)));
  const sensors::RayCaster rays(world.model(), world.data(), 1, backendArg(state));
  const Eigen::Vector3d origin(0.0, 0.0, 0.3);
  std::vector<Eigen::Vector3d> directions;
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
    for (int i = 0; i < 1800; ++i) {
      const double az = 2.0 * M_PI * i / 1800.0;
      directions.push_back(
          {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)});
    }
  }
  std::vector<double> out;
  std::int64_t cast = 0;
  for (auto _ : state) {
    rays.castAll(origin, directions, out);
    benchmark::DoNotOptimize(out.data());
    cast += static_cast<std::int64_t>(directions.size());
  }
  state.counters["geoms"] = world.model()->ngeom;
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(cast), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Lidar2dScan)->MinTime(1.0);
BENCHMARK(BM_Lidar3dScanSpinning16x1800)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Lidar3dScanRosette24k)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RgbdFrame640x480)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ImuSample)->MinTime(1.0);
BENCHMARK(BM_RayVsGeomCount)->ArgsProduct({{10, 100, 1000, 5000}, {0, 1}})->MinTime(0.5);
BENCHMARK(BM_RayStreamVsGeomCount)
    ->ArgsProduct({{10, 100, 1000, 5000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK_MAIN();

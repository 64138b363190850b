#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "SensorTestSupport.h"
#include "sensors_sim/ImuSensor.h"
#include "sim/MecanumDrive.h"

namespace slamsim::sensors {
namespace {

// Overlapping Allan deviation of a rate signal sampled every tau0, at cluster size m.
double allanDeviation(const std::vector<double>& rate, double tau0, size_t m) {
  std::vector<double> theta(rate.size() + 1, 0.0);  // integrated signal
  for (size_t i = 0; i < rate.size(); ++i) theta[i + 1] = theta[i] + rate[i] * tau0;
  const double tau = m * tau0;
  double sum = 0.0;
  size_t count = 0;
  for (size_t k = 0; k + 2 * m < theta.size(); ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
    ++count;
  }
  return std::sqrt(sum / (2.0 * tau * tau * count));
}

TEST(ImuSensorTest, AtRestReadsGravityUpAndNoRotation) {
  sim::Scene scene = test::makeScene("wall");
  ImuConfig config;
  config.accel.noise_density = 2e-3;
  config.gyro.noise_density = 1.7e-4;
  ImuSensor imu(config, scene, 4);
  std::vector<double> az, gz, ax;
  for (int i = 0; i < 2000; ++i) {
    const core::ImuSample s = imu.sample(i / config.rate);
    ax.push_back(s.accel.x());
    az.push_back(s.accel.z());
    gz.push_back(s.gyro.z());
  }
  const double accel_sigma = 2e-3 * std::sqrt(config.rate);
  EXPECT_NEAR(test::mean(az), 9.81, 4.0 * accel_sigma / std::sqrt(2000.0) + 0.005);
  EXPECT_NEAR(test::mean(ax), 0.0, 0.01);
  EXPECT_NEAR(test::mean(gz), 0.0, 1e-3);
  const core::ImuSample truth = imu.truth(0.0);
  EXPECT_NEAR(truth.accel.z(), 9.81, 0.005);
  EXPECT_NEAR(truth.gyro.norm(), 0.0, 1e-6);
}

TEST(ImuSensorTest, AllanDeviationRecoversNoiseDensityAndRandomWalk) {
  sim::Scene scene = test::makeScene("wall");
  const double rate = 100.0;
  const double density = 1.7e-4;  // rad/s/sqrt(Hz)
  const double walk = 2.0e-5;     // rad/s^2/sqrt(Hz)
  // White noise alone: sigma_A(tau) = N / sqrt(tau). 10^4 s of data at rest (the state is
  // not stepped, so the truth is the constant resting rate).
  {
    ImuConfig config;
    config.rate = rate;
    config.gyro.noise_density = density;
    ImuSensor imu(config, scene, 11);
    const double bias = imu.truth(0.0).gyro.x();
    std::vector<double> gx(1000000);
    for (size_t i = 0; i < gx.size(); ++i) gx[i] = imu.sample(i / rate).gyro.x() - bias;
    const double at_1s = allanDeviation(gx, 1.0 / rate, 100);  // tau = 1 s
    std::printf("gyro Allan deviation at 1 s: %.4e (noise density %.4e)\n", at_1s, density);
    EXPECT_NEAR(at_1s, density, 0.05 * density);
  }
  // The accelerometer follows the same model (its truth at rest is +g on z).
  {
    ImuConfig config;
    config.rate = rate;
    config.accel.noise_density = 2.0e-3;
    ImuSensor imu(config, scene, 13);
    const double truth = imu.truth(0.0).accel.y();
    std::vector<double> ay(1000000);
    for (size_t i = 0; i < ay.size(); ++i) ay[i] = imu.sample(i / rate).accel.y() - truth;
    const double at_1s = allanDeviation(ay, 1.0 / rate, 100);
    std::printf("accel Allan deviation at 1 s: %.4e (noise density 2.0e-3)\n", at_1s);
    EXPECT_NEAR(at_1s, 2.0e-3, 0.05 * 2.0e-3);
  }
  {
    ImuConfig config;
    config.rate = rate;
    config.accel.random_walk = 3.0e-3;
    ImuSensor imu(config, scene, 14);
    std::vector<double> ay(1000000);
    for (size_t i = 0; i < ay.size(); ++i) ay[i] = imu.sample(i / rate).accel.y();
    const double expected = 3.0e-3 * std::sqrt(10.0 / 3.0);
    const double at_10s = allanDeviation(ay, 1.0 / rate, 1000);
    std::printf("accel Allan deviation at 10 s: %.4e (K sqrt(tau/3) = %.4e)\n", at_10s, expected);
    EXPECT_NEAR(at_10s, expected, 0.05 * expected);
  }
  // Random walk alone: sigma_A(tau) = K sqrt(tau / 3).
  {
    ImuConfig config;
    config.rate = rate;
    config.gyro.random_walk = walk;
    ImuSensor imu(config, scene, 12);
    std::vector<double> gx(1000000);
    for (size_t i = 0; i < gx.size(); ++i) gx[i] = imu.sample(i / rate).gyro.x();
    const double tau = 10.0;
    std::printf("gyro Allan deviation at 10 s: %.4e (K sqrt(tau/3) = %.4e)\n",
                allanDeviation(gx, 1.0 / rate, 1000), walk * std::sqrt(tau / 3.0));
    EXPECT_NEAR(allanDeviation(gx, 1.0 / rate, 1000), walk * std::sqrt(tau / 3.0),
                0.05 * walk * std::sqrt(tau / 3.0));
  }
}

// Driving and turning on the rollers (which vibrate the base at the physics rate), noise off:
// each sample is the interval's mean, so integrating the gyro reproduces the true heading
// change and integrating the accelerometer (rotated to the world, gravity added back) the true
// velocity change. Instantaneous samples of the same run miss the heading by far more.
TEST(ImuSensorTest, IntegratedSamplesReproduceTheMotion) {
  sim::Scene scene = test::makeScene("flat");
  sim::MecanumDrive drive(scene);
  ImuSensor imu({}, scene, 1);
  const int site = scene.mountSite("imu");
  const double dt = scene.model()->opt.timestep;
  auto siteVelocity = [&] {
    mjtNum v[6];
    mj_objectVelocity(scene.model(), scene.data(), mjOBJ_SITE, site, v, 0);
    return Eigen::Vector3d(v[3], v[4], v[5]);
  };
  auto siteOrientation = [&] {
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = scene.data()->site_xmat[9 * site + 3 * r + c];
    }
    return Eigen::Quaterniond(R);
  };
  const mjtNum* g = scene.model()->opt.gravity;
  const Eigen::Vector3d gravity(g[0], g[1], g[2]);
  double t = 0.0;
  imu.sample(t);
  double heading = 0.0, heading_instantaneous = 0.0;  // integrated gyro z
  double yaw_truth = 0.0, previous_yaw = scene.basePose2().yaw;
  Eigen::Vector3d velocity_change = Eigen::Vector3d::Zero();
  const Eigen::Vector3d v0 = siteVelocity();
  Eigen::Quaterniond previous_orientation = siteOrientation();
  for (int i = 0; i < 400; ++i) {  // 2 s of 200 Hz samples, 2 or 3 physics steps apart
    drive.command({0.3, 0.1, i < 200 ? 0.8 : -0.5});
    const int steps = i % 2 == 0 ? 2 : 3;
    for (int k = 0; k < steps; ++k) {
      scene.step();
      const double yaw = scene.basePose2().yaw;
      yaw_truth += core::normalizeAngle(yaw - previous_yaw);
      previous_yaw = yaw;
    }
    const double interval = steps * dt;
    t += interval;
    const core::ImuSample s = imu.sample(t);
    heading += s.gyro.z() * interval;
    heading_instantaneous += imu.truth(t).gyro.z() * interval;
    const Eigen::Quaterniond orientation = siteOrientation();
    const Eigen::Quaterniond mid = previous_orientation.slerp(0.5, orientation);
    velocity_change += interval * (mid * s.accel + gravity);
    previous_orientation = orientation;
  }
  std::printf("heading change %.6f rad: interval-mean gyro %.6f, instantaneous %.6f\n", yaw_truth,
              heading, heading_instantaneous);
  EXPECT_GT(std::abs(yaw_truth), 0.2);
  EXPECT_NEAR(heading, yaw_truth, 1e-4);
  EXPECT_GT(std::abs(heading_instantaneous - yaw_truth), 5.0 * std::abs(heading - yaw_truth));
  const Eigen::Vector3d v_change = siteVelocity() - v0;
  std::printf("velocity change (%.5f, %.5f) m/s, integrated accelerometer (%.5f, %.5f)\n",
              v_change.x(), v_change.y(), velocity_change.x(), velocity_change.y());
  EXPECT_GT(v_change.norm(), 0.1);
  EXPECT_NEAR((velocity_change - v_change).norm(), 0.0, 1e-3);
}

TEST(ImuSensorTest, TurnOnBiasScaleQuantizationSaturation) {
  sim::Scene scene = test::makeScene("wall");
  ImuConfig config;
  config.accel.quantization = 0.01;
  config.accel.saturation = 5.0;
  ImuSensor imu(config, scene, 1);
  const core::ImuSample s = imu.sample(0.0);
  EXPECT_DOUBLE_EQ(s.accel.z(), 5.0);  // 9.81 saturates at 5 m/s^2
  EXPECT_NEAR(std::fmod(std::abs(s.accel.x()) + 1e-12, 0.01), 0.0, 1e-9);
  ImuConfig biased;
  biased.gyro.turn_on_bias_sigma = 0.01;
  ImuSensor a(biased, scene, 1), b(biased, scene, 2);
  EXPECT_NE(a.sample(0.0).gyro.x(), b.sample(0.0).gyro.x());
}

}  // namespace
}  // namespace slamsim::sensors

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SensorTestSupport.h"
#include "sensors_sim/ImuSensor.h"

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

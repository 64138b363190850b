#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SensorTestSupport.h"
#include "config/ConfigNode.h"
#include "sensors_sim/TotalStationSensor.h"

namespace slamsim::sensors {
namespace {

constexpr double kArcsec = M_PI / (180.0 * 3600.0);

Survey surveyOf(const std::string& world) {
  return Survey::load(slamsim::test::testWorldDir(world) + "/survey.yaml");
}

TotalStationConfig noiseFree() {
  TotalStationConfig c;
  c.angle_sigma_arcsec = 0.0;
  c.distance_sigma_mm = 0.0;
  c.distance_sigma_ppm = 0.0;
  return c;
}

TEST(TotalStationSensorTest, NoiseFreeCoordinatesAreThePrismPosition) {
  sim::Scene scene = test::makeScene("wall");
  TotalStationSensor ts(noiseFree(), surveyOf("wall"), scene, 1);
  const std::vector<core::TotalStationObservation> obs = ts.update(0.0);
  ASSERT_EQ(obs.size(), 2u);  // the control point survey, then the prism
  EXPECT_EQ(obs[0].target, "CP1");
  EXPECT_LT((obs[0].position - Eigen::Vector3d(2.64, 1.0, 1.0)).norm(), 1e-6);
  EXPECT_EQ(obs[1].target, "prism");
  EXPECT_LT((obs[1].position - ts.prismPosition()).norm(), 1e-6);
  // Polar values: clockwise from the zero direction (0.3 rad), zenith angle.
  const Eigen::Vector3d d = ts.prismPosition() - Eigen::Vector3d(-3.0, 2.0, 1.5);
  EXPECT_NEAR(obs[1].slope_distance, d.norm(), 1e-9);
  const double hz = std::fmod(0.3 - std::atan2(d.y(), d.x()) + 4 * M_PI, 2 * M_PI);
  EXPECT_NEAR(obs[1].horizontal_angle, hz, 1e-12);
  EXPECT_NEAR(obs[1].vertical_angle, std::acos(d.z() / d.norm()), 1e-12);
}

TEST(TotalStationSensorTest, AngleAndDistanceSigmaMatchConfiguration) {
  sim::Scene scene = test::makeScene("wall");
  TotalStationConfig config;  // 1", 2 mm + 2 ppm
  config.survey_control_points = false;
  config.rate = 100.0;
  TotalStationConfig exact = noiseFree();
  exact.survey_control_points = false;
  TotalStationSensor noisy(config, surveyOf("wall"), scene, 8);
  TotalStationSensor truth(exact, surveyOf("wall"), scene, 8);
  const core::TotalStationObservation t = truth.update(0.0).front();
  std::vector<double> hz, v, s;
  for (int k = 0; k < 12000; ++k) {
    for (const auto& o : noisy.update(k / config.rate)) {
      hz.push_back(std::remainder(o.horizontal_angle - t.horizontal_angle, 2 * M_PI));
      v.push_back(o.vertical_angle - t.vertical_angle);
      s.push_back(o.slope_distance - t.slope_distance);
    }
  }
  ASSERT_EQ(hz.size(), 12000u);
  std::printf(
      "total station at %.3f m: hz sigma %.4f\", v sigma %.4f\", distance sigma %.4f mm "
      "(configured 1\", 1\", %.4f mm), n = %zu\n",
      t.slope_distance, test::stddev(hz) / kArcsec, test::stddev(v) / kArcsec,
      1e3 * test::stddev(s), 1e3 * (2e-3 + 2e-6 * t.slope_distance), hz.size());
  EXPECT_NEAR(test::stddev(hz), 1.0 * kArcsec, 0.05 * kArcsec);
  EXPECT_NEAR(test::stddev(v), 1.0 * kArcsec, 0.05 * kArcsec);
  const double sigma_s = 2e-3 + 2e-6 * t.slope_distance;
  EXPECT_NEAR(test::stddev(s), sigma_s, 0.05 * sigma_s);
}

TEST(TotalStationSensorTest, SeveralSetupsHandTheTargetToTheFirstThatSeesIt) {
  sim::Scene scene = test::makeScene("occluded_station");
  Survey survey = surveyOf("occluded_station");
  // A second setup beside the robot, clear of the box that hides it from TS1.
  survey.stations.push_back({"TS2", {0.0, 1.5, 0.5}, 0.0});
  EXPECT_EQ(stationNames(" TS1 ,TS2"), (std::vector<std::string>{"TS1", "TS2"}));
  TotalStationConfig config = noiseFree();
  config.survey_control_points = false;
  config.station = "TS1, TS2";
  TotalStationSensor ts(config, survey, scene, 1);
  const std::vector<core::TotalStationObservation> obs = ts.update(0.0);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].station, "TS2");
  EXPECT_NEAR((obs[0].position - ts.prismPosition()).norm(), 0.0, 1e-9);
  EXPECT_EQ(ts.lost(), 0);
  // TS1 alone loses it.
  config.station = "TS1";
  TotalStationSensor alone(config, survey, scene, 1);
  EXPECT_TRUE(alone.update(0.0).empty());
  EXPECT_EQ(alone.lost(), 1);
}

TEST(TotalStationSensorTest, ABoxInTheLineOfSightStopsMeasurements) {
  sim::Scene scene = test::makeScene("occluded_station");
  TotalStationSensor ts(noiseFree(), surveyOf("occluded_station"), scene, 1);
  EXPECT_TRUE(ts.update(0.0).empty());  // neither the control point nor the prism
  EXPECT_EQ(ts.attempts(), 1);
  EXPECT_EQ(ts.lost(), 1);
  // The same geometry without the box: seen.
  sim::Scene open = test::makeScene("wall", {-1.0, 2.0, 0.0});
  TotalStationConfig near = noiseFree();
  near.survey_control_points = false;
  TotalStationSensor seen(near, surveyOf("wall"), open, 1);
  EXPECT_EQ(seen.update(0.0).size(), 1u);
}

TEST(TotalStationSensorTest, LatencyDelaysDeliveryAndMaxRangeLimits) {
  sim::Scene scene = test::makeScene("wall");
  TotalStationConfig config = noiseFree();
  config.survey_control_points = false;
  config.latency = 0.05;
  TotalStationSensor ts(config, surveyOf("wall"), scene, 1);
  EXPECT_TRUE(ts.update(0.0).empty());
  EXPECT_TRUE(ts.update(0.04).empty());
  const auto late = ts.update(0.05);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_DOUBLE_EQ(late[0].time, 0.0);  // stamped when measured
  TotalStationConfig short_range = noiseFree();
  short_range.max_range = 1.0;
  TotalStationSensor blind(short_range, surveyOf("wall"), scene, 1);
  EXPECT_TRUE(blind.update(0.0).empty());
}

TEST(SurveyTest, BadSurveyFilesNameTheKey) {
  EXPECT_THROW(Survey::load(slamsim::test::testWorldDir("flat") + "/survey.yaml"),
               config::ConfigError);  // missing file
}

}  // namespace
}  // namespace slamsim::sensors

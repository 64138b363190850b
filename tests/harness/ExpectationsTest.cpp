#include <gtest/gtest.h>

#include <cmath>

#include "config/ConfigNode.h"
#include "harness/results/Expectations.h"

namespace slamsim::harness {
namespace {

ExpectConfig readYaml(const std::string& yaml) {
  return ExpectConfig::read(config::ConfigNode::loadString(yaml, "expect.yaml"));
}

std::string errorOf(const std::string& yaml) {
  try {
    readYaml(yaml);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpectationsTest, EveryRowReadsBackFromItsEcho) {
  std::string yaml = "{";
  for (const ExpectationRow& row : expectationTable()) {
    yaml +=
        std::string(yaml.size() > 1 ? ", " : "") + row.key + ": " + (row.boolean ? "false" : "0.5");
  }
  yaml += "}";
  const ExpectConfig all = readYaml(yaml);
  const nlohmann::ordered_json echo = all.toJson();
  EXPECT_EQ(echo.size(), expectationTable().size());
  EXPECT_EQ(readYaml(echo.dump()).toJson(), echo);
  EXPECT_EQ(echo["route_complete"], false);
  EXPECT_EQ(*all.threshold("route_complete"), 0.0);
  EXPECT_EQ(*all.threshold("map_iou_min"), 0.5);
  // Echoed in table order, whatever the file's order.
  EXPECT_EQ(readYaml("{map_iou_min: 0.8, route_complete: true}").toJson().dump(),
            R"({"route_complete":true,"map_iou_min":0.8})");
}

TEST(ExpectationsTest, BadKeysAndThresholdsNameTheKey) {
  EXPECT_NE(errorOf("{ate_rmse_maxx: 0.1}").find("ate_rmse_maxx"), std::string::npos);
  EXPECT_NE(errorOf("{map_iou_min: 1.5}").find("map_iou_min"), std::string::npos);
  EXPECT_NE(errorOf("{ate_rmse_max: 0}").find("ate_rmse_max"), std::string::npos);
  EXPECT_NE(errorOf("{route_complete: 3}").find("route_complete"), std::string::npos);
  EXPECT_EQ(errorOf("{}"), "");
}

TEST(ExpectationsTest, EachComparesItsFigureAsItsRowSays) {
  RunResult run;
  run.route_end_error = 0.04;
  run.route_completed = false;
  run.trajectory_errors = core::TrajectoryErrors{};
  run.trajectory_errors->ate_rmse = 0.02;
  run.map_agreement = core::MapAgreement{};
  run.map_agreement->iou = 0.7;
  run.map_agreement->precision = 0.9;
  const ExpectConfig e = readYaml(
      "{route_end_error_max: 0.05, route_complete: true, ate_rmse_max: 0.02, map_iou_min: 0.8,"
      " map_precision_min: 0.9}");
  const std::vector<ExpectationResult> r = e.evaluate(run);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].key, "route_end_error_max");
  EXPECT_TRUE(r[0].passed);   // 0.04 <= 0.05
  EXPECT_FALSE(r[1].passed);  // not completed, completion wanted
  EXPECT_EQ(r[1].value, 0.0);
  EXPECT_TRUE(r[2].passed);   // at the limit
  EXPECT_FALSE(r[3].passed);  // 0.7 < 0.8
  EXPECT_TRUE(r[4].passed);   // at the limit
}

TEST(ExpectationsTest, AMissingFigureIsLeftOutUnlessItsRowFailsIt) {
  const ExpectConfig e = readYaml("{ate_3d_rmse_max: 0.5, map_cloud_mean_max: 0.1}");
  const std::vector<ExpectationResult> r = e.evaluate(RunResult{});
  ASSERT_EQ(r.size(), 1u);  // no 3D trajectory: no ATE to score; no scored map: a failure
  EXPECT_EQ(r[0].key, "map_cloud_mean_max");
  EXPECT_TRUE(std::isinf(r[0].value));
  EXPECT_FALSE(r[0].passed);
}

TEST(ExpectationsTest, KnowsWhatEachKeyNeeds) {
  const ExpectConfig e = readYaml("{error_rate_max: 0.01, route_complete: true}");
  EXPECT_EQ(e.firstNeeding(ExpectationNeeds::kRoute), "route_complete");
  EXPECT_EQ(e.firstNeeding(ExpectationNeeds::kSlam3d), "error_rate_max");
  EXPECT_FALSE(e.firstNeeding(ExpectationNeeds::kSlam).has_value());
  EXPECT_FALSE(e.firstNeeding(ExpectationNeeds::kOccupancyMap).has_value());
}

}  // namespace
}  // namespace slamsim::harness

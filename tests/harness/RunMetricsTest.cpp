// A run's metrics.json as flat named numbers for sweeps: dotted names in file order, booleans as
// 0/1, the non-deterministic timing and the repeated expectations left out; which names a run
// can report; units from the names.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "harness/run/RunMetrics.h"

namespace slamsim::harness {
namespace {

using Flat = std::vector<std::pair<std::string, double>>;

TEST(FlattenMetricsTest, NestedObjectsBecomeDottedNamesInFileOrder) {
  // Keys deliberately not in alphabetical order: the flat list keeps the file's order, so
  // results.csv columns follow metrics.json.
  const auto metrics = nlohmann::ordered_json::parse(R"({
    "sim_duration_s": 12.5,
    "physics_steps": 6250,
    "route": {"length_m": 3.0, "completed": true, "completion_time_s": 10.0},
    "scenario": "living_room",
    "expectations": [{"key": "slam.ate_rmse_m", "value": 0.1, "threshold": 0.2, "passed": true}],
    "passed": false,
    "timing": {"wall_time_s": 3.25, "real_time_factor": 3.8},
    "slam": {"ate_rmse_m": 0.05, "map": {"iou": 0.9, "recall": 0.8}, "pose_times": [1, 2]},
    "faults": {}
  })");
  const Flat expected = {{"sim_duration_s", 12.5},          {"physics_steps", 6250.0},
                         {"route.length_m", 3.0},           {"route.completed", 1.0},
                         {"route.completion_time_s", 10.0}, {"passed", 0.0},
                         {"slam.ate_rmse_m", 0.05},         {"slam.map.iou", 0.9},
                         {"slam.map.recall", 0.8}};
  EXPECT_EQ(flattenMetrics(metrics), expected);
}

TEST(FlattenMetricsTest, NullValuesAreSkipped) {
  // A NaN metric is written to JSON as null: it is no number, so it is no column value either.
  const auto metrics =
      nlohmann::ordered_json::parse(R"({"slam": {"ate_rmse_m": null, "rpe_per_m": 0.02}})");
  EXPECT_EQ(flattenMetrics(metrics), (Flat{{"slam.rpe_per_m", 0.02}}));
}

TEST(FlattenMetricsTest, OnlyTopLevelTimingIsLeftOut) {
  // `timing` is the wall clock of the whole run; a key of that name deeper down is a metric.
  const auto metrics = nlohmann::ordered_json::parse(
      R"({"timing": {"wall_time_s": 1.0}, "slam": {"pipeline": {"timing": 4}}})");
  EXPECT_EQ(flattenMetrics(metrics), (Flat{{"slam.pipeline.timing", 4.0}}));
}

TEST(FlattenMetricsTest, NonObjectGivesNothing) {
  EXPECT_TRUE(flattenMetrics(nlohmann::ordered_json::array({1, 2})).empty());
  EXPECT_TRUE(flattenMetrics(nlohmann::ordered_json(3.5)).empty());
  EXPECT_TRUE(flattenMetrics(nlohmann::ordered_json()).empty());
}

TEST(RunMetricsTest, KnownMetricsOfAScenarioRun) {
  for (const char* path :
       {"slam.ate_rmse_m", "slam.map.iou", "slam.loop_closures.false", "route.end_error_m",
        "route.completion_time_s", "slam.online.ate_rmse_m", "slam.rpe_rot_per_s_rad",
        "slam.3d.error_rate", "slam.3d.online.drift_per_100m_m", "slam.map_cloud.p95_distance_m",
        // Names that depend on the scenario: pipeline counters and fault windows.
        "slam.pipeline.anything", "faults.x.y"}) {
    EXPECT_TRUE(isKnownMetric(path)) << path;
  }
}

TEST(RunMetricsTest, UnknownMetrics) {
  // A prefix of a name, a made-up name, the left-out wall clock, and prefixes with nothing after.
  for (const char* path : {"slam.ate", "nonsense", "timing.wall_time_s", "expectations", "slam",
                           "slam.pipeline.", "faults.", ""}) {
    EXPECT_FALSE(isKnownMetric(path)) << path;
  }
}

TEST(RunMetricsTest, KnownMetricsAreSortedAndUnique) {
  // The list goes into "expected one of" messages and is searched by bisection.
  const std::vector<std::string> known = knownMetrics();
  EXPECT_TRUE(std::is_sorted(known.begin(), known.end()));
  EXPECT_EQ(std::adjacent_find(known.begin(), known.end()), known.end());
  EXPECT_NE(std::find(known.begin(), known.end(), "slam.ate_rmse_m"), known.end());
  EXPECT_EQ(std::find(known.begin(), known.end(), "timing.wall_time_s"), known.end());
}

TEST(RunMetricsTest, MetricUnitFromTheNameSuffix) {
  EXPECT_EQ(metricUnit("slam.ate_rmse_m"), "m");
  EXPECT_EQ(metricUnit("slam.rpe_per_m"), "m/m");
  EXPECT_EQ(metricUnit("slam.rpe_per_s_m"), "m/s");
  EXPECT_EQ(metricUnit("slam.rpe_rot_per_s_rad"), "rad/s");
  EXPECT_EQ(metricUnit("route.completion_time_s"), "s");
  EXPECT_EQ(metricUnit("slam.online.ate_max_m"), "m");
  EXPECT_EQ(metricUnit("sim_duration_s"), "s");  // no dot at all
  // Ratios and counts have no unit.
  EXPECT_EQ(metricUnit("slam.map.iou"), "");
  EXPECT_EQ(metricUnit("slam.loop_closures.false"), "");
  EXPECT_EQ(metricUnit("slam.map.true_occupied_cells"), "");
}

}  // namespace
}  // namespace slamsim::harness

// Sweep plans and their results: the manifest round trip and its validation, shards that
// partition the runs, and what a sweep folder of finished, failed, missing and corrupt runs
// collects into (states, columns, per-point statistics, the CSV files, plots and the report).
// The plan is built by hand, so no scenario file or simulation is needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "harness/report/HtmlPage.h"
#include "harness/sweep/SweepPlan.h"
#include "harness/sweep/SweepReport.h"
#include "harness/sweep/SweepResults.h"
#include "harness/sweep/SweepRunner.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSigma = "sensors.lidar2d.noise.range_sigma";
// A categorical value with a comma, a colon and braces: it must survive CSV quoting. The plan
// does not validate values, so a flow-style map serves as well as a pipeline name.
constexpr const char* kOddPipeline = "{rate: 200, x: 1}";
constexpr const char* kSource = "/sweeps/noise/sweep.json";

// Two parameters varied together (one zip dimension), 2 points x 3 seeds, point-major as
// planSweep orders them.
SweepPlan handMadePlan() {
  SweepPlan plan;
  plan.name = "noise";
  plan.description = "Range noise against pipeline";
  plan.source = "studies/noise.yaml";
  plan.study_text = "name: noise\n# sigma <= 0.05 & two pipelines\nvary: ...\n";
  plan.scenario = "scenarios/living_room_loop.yaml";
  plan.parameters = {{kSigma, "m", true, 0}, {"slam.pipeline", "", false, 0}};
  plan.points = {{"0.01", "graph"}, {"0.05", kOddPipeline}};
  plan.point_numbers = {{0.01, std::numeric_limits<double>::quiet_NaN()},
                        {0.05, std::numeric_limits<double>::quiet_NaN()}};
  plan.seeds = {1, 2, 3};
  // route.end_error_m before slam.ate_rmse_m: summaries follow the study's order, not the files'.
  // slam.rpe_per_m is reported by no run, so it is not summarised.
  plan.metrics = {"route.end_error_m", "slam.ate_rmse_m", "slam.rpe_per_m"};
  plan.metrics_listed = true;
  for (size_t point = 0; point < plan.points.size(); ++point) {
    for (const std::uint64_t seed : plan.seeds) {
      const std::vector<std::string> set = {"duration_s=30",
                                            std::string(kSigma) + "=" + plan.points[point][0],
                                            "slam.pipeline=" + plan.points[point][1]};
      plan.runs.push_back({hashText("run " + std::to_string(plan.runs.size())), point, seed, set});
    }
  }
  return plan;
}

bool isHexId(const std::string& id) {
  return id.size() == 16 && id.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// Fields of one CSV line, quotes removed.
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

// Runs a function that must throw ConfigError, and returns its message.
template <typename F>
std::string configErrorOf(F f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

TEST(SweepPlanTest, HandMadePlanShape) {
  const SweepPlan plan = handMadePlan();
  ASSERT_EQ(plan.runs.size(), 6u);
  std::set<std::string> ids;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    EXPECT_TRUE(isHexId(plan.runs[i].id)) << plan.runs[i].id;
    ids.insert(plan.runs[i].id);
    EXPECT_EQ(plan.runs[i].point, i / 3);
    EXPECT_EQ(plan.runs[i].seed, plan.seeds[i % 3]);
  }
  EXPECT_EQ(ids.size(), plan.runs.size());
}

TEST(SweepPlanTest, HashTextIsFnv1a) {
  // Published FNV-1a 64 values: the ids must not change between machines or builds.
  EXPECT_EQ(hashText(""), "cbf29ce484222325");
  EXPECT_EQ(hashText("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(hashText("foobar"), "85944171f73967e8");
}

TEST(SweepPlanTest, JsonRoundTripIsIdentical) {
  const SweepPlan plan = handMadePlan();
  const nlohmann::ordered_json j = plan.toJson();
  EXPECT_EQ(j.at("format"), "slamsim-sweep-1");
  const SweepPlan back = SweepPlan::fromJson(j, kSource);
  EXPECT_EQ(back.toJson().dump(), j.dump());
  // The numbers are not stored but recomputed from the texts.
  ASSERT_EQ(back.point_numbers.size(), 2u);
  EXPECT_DOUBLE_EQ(back.point_numbers[1][0], 0.05);
  EXPECT_TRUE(std::isnan(back.point_numbers[1][1]));
  EXPECT_EQ(back.runs[4].overrides, plan.runs[4].overrides);
  EXPECT_EQ(back.parameters[1].label(), "slam.pipeline");
  EXPECT_EQ(back.parameters[0].label(), std::string(kSigma) + " (m)");
}

TEST(SweepPlanTest, FromJsonRejectsForeignManifests) {
  const nlohmann::ordered_json good = handMadePlan().toJson();
  std::vector<std::pair<std::string, nlohmann::ordered_json>> bad;
  bad.emplace_back("wrong format", good);
  bad.back().second["format"] = "slamsim-sweep-2";
  bad.emplace_back("format not a string", good);
  bad.back().second["format"] = 1;
  bad.emplace_back("missing key", good);
  bad.back().second.erase("seeds");
  bad.emplace_back("missing run key", good);
  bad.back().second["runs"][0].erase("set");
  bad.emplace_back("id not hex", good);
  bad.back().second["runs"][1]["id"] = "0123456789abcdeg";
  bad.emplace_back("id upper case", good);
  bad.back().second["runs"][1]["id"] = "0123456789ABCDEF";
  bad.emplace_back("id too short", good);
  bad.back().second["runs"][1]["id"] = "0123456789abcde";
  bad.emplace_back("point out of range", good);
  bad.back().second["runs"][5]["point"] = 2;
  bad.emplace_back("point lacks a parameter", good);
  bad.back().second["points"][0] = nlohmann::ordered_json::array({"0.01"});
  bad.emplace_back("numeric value not a number", good);
  bad.back().second["points"][0][0] = "small";
  bad.emplace_back("not an object", nlohmann::ordered_json::array());
  for (const auto& [what, j] : bad) {
    const std::string message = configErrorOf([&j = j] { SweepPlan::fromJson(j, kSource); });
    // The message names the file, so the user knows which sweep folder is broken.
    EXPECT_NE(message.find(kSource), std::string::npos) << what << ": " << message;
  }
}

TEST(SweepPlanTest, ShardsPartitionTheRuns) {
  const SweepPlan plan = handMadePlan();
  for (const int count : {1, 2, 4, 7}) {
    std::vector<int> owners(plan.runs.size(), 0);
    for (int index = 0; index < count; ++index) {
      const std::vector<const PlannedRun*> shard = shardRuns(plan, index, count);
      for (size_t k = 0; k < shard.size(); ++k) {
        const size_t at = static_cast<size_t>(shard[k] - plan.runs.data());
        ASSERT_LT(at, plan.runs.size());
        ++owners[at];
        if (k > 0) {
          EXPECT_LT(shard[k - 1], shard[k]) << "shards keep plan order";
        }
      }
      // Balanced: shard sizes differ by at most one.
      EXPECT_LE(shard.size(), (plan.runs.size() + count - 1) / count);
      EXPECT_GE(shard.size(), plan.runs.size() / count);
    }
    for (size_t i = 0; i < owners.size(); ++i) {
      EXPECT_EQ(owners[i], 1) << "run " << i << " with " << count << " shards";
    }
  }
}

TEST(SweepResultsTest, CsvFieldQuoting) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}

TEST(SweepResultsTest, FormatNumber) {
  EXPECT_EQ(formatNumber(75000.0), "75000");  // counts stay counts
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-2.0), "-2");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "");
  // Shortest text that reads back as the same double.
  for (const double v : {0.1 + 0.2, 1.0 / 3.0, 2.5e-8, 1e300, -123.456, 1e15, 4.0e17}) {
    const std::string text = formatNumber(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
}

TEST(SweepResultsTest, FormatNumberOfInfinityReadsBack) {
  // A summary whose spread overflows (values near 1e308) has an infinite std and interval; the
  // CSV cell must still read back as that number, not as JSON's "null".
  const double inf = std::numeric_limits<double>::infinity();
  for (const double v : {inf, -inf}) {
    const std::string text = formatNumber(v);
    EXPECT_NE(text, "null");
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
}

// A sweep folder with every kind of run the collector must tell apart.
class SweepFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "/sweep_results_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    layout_.dir = pattern;
    const auto metrics = [this](size_t run, const std::string& json) {
      writeFile(layout_.runDir(plan_.runs[run].id) + "/metrics.json", json);
    };
    // Point 0: two finished runs and one failure.
    metrics(0, R"({"slam": {"ate_rmse_m": 0.1, "map": {"iou": 0.9}},
                   "route": {"end_error_m": 0.25},
                   "timing": {"wall_time_s": 3.5, "cpu_time_s": 3.25, "peak_rss_mb": 40.5}})");
    metrics(1, R"({"slam": {"ate_rmse_m": 0.2, "map": {"iou": 0.8}},
                   "timing": {"wall_time_s": 4.0}})");
    writeFile(layout_.failure(plan_.runs[2].id),
              R"({"id": ")" + plan_.runs[2].id + R"(", "exit_code": 2, "message": "error: boom"})");
    // Point 1: one finished run with a new column, one corrupt metrics.json, one never run.
    metrics(3, R"({"passed": true, "slam": {"ate_rmse_m": 0.4}, "timing": {"wall_time_s": 2}})");
    metrics(4, R"({"slam": {"ate_rmse_m": )");
  }
  void TearDown() override { fs::remove_all(layout_.dir); }

  SweepPlan plan_ = handMadePlan();
  SweepLayout layout_;
};

TEST_F(SweepFolderTest, CollectsStatesColumnsAndSummaries) {
  const SweepResults r = collectResults(plan_, layout_);
  ASSERT_EQ(r.records.size(), 6u);
  for (size_t i = 0; i < r.records.size(); ++i) EXPECT_EQ(r.records[i].run, &plan_.runs[i]);
  EXPECT_EQ(r.records[0].state, RunState::kFinished);
  EXPECT_EQ(r.records[1].state, RunState::kFinished);
  EXPECT_EQ(r.records[2].state, RunState::kFailed);
  EXPECT_EQ(r.records[2].exit_code, 2);
  EXPECT_EQ(r.records[2].message, "error: boom");
  EXPECT_TRUE(r.records[2].metrics.empty());
  EXPECT_EQ(r.records[3].state, RunState::kFinished);
  // A metrics.json that does not parse is not a result; it is reported, not silently dropped.
  EXPECT_EQ(r.records[4].state, RunState::kFailed);
  EXPECT_NE(r.records[4].message.find("metrics.json"), std::string::npos) << r.records[4].message;
  EXPECT_TRUE(r.records[4].metrics.empty());
  EXPECT_EQ(r.records[5].state, RunState::kMissing);
  EXPECT_EQ(r.count(RunState::kFinished), 3u);
  EXPECT_EQ(r.count(RunState::kFailed), 2u);
  EXPECT_EQ(r.count(RunState::kMissing), 1u);
  EXPECT_DOUBLE_EQ(r.records[0].wall_time_s, 3.5);
  EXPECT_DOUBLE_EQ(r.records[3].wall_time_s, 2.0);

  // The union of the finished runs' metrics in first-seen order (run 3's `passed` comes last
  // although it is first in its own file); timing is no column.
  EXPECT_EQ(r.metric_columns, (std::vector<std::string>{"slam.ate_rmse_m", "slam.map.iou",
                                                        "route.end_error_m", "passed"}));
  EXPECT_EQ(r.summarized, (std::vector<std::string>{"route.end_error_m", "slam.ate_rmse_m"}));
  ASSERT_EQ(r.summaries.size(), 4u);  // 2 points x 2 summarised metrics

  const PointSummary* ate0 = r.summary(0, "slam.ate_rmse_m");
  ASSERT_NE(ate0, nullptr);
  EXPECT_EQ(ate0->stats.n, 2u);  // the failed run does not count
  EXPECT_NEAR(ate0->stats.mean, 0.15, 1e-12);
  const PointSummary* ate1 = r.summary(1, "slam.ate_rmse_m");
  ASSERT_NE(ate1, nullptr);
  EXPECT_EQ(ate1->stats.n, 1u);  // neither the corrupt nor the missing run counts
  EXPECT_DOUBLE_EQ(ate1->stats.mean, 0.4);
  const PointSummary* end0 = r.summary(0, "route.end_error_m");
  ASSERT_NE(end0, nullptr);
  EXPECT_EQ(end0->stats.n, 1u);
  EXPECT_DOUBLE_EQ(end0->stats.mean, 0.25);
  const PointSummary* end1 = r.summary(1, "route.end_error_m");
  ASSERT_NE(end1, nullptr);
  EXPECT_EQ(end1->stats.n, 0u);
  EXPECT_EQ(r.summary(0, "slam.rpe_per_m"), nullptr);
  EXPECT_EQ(r.summary(2, "slam.ate_rmse_m"), nullptr);
}

TEST_F(SweepFolderTest, FinishedOutputsWinOverAStaleFailure) {
  // A run that failed once and then finished on a resumed sweep counts as finished.
  writeFile(layout_.failure(plan_.runs[0].id), R"({"exit_code": 3, "message": "old"})");
  const SweepResults r = collectResults(plan_, layout_);
  EXPECT_EQ(r.records[0].state, RunState::kFinished);
}

TEST_F(SweepFolderTest, ResultsCsvHasOneRowPerRunInPlanOrder) {
  const SweepResults r = collectResults(plan_, layout_);
  const std::string csv = resultsCsv(r);
  const std::vector<std::string> rows = lines(csv);
  ASSERT_EQ(rows.size(), 7u) << csv;
  EXPECT_EQ(rows[0], std::string("run_id,point,") + kSigma +
                         ",slam.pipeline,seed,status,exit_code,slam.ate_rmse_m,slam.map.iou,"
                         "route.end_error_m,passed,wall_time_s,cpu_time_s,peak_rss_mb");
  const std::vector<std::vector<std::string>> expected = {
      {plan_.runs[0].id, "0", "0.01", "graph", "1", "finished", "", "0.1", "0.9", "0.25", "", "3.5",
       "3.25", "40.5"},
      {plan_.runs[1].id, "0", "0.01", "graph", "2", "finished", "", "0.2", "0.8", "", "", "4", "0",
       "0"},
      {plan_.runs[2].id, "0", "0.01", "graph", "3", "failed", "2", "", "", "", "", "", "", ""},
      {plan_.runs[3].id, "1", "0.05", kOddPipeline, "1", "finished", "", "0.4", "", "", "1", "2",
       "0", "0"},
  };
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(csvFields(rows[i + 1]), expected[i]) << rows[i + 1];
  }
  const std::vector<std::string> corrupt = csvFields(rows[5]);
  ASSERT_EQ(corrupt.size(), 14u);
  EXPECT_EQ(corrupt[0], plan_.runs[4].id);
  EXPECT_EQ(corrupt[5], "failed");
  EXPECT_EQ(csvFields(rows[6]),
            (std::vector<std::string>{plan_.runs[5].id, "1", "0.05", kOddPipeline, "3", "not run",
                                      "", "", "", "", "", "", "", ""}));
  // The comma inside the categorical value is quoted, not a column break.
  EXPECT_NE(rows[4].find(",\"{rate: 200, x: 1}\","), std::string::npos) << rows[4];
}

TEST_F(SweepFolderTest, SummaryCsvHasOneRowPerPointAndMetric) {
  const SweepResults r = collectResults(plan_, layout_);
  const std::vector<std::string> rows = lines(summaryCsv(r));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], std::string("point,") + kSigma +
                         ",slam.pipeline,metric,n,mean,std,median,min,max,ci95_low,ci95_high");
  // Per point, the study's metrics in the study's order.
  EXPECT_EQ(csvFields(rows[1]),
            (std::vector<std::string>{"0", "0.01", "graph", "route.end_error_m", "1", "0.25", "",
                                      "0.25", "0.25", "0.25", "", ""}));
  const std::vector<std::string> ate0 = csvFields(rows[2]);
  ASSERT_EQ(ate0.size(), 12u);
  EXPECT_EQ(ate0[3], "slam.ate_rmse_m");
  EXPECT_EQ(ate0[4], "2");
  EXPECT_NEAR(std::stod(ate0[5]), 0.15, 1e-12);
  const double half = 12.7062 * std::sqrt(0.005) / std::sqrt(2.0);  // t(1 dof) * std / sqrt(n)
  EXPECT_NEAR(std::stod(ate0[10]), 0.15 - half, 1e-9);
  EXPECT_NEAR(std::stod(ate0[11]), 0.15 + half, 1e-9);
  const std::vector<std::string> end1 = csvFields(rows[3]);
  EXPECT_EQ(end1, (std::vector<std::string>{"1", "0.05", kOddPipeline, "route.end_error_m", "0", "",
                                            "", "", "", "", "", ""}));
  const std::vector<std::string> ate1 = csvFields(rows[4]);
  ASSERT_EQ(ate1.size(), 12u);
  EXPECT_EQ(ate1[3], "slam.ate_rmse_m");
  EXPECT_EQ(ate1[4], "1");
  EXPECT_EQ(ate1[5], "0.4");
}

TEST_F(SweepFolderTest, PlotsForEveryMetricAndParameter) {
  const SweepResults r = collectResults(plan_, layout_);
  const std::vector<SweepPlotImage> plots = sweepPlots(r);
  ASSERT_EQ(plots.size(), 4u);  // 2 summarised metrics x 2 parameters
  std::set<std::string> files;
  size_t i = 0;
  for (const std::string& metric : r.summarized) {
    for (const SweepParameter& p : plan_.parameters) {
      const SweepPlotImage& plot = plots[i++];
      EXPECT_EQ(plot.metric, metric);
      EXPECT_EQ(plot.parameter, p.key);
      EXPECT_EQ(plot.file.rfind("plots/", 0), 0u) << plot.file;
      EXPECT_EQ(plot.file.substr(plot.file.size() - 4), ".png") << plot.file;
      files.insert(plot.file);
      const core::DecodedPng png = core::decodePng(plot.png);
      EXPECT_EQ(png.width, 800);
      EXPECT_EQ(png.height, 500);
    }
  }
  EXPECT_EQ(files.size(), plots.size()) << "plot files must not overwrite each other";
}

TEST_F(SweepFolderTest, MetricAgainstMetricPlotsSummariseBothMetrics) {
  // slam.map.iou is not a study metric here: asking to plot it adds it to the summaries.
  plan_.metric_plots = {{"slam.map.iou", "slam.ate_rmse_m"}, {"slam.nothing", "slam.ate_rmse_m"}};
  const SweepResults r = collectResults(plan_, layout_);
  ASSERT_NE(r.summary(0, "slam.map.iou"), nullptr);
  EXPECT_NEAR(r.summary(0, "slam.map.iou")->stats.mean, 0.85, 1e-12);
  const std::vector<SweepPlotImage> plots = sweepPlots(r);
  // Per parameter for each summarised metric (now three), plus the one metric plot whose
  // metrics some run reported; the plot of a metric no run has is left out.
  ASSERT_EQ(plots.size(), 3u * plan_.parameters.size() + 1u);
  const SweepPlotImage& last = plots.back();
  EXPECT_EQ(last.file, "plots/slam-ate_rmse_m__vs__slam-map-iou.png");
  EXPECT_EQ(last.metric, "slam.ate_rmse_m");
  EXPECT_EQ(last.parameter, "slam.map.iou");
  EXPECT_EQ(core::decodePng(last.png).width, 800);
  // The manifest keeps the plots.
  EXPECT_EQ(SweepPlan::fromJson(plan_.toJson(), "m").metric_plots, plan_.metric_plots);
}

TEST_F(SweepFolderTest, ReportEmbedsPlotsStudyAndFailures) {
  const SweepResults r = collectResults(plan_, layout_);
  const std::vector<SweepPlotImage> plots = sweepPlots(r);
  const std::string html = sweepReportHtml(r, plots, "{\"slamsim\": \"test\"}\n");
  for (const SweepPlotImage& plot : plots) {
    EXPECT_NE(html.find("src=\"data:image/png;base64," + base64(plot.png) + "\""),
              std::string::npos)
        << plot.file;
  }
  EXPECT_NE(html.find(htmlEscape(plan_.study_text)), std::string::npos);
  EXPECT_NE(html.find("failed"), std::string::npos);
  // The failure is listed with its id and message; the run that never ran as such.
  EXPECT_NE(html.find(plan_.runs[2].id), std::string::npos);
  EXPECT_NE(html.find("error: boom"), std::string::npos);
  EXPECT_NE(html.find("not run"), std::string::npos);
  EXPECT_NE(html.find("3 finished, 2 failed, 1 not run"), std::string::npos);
  // The every-run table is the CSV as text, its quotes escaped rather than taken as markup.
  EXPECT_NE(html.find(htmlEscape(csvField(kOddPipeline))), std::string::npos);
}

}  // namespace
}  // namespace slamsim::harness

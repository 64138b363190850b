#pragma once

#include <string>
#include <utility>
#include <vector>

#include "harness/report/SampleSummary.h"
#include "harness/sweep/SweepPlan.h"
#include "harness/sweep/SweepRunner.h"

namespace slamsim::harness {

enum class RunState { kFinished, kFailed, kMissing };

// What DIR holds for one planned run.
struct RunRecord {
  const PlannedRun* run = nullptr;
  RunState state = RunState::kMissing;
  int exit_code = 0;
  std::string message;  // why it failed
  std::vector<std::pair<std::string, double>> metrics;
  // What the run cost (metrics.json's timing block): never deterministic, so kept apart from
  // the metrics.
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;
  double peak_rss_mb = 0.0;
};

// One metric at one parameter point over its seeds.
struct PointSummary {
  size_t point = 0;
  std::string metric;
  SampleSummary stats;
};

// Every planned run as found in DIR, in plan order, with the metric columns (the union of what
// the finished runs reported, in first-seen order) and the per-point summaries of the study's
// metrics. Depends only on the files, never on which worker or shard made them.
struct SweepResults {
  const SweepPlan* plan = nullptr;
  std::vector<RunRecord> records;
  std::vector<std::string> metric_columns;
  std::vector<std::string> summarized;  // the study's metrics that some run reported
  std::vector<PointSummary> summaries;  // point by point, each in `summarized` order

  size_t count(RunState state) const;
  const PointSummary* summary(size_t point, const std::string& metric) const;
};

SweepResults collectResults(const SweepPlan& plan, const SweepLayout& layout);

// results.csv: one row per run (id, point, parameters, seed, status, exit code, every metric,
// then the cost columns wall_time_s, cpu_time_s, peak_rss_mb). summary.csv: one row per point and
// metric (n, mean, std, median, min, max, 95 % confidence interval). Empty cells where a value does
// not exist.
std::string resultsCsv(const SweepResults& results);
std::string summaryCsv(const SweepResults& results);

// A CSV field, quoted when it holds a comma, quote or newline.
std::string csvField(const std::string& text);
// Shortest text that reads back as the same double; empty for NaN.
std::string formatNumber(double v);

}  // namespace slamsim::harness

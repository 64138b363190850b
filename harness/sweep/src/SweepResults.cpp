#include "harness/sweep/SweepResults.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "harness/run/RunMetrics.h"

namespace slamsim::harness {
namespace {

nlohmann::ordered_json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

RunRecord readRecord(const PlannedRun& run, const SweepLayout& layout) {
  RunRecord record;
  record.run = &run;
  // Files a run did not write as slamsim writes them (edited, truncated) make it a failed run
  // with a message, never a stop of the whole collection.
  try {
    if (layout.finished(run.id)) {
      const nlohmann::ordered_json metrics = readJson(layout.runDir(run.id) + "/metrics.json");
      if (metrics.is_object()) {
        record.metrics = flattenMetrics(metrics);
        record.wall_time_s = metrics.value("/timing/wall_time_s"_json_pointer, 0.0);
        record.cpu_time_s = metrics.value("/timing/cpu_time_s"_json_pointer, 0.0);
        record.peak_rss_mb = metrics.value("/timing/peak_rss_mb"_json_pointer, 0.0);
        record.state = RunState::kFinished;
        return record;
      }
      record.state = RunState::kFailed;
      record.message = layout.runDir(run.id) + "/metrics.json is not valid JSON";
      return record;
    }
    const nlohmann::ordered_json failure = readJson(layout.failure(run.id));
    if (failure.is_object()) {
      record.state = RunState::kFailed;
      record.exit_code = failure.value("exit_code", 0);
      record.message = failure.value("message", "");
    }
  } catch (const nlohmann::json::exception& e) {
    record.state = RunState::kFailed;
    record.metrics.clear();
    record.message = "unreadable result files: " + std::string(e.what());
  }
  return record;
}

const char* stateName(RunState s) {
  switch (s) {
    case RunState::kFinished:
      return "finished";
    case RunState::kFailed:
      return "failed";
    case RunState::kMissing:
      return "not run";
  }
  return "";
}

}  // namespace

std::string formatNumber(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Counts stay counts: 75000, not 75000.0.
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return nlohmann::json(v).dump();
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

size_t SweepResults::count(RunState state) const {
  size_t n = 0;
  for (const RunRecord& r : records) n += r.state == state;
  return n;
}

const PointSummary* SweepResults::summary(size_t point, const std::string& metric) const {
  // collectResults lays the summaries out point by point, each in `summarized` order.
  const auto m = std::find(summarized.begin(), summarized.end(), metric);
  const size_t index = point * summarized.size() + static_cast<size_t>(m - summarized.begin());
  if (m == summarized.end() || index >= summaries.size()) return nullptr;
  return &summaries[index];
}

SweepResults collectResults(const SweepPlan& plan, const SweepLayout& layout) {
  SweepResults results;
  results.plan = &plan;
  std::set<std::string> seen;
  for (const PlannedRun& run : plan.runs) {
    results.records.push_back(readRecord(run, layout));
    for (const auto& [name, value] : results.records.back().metrics) {
      if (seen.insert(name).second) results.metric_columns.push_back(name);
    }
  }
  // The study's metrics, then those its metric-against-metric plots need.
  std::vector<std::string> wanted = plan.metrics;
  for (const auto& [x, y] : plan.metric_plots) {
    for (const std::string& m : {x, y}) {
      if (std::find(wanted.begin(), wanted.end(), m) == wanted.end()) wanted.push_back(m);
    }
  }
  for (const std::string& m : wanted) {
    if (seen.count(m)) results.summarized.push_back(m);
  }
  // values[point][metric]: each finished run's figures, gathered in one pass over the records.
  std::vector<std::vector<std::vector<double>>> values(
      plan.points.size(), std::vector<std::vector<double>>(results.summarized.size()));
  for (const RunRecord& r : results.records) {
    if (r.state != RunState::kFinished) continue;
    for (const auto& [name, value] : r.metrics) {
      const auto m = std::find(results.summarized.begin(), results.summarized.end(), name);
      if (m != results.summarized.end()) {
        values[r.run->point][static_cast<size_t>(m - results.summarized.begin())].push_back(value);
      }
    }
  }
  for (size_t point = 0; point < plan.points.size(); ++point) {
    for (size_t m = 0; m < results.summarized.size(); ++m) {
      results.summaries.push_back({point, results.summarized[m], summarize(values[point][m])});
    }
  }
  return results;
}

std::string resultsCsv(const SweepResults& results) {
  const SweepPlan& plan = *results.plan;
  std::string out = "run_id,point";
  for (const SweepParameter& p : plan.parameters) out += "," + csvField(p.key);
  out += ",seed,status,exit_code";
  for (const std::string& m : results.metric_columns) out += "," + csvField(m);
  out += ",wall_time_s,cpu_time_s,peak_rss_mb\n";
  for (const RunRecord& r : results.records) {
    out += r.run->id + "," + std::to_string(r.run->point);
    for (const std::string& v : plan.points[r.run->point]) out += "," + csvField(v);
    out += "," + std::to_string(r.run->seed) + "," + stateName(r.state) + ",";
    if (r.state == RunState::kFailed) out += std::to_string(r.exit_code);
    for (const std::string& m : results.metric_columns) {
      out += ",";
      for (const auto& [name, value] : r.metrics) {
        if (name == m) out += formatNumber(value);
      }
    }
    if (r.state == RunState::kFinished) {
      out += "," + formatNumber(r.wall_time_s) + "," + formatNumber(r.cpu_time_s) + "," +
             formatNumber(r.peak_rss_mb) + "\n";
    } else {
      out += ",,,\n";
    }
  }
  return out;
}

std::string summaryCsv(const SweepResults& results) {
  const SweepPlan& plan = *results.plan;
  std::string out = "point";
  for (const SweepParameter& p : plan.parameters) out += "," + csvField(p.key);
  out += ",metric,n,mean,std,median,min,max,ci95_low,ci95_high\n";
  for (const PointSummary& s : results.summaries) {
    out += std::to_string(s.point);
    for (const std::string& v : plan.points[s.point]) out += "," + csvField(v);
    const SampleSummary& st = s.stats;
    out += "," + csvField(s.metric) + "," + std::to_string(st.n);
    for (double v : {st.mean, st.std, st.median, st.min, st.max, st.ci95_low, st.ci95_high}) {
      out += "," + formatNumber(v);
    }
    out += "\n";
  }
  return out;
}

}  // namespace slamsim::harness

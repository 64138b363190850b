#include "harness/sweep/SweepReport.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "harness/report/HtmlPage.h"
#include "harness/report/LinePlot.h"
#include "harness/run/RunMetrics.h"
#include "harness/run/ScenarioRunner.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace fs = std::filesystem;
namespace {

std::string fileSafe(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '-';
  return out;
}

std::string metricLabel(const std::string& metric) {
  const std::string unit = metricUnit(metric);
  return unit.empty() ? metric : metric + " (" + unit + ")";
}

// A point's mean with its 95 % interval as the error bar; one run has no interval, so none.
void addMean(PlotSeries& series, const SampleSummary& stats) {
  const bool spread = stats.n >= 2;
  series.y.push_back(stats.mean);
  series.y_low.push_back(spread ? stats.ci95_low : stats.mean);
  series.y_high.push_back(spread ? stats.ci95_high : stats.mean);
}

// The curve a point belongs to in a plot against `parameter`: the values of every parameter of
// the other dimensions.
std::string curveKey(const SweepPlan& plan, size_t point, size_t parameter) {
  std::string key;
  for (size_t i = 0; i < plan.parameters.size(); ++i) {
    if (plan.parameters[i].dimension == plan.parameters[parameter].dimension) continue;
    key += (key.empty() ? "" : ", ") + plan.parameters[i].key + "=" + plan.points[point][i];
  }
  return key;
}

SweepPlotImage plotMetric(const SweepResults& results, const std::string& metric,
                          size_t parameter) {
  const SweepPlan& plan = *results.plan;
  const SweepParameter& p = plan.parameters[parameter];
  PlotAxes axes;
  axes.title = metric + ": mean and 95 % CI over " + std::to_string(plan.seeds.size()) + " seeds";
  axes.x_label = p.label();
  axes.y_label = metricLabel(metric);
  std::map<std::string, size_t> category;  // value text -> x position, in first-seen order
  if (!p.numeric) {
    for (const std::vector<std::string>& values : plan.points) {
      if (category.emplace(values[parameter], category.size()).second) {
        axes.x_categories.push_back(values[parameter]);
      }
    }
  }
  std::vector<std::string> curve_order;
  std::map<std::string, PlotSeries> curves;
  for (size_t point = 0; point < plan.points.size(); ++point) {
    const PointSummary* s = results.summary(point, metric);
    if (!s) continue;
    const std::string key = curveKey(plan, point, parameter);
    if (!curves.count(key)) {
      curve_order.push_back(key);
      curves[key].label = key;
    }
    PlotSeries& series = curves[key];
    series.x.push_back(p.numeric ? plan.point_numbers[point][parameter]
                                 : static_cast<double>(category[plan.points[point][parameter]]));
    addMean(series, s->stats);
  }
  LinePlot plot(axes);
  for (const std::string& key : curve_order) {
    PlotSeries series = curves[key];
    series.lines = p.numeric;  // categories have no order to connect
    plot.add(series);
  }
  return {"plots/" + fileSafe(metric) + "__" + fileSafe(p.key) + ".png", metric, p.key,
          plot.renderPng()};
}

// One metric's mean against another's, a marker per point with the y interval, one curve per
// combination of the values of every dimension but the first (so a threshold sweep draws one
// curve through its points, ordered by the x metric).
SweepPlotImage plotMetricAgainstMetric(const SweepResults& results, const std::string& x_metric,
                                       const std::string& y_metric) {
  const SweepPlan& plan = *results.plan;
  PlotAxes axes;
  axes.title = y_metric + " against " + x_metric + ": means, 95 % CI of y";
  axes.x_label = metricLabel(x_metric);
  axes.y_label = metricLabel(y_metric);
  std::vector<std::string> curve_order;
  std::map<std::string, std::vector<std::pair<double, size_t>>> curves;  // (x, point)
  for (size_t point = 0; point < plan.points.size(); ++point) {
    const PointSummary* x = results.summary(point, x_metric);
    const PointSummary* y = results.summary(point, y_metric);
    if (!x || !y || x->stats.n == 0 || y->stats.n == 0) continue;
    const std::string key = plan.parameters.empty() ? "" : curveKey(plan, point, 0);
    if (!curves.count(key)) curve_order.push_back(key);
    curves[key].emplace_back(x->stats.mean, point);
  }
  LinePlot plot(axes);
  for (const std::string& key : curve_order) {
    std::vector<std::pair<double, size_t>> ordered = curves[key];
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    PlotSeries series;
    series.label = key;
    for (const auto& [x, point] : ordered) {
      const SampleSummary& y = results.summary(point, y_metric)->stats;
      series.x.push_back(x);
      addMean(series, y);
    }
    plot.add(series);
  }
  return {"plots/" + fileSafe(y_metric) + "__vs__" + fileSafe(x_metric) + ".png", y_metric,
          x_metric, plot.renderPng()};
}

// The versions recorded by the finished runs (normally one).
std::string runVersions(const SweepResults& results, const SweepLayout& layout) {
  std::vector<std::string> seen;
  for (const RunRecord& r : results.records) {
    if (r.state != RunState::kFinished) continue;
    try {
      const auto j =
          nlohmann::ordered_json::parse(core::readFile(layout.runDir(r.run->id) + "/run.json"));
      const std::string v = j.at("versions").dump();
      if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
    } catch (const nlohmann::json::exception&) {
    } catch (const core::IoError&) {
    }
  }
  std::string text;
  for (const std::string& v : seen) text += v + "\n";
  return text;
}

std::vector<std::vector<std::string>> summaryRows(const SweepResults& results) {
  const SweepPlan& plan = *results.plan;
  std::vector<std::vector<std::string>> rows;
  for (const PointSummary& s : results.summaries) {
    std::vector<std::string> row = {std::to_string(s.point)};
    for (const std::string& v : plan.points[s.point]) row.push_back(v);
    row.push_back(s.metric);
    row.push_back(std::to_string(s.stats.n));
    char buf[64];
    for (double v : {s.stats.mean, s.stats.std, s.stats.median, s.stats.min, s.stats.max}) {
      std::snprintf(buf, sizeof buf, "%.4g", v);
      row.push_back(std::isnan(v) ? "" : buf);
    }
    std::snprintf(buf, sizeof buf, "[%.4g, %.4g]", s.stats.ci95_low, s.stats.ci95_high);
    row.push_back(std::isnan(s.stats.ci95_low) ? "" : buf);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::vector<SweepPlotImage> sweepPlots(const SweepResults& results) {
  std::vector<SweepPlotImage> plots;
  for (const std::string& metric : results.summarized) {
    for (size_t p = 0; p < results.plan->parameters.size(); ++p) {
      plots.push_back(plotMetric(results, metric, p));
    }
  }
  for (const auto& [x, y] : results.plan->metric_plots) {
    if (std::find(results.summarized.begin(), results.summarized.end(), x) ==
            results.summarized.end() ||
        std::find(results.summarized.begin(), results.summarized.end(), y) ==
            results.summarized.end()) {
      continue;  // no finished run reported one of them
    }
    plots.push_back(plotMetricAgainstMetric(results, x, y));
  }
  return plots;
}

std::string sweepReportHtml(const SweepResults& results, const std::vector<SweepPlotImage>& plots,
                            const std::string& run_versions) {
  const SweepPlan& plan = *results.plan;
  HtmlPage page("slamsim study: " + plan.name);
  page.heading(1, "Study " + plan.name);
  if (!plan.description.empty()) page.paragraph(plan.description);
  page.paragraph("Scenario " + plan.scenario + "; " + std::to_string(plan.points.size()) +
                 " parameter points x " + std::to_string(plan.seeds.size()) +
                 " seeds = " + std::to_string(plan.runs.size()) +
                 " runs: " + std::to_string(results.count(RunState::kFinished)) + " finished, " +
                 std::to_string(results.count(RunState::kFailed)) + " failed, " +
                 std::to_string(results.count(RunState::kMissing)) + " not run.");
  page.heading(2, "Plots");
  for (const SweepPlotImage& plot : plots)
    page.image(plot.png, plot.metric + " against " + plot.parameter);
  page.heading(2, "Summary");
  std::vector<std::string> header = {"point"};
  for (const SweepParameter& p : plan.parameters) header.push_back(p.label());
  for (const char* h : {"metric", "n", "mean", "std", "median", "min", "max", "95 % CI"}) {
    header.push_back(h);
  }
  page.table(header, summaryRows(results));
  std::vector<std::vector<std::string>> failed;
  for (const RunRecord& r : results.records) {
    if (r.state == RunState::kFinished) continue;
    failed.push_back({r.run->id, std::to_string(r.run->point), std::to_string(r.run->seed),
                      r.state == RunState::kFailed ? "failed" : "not run",
                      r.state == RunState::kFailed ? std::to_string(r.exit_code) : "", r.message});
  }
  if (!failed.empty()) {
    page.heading(2, "Runs without results");
    page.table({"run", "point", "seed", "status", "exit code", "message"}, failed);
  }
  page.heading(2, "Every run");
  page.beginDetails("results.csv (" + std::to_string(results.records.size()) + " rows)");
  page.preformatted(resultsCsv(results));
  page.endDetails();
  page.heading(2, "Study file");
  page.paragraph(plan.source);
  page.preformatted(plan.study_text);
  page.heading(2, "Versions");
  page.paragraph("This report: " + versionsJson().dump());
  page.paragraph("The runs:");
  page.preformatted(run_versions.empty() ? "(no finished run)" : run_versions);
  return page.html();
}

SweepResults writeSweepOutputs(const SweepPlan& plan, const SweepLayout& layout) {
  SweepResults results = collectResults(plan, layout);
  core::writeFileAtomically(layout.dir + "/results.csv", resultsCsv(results));
  core::writeFileAtomically(layout.dir + "/summary.csv", summaryCsv(results));
  const std::vector<SweepPlotImage> plots = sweepPlots(results);
  fs::create_directories(layout.dir + "/plots");
  for (const SweepPlotImage& plot : plots) {
    core::writeFileAtomically(layout.dir + "/" + plot.file, plot.png);
  }
  core::writeFileAtomically(layout.dir + "/report.html",
                            sweepReportHtml(results, plots, runVersions(results, layout)));
  return results;
}

}  // namespace slamsim::harness

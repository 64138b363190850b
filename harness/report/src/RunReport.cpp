#include "harness/report/RunReport.h"

#include <cctype>

#include "harness/report/HtmlPage.h"
#include "harness/report/LinePlot.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::harness {
namespace {

PlotSeries pathSeries(const std::string& label, const std::vector<core::StampedPose3>& poses) {
  PlotSeries s;
  s.label = label;
  s.markers = false;
  for (const core::StampedPose3& p : poses) {
    s.x.push_back(p.position.x());
    s.y.push_back(p.position.y());
  }
  return s;
}

PlotSeries errorSeries(const std::string& label, const std::vector<core::StampedPose3>& truth,
                       const std::vector<core::StampedPose3>& estimate) {
  PlotSeries s;
  s.label = label;
  s.markers = false;
  for (const auto& [t, e] : positionErrorOverTime(truth, estimate)) {
    s.x.push_back(t);
    s.y.push_back(e);
  }
  return s;
}

std::string trajectoryPlot(const RunReportInput& in) {
  PlotAxes axes;
  axes.title = "Trajectory";
  axes.x_label = "x (m)";
  axes.y_label = "y (m)";
  axes.equal_aspect = true;
  LinePlot plot(axes);
  if (!in.ground_truth.empty()) plot.add(pathSeries("ground truth", in.ground_truth));
  if (!in.estimate.empty()) plot.add(pathSeries("estimate (final)", in.estimate));
  if (!in.estimate_online.empty()) plot.add(pathSeries("estimate (online)", in.estimate_online));
  return plot.renderPng(800, 640);
}

std::string errorPlot(const RunReportInput& in) {
  PlotAxes axes;
  axes.title = "Position error in the plane against ground truth";
  axes.x_label = "time (s)";
  axes.y_label = "position error (m)";
  axes.y_from_zero = true;
  LinePlot plot(axes);
  plot.add(errorSeries("final trajectory", in.ground_truth, in.estimate));
  plot.add(errorSeries("online poses", in.ground_truth, in.estimate_online));
  return plot.renderPng(800, 400);
}

void flatten(const nlohmann::ordered_json& node, const std::string& prefix,
             std::vector<std::vector<std::string>>& rows) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, key, rows);
    } else {
      rows.push_back({key, it->is_string() ? it->get<std::string>() : it->dump()});
    }
  }
}

}  // namespace

std::vector<std::pair<double, double>> positionErrorOverTime(
    const std::vector<core::StampedPose3>& ground_truth,
    const std::vector<core::StampedPose3>& estimate) {
  std::vector<std::pair<double, double>> errors;
  for (const core::StampedPose3& e : estimate) {
    const std::optional<core::StampedPose3> truth = core::interpolate(ground_truth, e.time);
    // In the plane: planar pipelines estimate z = 0, the base stands above the floor.
    if (truth) errors.emplace_back(e.time, (e.position - truth->position).head<2>().norm());
  }
  return errors;
}

std::string runReportHtml(const RunReportInput& in) {
  HtmlPage page("slamsim " + in.command + ": " + in.title);
  std::string command = in.command;
  if (!command.empty()) command[0] = static_cast<char>(std::toupper(command[0]));
  page.heading(1, command + " " + in.title);
  if (!in.summary.empty()) {
    page.paragraph(in.summary);
  } else if (in.run.contains("scenario")) {
    page.paragraph("Scenario " + in.run["scenario"].get<std::string>() + ", seed " +
                   in.run["seed"].dump());
  }
  page.heading(2, "Trajectory");
  page.image(trajectoryPlot(in), in.ground_truth.empty() ? "trajectory: estimate"
                                                         : "trajectory: ground truth and estimate");
  if (!in.estimate.empty() && !in.ground_truth.empty()) {
    page.heading(2, "Error over time");
    page.image(errorPlot(in), "position error over time");
  }
  if (!in.overlay_png.empty()) {
    page.heading(2, "Map over the floor plan");
    page.image(in.overlay_png, "estimated map over the ground-truth floor plan");
  } else if (!in.map_png.empty()) {
    page.heading(2, "Map");
    page.image(in.map_png, "estimated map");
  }
  page.heading(2, "Metrics");
  std::vector<std::vector<std::string>> rows;
  flatten(in.metrics, "", rows);
  page.table({"metric", "value"}, rows);
  if (!in.run.is_null()) {
    page.heading(2, "Configuration (run.json)");
    page.preformatted(in.run.dump(2));
  }
  return page.html();
}

}  // namespace slamsim::harness

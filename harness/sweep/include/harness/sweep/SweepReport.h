#pragma once

#include <string>
#include <vector>

#include "harness/sweep/SweepResults.h"

namespace slamsim::harness {

// One PNG plot of a sweep: a metric against a varied parameter, mean and 95 % confidence
// interval per point, one curve for each combination of the other dimensions' values (one per
// pipeline when the pipeline varies).
struct SweepPlotImage {
  std::string file;  // under DIR/plots/
  std::string metric;
  std::string parameter;
  std::string png;
};

std::vector<SweepPlotImage> sweepPlots(const SweepResults& results);

// report.html: the plots, the summary, failures, every run, the study file and the versions of
// this binary and of the runs. Self-contained (the plots are embedded).
std::string sweepReportHtml(const SweepResults& results, const std::vector<SweepPlotImage>& plots,
                            const std::string& run_versions);

// Writes results.csv, summary.csv, plots/*.png and report.html into the sweep's DIR, each
// atomically. Returns the results they were made from.
SweepResults writeSweepOutputs(const SweepPlan& plan, const SweepLayout& layout);

}  // namespace slamsim::harness

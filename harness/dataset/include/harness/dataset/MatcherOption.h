#pragma once

#include <string>
#include <vector>

#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {

// `slamsim dataset --matcher`: one option for the scan matcher of every pipeline that has one,
// wherever the pipeline keeps that setting (lidar_odom: `matcher`, graph: `front_end.matcher`).
// The setting is the one named `matcher` among the pipeline's slam: keys, found in the echo of
// its defaults, so a pipeline that gains one needs no change here.

// The --set override that picks `matcher` for `entry` ("front_end.matcher=icp" for graph).
// Throws config::ConfigError for a pipeline without such a setting, naming those with one.
std::string matcherOverride(const core::PipelineEntry& entry, const std::string& matcher);

// The registered pipelines that have a scan-matcher setting, in registration order.
std::vector<std::string> pipelinesWithMatcher();

}  // namespace slamsim::harness

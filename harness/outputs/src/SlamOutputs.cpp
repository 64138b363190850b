#include "harness/outputs/SlamOutputs.h"

#include "harness/outputs/ProcessUsage.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapImage.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/TumTrajectory.h"

namespace slamsim::harness {

std::string writeSlamOutputs(const std::string& dir, const SlamOutputs& outputs) {
  core::writeTum(dir + "/estimate.tum", outputs.estimate);
  core::writeTum(dir + "/estimate_online.tum", outputs.estimate_online);
  std::string overlay;
  if (outputs.map) {
    core::writeMapServer(dir + "/map", *outputs.map);
    core::writeFileAtomically(dir + "/map.png", core::encodeMapPng(*outputs.map));
    if (outputs.floor_plan) {
      overlay = core::encodeOverlayPng(*outputs.map, *outputs.floor_plan);
      core::writeFileAtomically(dir + "/overlay.png", overlay);
    }
  }
  if (!outputs.map_cloud.empty()) {
    core::writeFileAtomically(dir + "/map.pcd", core::encodePcdPoints(outputs.map_cloud));
  }
  for (const core::PipelineFile& f : outputs.files) {
    core::writeFileAtomically(dir + "/" + f.name, f.content);
  }
  return overlay;
}

nlohmann::ordered_json countersJson(const std::vector<core::PipelineCounter>& counters) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const core::PipelineCounter& c : counters) {
    if (!c.timing) j[c.name] = c.value;
  }
  return j;
}

nlohmann::ordered_json timingJson(double wall_time, std::optional<double> data_duration,
                                  const std::vector<core::PipelineCounter>& counters,
                                  const std::string& prefix) {
  nlohmann::ordered_json j = {{"wall_time_s", wall_time}};
  if (data_duration) j["real_time_factor"] = wall_time > 0.0 ? *data_duration / wall_time : 0.0;
  const ProcessUsage usage = ProcessUsage::now();
  j["cpu_time_s"] = usage.cpu_time_s;
  j["peak_rss_mb"] = usage.peak_rss_mb;
  for (const core::PipelineCounter& c : counters) {
    if (c.timing) j[prefix + c.name] = c.value;
  }
  return j;
}

}  // namespace slamsim::harness

#include "harness/faults/FaultReport.h"

#include <algorithm>
#include <cmath>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::harness {
namespace {

FaultOutcome::Windows windowsOf(const Fault& f, const std::vector<core::PosePair>& pairs) {
  return {windowErrors(pairs, std::max(0.0, f.start - f.settle), f.start),
          windowErrors(pairs, f.start, f.end), windowErrors(pairs, f.end, f.end + f.settle)};
}

nlohmann::ordered_json errorsJson(const WindowErrors& e) {
  return {{"poses", e.poses},
          {"position_rmse_m", e.position_rmse},
          {"position_max_m", e.position_max},
          {"yaw_rmse_rad", e.yaw_rmse}};
}

nlohmann::ordered_json windowsJson(const FaultOutcome::Windows& w) {
  return {{"before", errorsJson(w.before)},
          {"during", errorsJson(w.during)},
          {"after", errorsJson(w.after)}};
}

}  // namespace

WindowErrors windowErrors(const std::vector<core::PosePair>& pairs, double from, double to) {
  WindowErrors e;
  double position_sq = 0.0;
  double yaw_sq = 0.0;
  for (const core::PosePair& p : pairs) {
    if (p.time < from || p.time >= to) continue;
    const double d = std::hypot(p.estimate.x - p.truth.x, p.estimate.y - p.truth.y);
    const double yaw = core::normalizeAngle(p.estimate.yaw - p.truth.yaw);
    ++e.poses;
    position_sq += d * d;
    yaw_sq += yaw * yaw;
    e.position_max = std::max(e.position_max, d);
  }
  if (e.poses > 0) {
    e.position_rmse = std::sqrt(position_sq / static_cast<double>(e.poses));
    e.yaw_rmse = std::sqrt(yaw_sq / static_cast<double>(e.poses));
  }
  return e;
}

nlohmann::ordered_json FaultOutcome::toJson() const {
  nlohmann::ordered_json j;
  j["type"] = fault.typeName();
  j["start_s"] = fault.start;
  j["end_s"] = fault.end;
  j["settle_s"] = fault.settle;
  j["affected_messages"] = affected;
  if (fault.isOdometry()) {
    j["largest_jump_m"] = largest_jump.translation;
    j["largest_jump_rad"] = largest_jump.rotation;
  }
  if (final_estimate) j["slam"] = windowsJson(*final_estimate);
  if (online_estimate) j["slam_online"] = windowsJson(*online_estimate);
  return j;
}

std::vector<FaultOutcome> assessFaults(const FaultPlan& plan,
                                       const std::vector<std::int64_t>& affected,
                                       const std::vector<OdometryStep>& largest_jumps,
                                       const std::vector<core::PosePair>* final_pairs,
                                       const std::vector<core::PosePair>* online_pairs) {
  std::vector<FaultOutcome> out;
  for (size_t i = 0; i < plan.faults.size(); ++i) {
    FaultOutcome o;
    o.fault = plan.faults[i];
    o.affected = i < affected.size() ? affected[i] : 0;
    if (i < largest_jumps.size()) o.largest_jump = largest_jumps[i];
    if (final_pairs) o.final_estimate = windowsOf(o.fault, *final_pairs);
    if (online_pairs) o.online_estimate = windowsOf(o.fault, *online_pairs);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace slamsim::harness

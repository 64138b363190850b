#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "harness/faults/FaultInjector.h"
#include "harness/faults/FaultPlan.h"
#include "slam_core/eval/TrajectoryMetrics.h"

namespace slamsim::harness {

// Position and heading error of the estimates inside one time window, in the shared start
// frame (no alignment, like ate_rmse), so the windows of one run compare directly.
struct WindowErrors {
  size_t poses = 0;
  double position_rmse = 0.0;  // m
  double position_max = 0.0;   // m
  double yaw_rmse = 0.0;       // rad
};

// The estimates of [from, to).
WindowErrors windowErrors(const std::vector<core::PosePair>& pairs, double from, double to);

// What one fault did and what SLAM made of it: the error before it (the `settle` seconds
// before its start), during it, and in the `settle` seconds after it ended (the recovery).
struct FaultOutcome {
  Fault fault;
  std::int64_t affected = 0;  // messages changed, delayed or lost
  OdometryStep largest_jump;  // odometry faults: the largest step they made the odometry take
  struct Windows {
    WindowErrors before, during, after;
  };
  std::optional<Windows> final_estimate;  // with a SLAM pipeline
  std::optional<Windows> online_estimate;

  nlohmann::ordered_json toJson() const;
};

// One outcome per fault of `plan` (`affected` and `largest_jumps` in its order, as the
// FaultInjector counts them); the windows only when there are estimates.
std::vector<FaultOutcome> assessFaults(const FaultPlan& plan,
                                       const std::vector<std::int64_t>& affected,
                                       const std::vector<OdometryStep>& largest_jumps,
                                       const std::vector<core::PosePair>* final_pairs,
                                       const std::vector<core::PosePair>* online_pairs);

}  // namespace slamsim::harness

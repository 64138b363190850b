#include "harness/scenario/RouteSection.h"

#include <string>
#include <vector>

namespace slamsim::harness {

void RouteSection::validate(const config::ConfigNode& route) const {
  if (spec.laps > 1 && !spec.closed) route.fail("laps", "more than one lap needs closed: true");
  if (spec.fixed_yaw && spec.heading != sim::HeadingMode::kFixed) {
    route.fail("fixed_yaw", "only applies with heading: fixed");
  }
  if (spec.checkpoints.empty()) return;
  // The items again, for the place of a waypoint index that is out of range.
  const std::vector<config::ConfigNode> items = route.requireSectionList("checkpoints");
  const config::Range indices =
      config::Range::closed(0.0, static_cast<double>(spec.waypoints.size()) - 1.0);
  for (size_t i = 0; i < spec.checkpoints.size(); ++i) {
    const int waypoint = spec.checkpoints[i].waypoint;
    if (!indices.contains(waypoint)) {
      items[i].fail("waypoint", indices.describe() + ", got " + config::formatNumber(waypoint));
    }
  }
}

}  // namespace slamsim::harness

#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <utility>

namespace slamsim::harness {

// Messages on their way to the SLAM pipeline, delivered in order of arrival time (ties in the
// order they were sent), so a delayed stream reaches the pipeline late and possibly after
// messages of other streams measured later, exactly as the same seed makes it every time.
class DeliveryQueue {
 public:
  // Delivers now when `arrival` is not later than `now`, else holds the message.
  void send(double now, double arrival, std::function<void()> deliver);
  // Delivers every held message whose arrival time has come (`now` is the step's time).
  void release(double now);
  size_t pending() const { return held_.size(); }

 private:
  std::map<std::pair<double, std::uint64_t>, std::function<void()>> held_;
  std::uint64_t sent_ = 0;
};

}  // namespace slamsim::harness

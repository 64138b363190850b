#include "harness/faults/DeliveryQueue.h"

namespace slamsim::harness {

void DeliveryQueue::send(double now, double arrival, std::function<void()> deliver) {
  if (arrival <= now + 1e-9 && held_.empty()) {
    deliver();
    return;
  }
  held_.emplace(std::make_pair(arrival, sent_++), std::move(deliver));
  release(now);
}

void DeliveryQueue::release(double now) {
  // The step clock and the arrival times are computed differently; 1 ns absorbs the rounding.
  while (!held_.empty() && held_.begin()->first.first <= now + 1e-9) {
    const auto first = held_.begin();
    std::function<void()> deliver = std::move(first->second);
    held_.erase(first);
    deliver();
  }
}

}  // namespace slamsim::harness

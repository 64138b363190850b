#include "sim/LockstepScheduler.h"

#include <algorithm>
#include <cmath>

#include "sim/MujocoModel.h"

namespace slamsim::sim {

LockstepScheduler::LockstepScheduler(double dt)
    : dt_(dt), dt_ns_(static_cast<std::int64_t>(std::llround(dt * 1e9))) {
  if (!(dt > 0.0) || dt_ns_ <= 0) throw SimError("physics time step must be positive");
}

std::int64_t LockstepScheduler::stepsFor(double duration) const {
  return static_cast<std::int64_t>(std::llround(duration * 1e9 / static_cast<double>(dt_ns_)));
}

LockstepScheduler::Event LockstepScheduler::makeEvent(const std::string& name, double rate_hz,
                                                      Callback callback) const {
  if (!(rate_hz > 0.0)) throw SimError(name + ": rate must be positive");
  const double period_ns = 1e9 / rate_hz;
  if (period_ns < static_cast<double>(dt_ns_) * (1.0 - 1e-9)) {
    throw SimError(name + ": rate " + std::to_string(rate_hz) + " Hz is above the physics rate " +
                   std::to_string(1.0 / dt_) + " Hz");
  }
  Event event{name, period_ns, 0, 0, std::move(callback)};
  return event;
}

void LockstepScheduler::advance(Event& event) {
  ++event.next_index;
  // Rounded to whole nanoseconds so that e.g. 16 Hz lands on 62.5 ms exactly.
  event.next_ns = std::llround(static_cast<double>(event.next_index) * event.period_ns);
}

void LockstepScheduler::addController(const std::string& name, double rate_hz, Callback callback) {
  controllers_.push_back(makeEvent(name, rate_hz, std::move(callback)));
}

void LockstepScheduler::addObserver(const std::string& name, double rate_hz, Callback callback) {
  observers_.push_back(makeEvent(name, rate_hz, std::move(callback)));
}

void LockstepScheduler::fireDueObservers() {
  const std::int64_t now_ns = step_ * dt_ns_;
  due_.clear();
  for (size_t k = 0; k < observers_.size(); ++k) {
    if (observers_[k].next_ns <= now_ns) due_.push_back(k);
  }
  // Stable sort keeps registration order among equal sample times.
  std::stable_sort(due_.begin(), due_.end(), [this](size_t a, size_t b) {
    return observers_[a].next_ns < observers_[b].next_ns;
  });
  const double t = timeOfStep(step_);
  for (size_t k : due_) {
    Event& o = observers_[k];
    o.callback(t);
    while (o.next_ns <= now_ns) advance(o);
  }
}

void LockstepScheduler::run(std::int64_t steps, const std::function<void()>& physics_step) {
  // Samples due at t = 0 see the initial state.
  if (step_ == 0) fireDueObservers();
  for (std::int64_t i = 0; i < steps; ++i) {
    const std::int64_t now_ns = step_ * dt_ns_;
    for (Event& c : controllers_) {
      if (c.next_ns <= now_ns) {
        c.callback(timeOfStep(step_));
        while (c.next_ns <= now_ns) advance(c);
      }
    }
    physics_step();
    ++step_;
    fireDueObservers();
  }
}

}  // namespace slamsim::sim

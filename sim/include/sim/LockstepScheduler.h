#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace slamsim::sim {

// The single loop that owns simulated time. Time is an integer count of physics steps, so
// event times never drift with floating-point accumulation.
//
// One step k (state at t_k = k*dt goes to t_{k+1}):
//   1. every controller whose next tick is <= t_k runs, in registration order
//      (its command is held until its next tick);
//   2. the physics step;
//   3. every observer (sensor, SLAM) whose next sample time is <= t_{k+1} runs, ordered by
//      (sample time, registration order), and sees the state at t_{k+1}.
// A periodic event samples at n/rate for n = 0, 1, 2...; rates above 1/dt are rejected.
// Observers due at t = 0 run once on the initial state before the first step.
class LockstepScheduler {
 public:
  using Callback = std::function<void(double time)>;

  explicit LockstepScheduler(double dt);

  void addController(const std::string& name, double rate_hz, Callback callback);
  void addObserver(const std::string& name, double rate_hz, Callback callback);

  // Advances `steps` physics steps, calling `physics_step` once per step.
  void run(std::int64_t steps, const std::function<void()>& physics_step);

  std::int64_t stepCount() const { return step_; }
  double time() const { return timeOfStep(step_); }
  double dt() const { return dt_; }
  double timeOfStep(std::int64_t step) const { return static_cast<double>(step) * dt_; }
  // Steps needed to cover `duration` seconds (rounded to the nearest step).
  std::int64_t stepsFor(double duration) const;

 private:
  struct Event {
    std::string name;
    double period_ns;
    std::int64_t next_index = 0;
    std::int64_t next_ns = 0;
    Callback callback;
  };
  Event makeEvent(const std::string& name, double rate_hz, Callback callback) const;
  static void advance(Event& event);
  void fireDueObservers();

  double dt_;
  std::int64_t dt_ns_;
  std::int64_t step_ = 0;
  std::vector<Event> controllers_;
  std::vector<Event> observers_;
  std::vector<size_t> due_;  // scratch list of observer indices, reused each step
};

}  // namespace slamsim::sim

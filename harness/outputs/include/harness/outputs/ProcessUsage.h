#pragma once

namespace slamsim::harness {

// What this process has used so far (getrusage): CPU seconds, user and system, of all its
// threads; and its peak resident memory. Reported in metrics.json's timing block only, since
// neither is deterministic.
struct ProcessUsage {
  double cpu_time_s = 0.0;
  double peak_rss_mb = 0.0;

  static ProcessUsage now();
};

}  // namespace slamsim::harness

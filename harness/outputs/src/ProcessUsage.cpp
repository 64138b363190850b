#include "harness/outputs/ProcessUsage.h"

#include <sys/resource.h>

namespace slamsim::harness {

ProcessUsage ProcessUsage::now() {
  rusage usage{};
  ProcessUsage out;
  if (getrusage(RUSAGE_SELF, &usage) != 0) return out;
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  out.cpu_time_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  out.peak_rss_mb = usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
  return out;
}

}  // namespace slamsim::harness

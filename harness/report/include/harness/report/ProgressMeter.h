#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace slamsim::harness {

// Progress of a long job on stderr, with the time left estimated from the rate so far. On a
// terminal one line redrawn in place, with a bar; otherwise (CI logs, files, sweep workers)
// plain lines, at most one per `plain_step` of the total (0: one per update) so a log is not
// flooded. Reads the
// wall clock, which is right for a display and never feeds back into a result.
class ProgressMeter {
 public:
  ProgressMeter(std::FILE* out, bool terminal, double plain_step = 0.1);

  // `done` of `total` units so far; `baseline` units were done before this job started (a
  // resumed sweep's finished runs) and do not count towards the rate. `detail` follows the
  // figures ("12.3x real time", "2 failed").
  void update(double done, double total, const std::string& detail, double baseline = 0.0);
  // A line of its own (a finished run, a failure), kept above the redrawn bar on a terminal.
  void message(const std::string& line);
  // Ends the redrawn line on a terminal.
  void finish();

  // "1:02:03", "4:05", "12 s": how long is left at the current rate.
  static std::string formatDuration(double seconds);

 private:
  double elapsed() const;
  std::string etaText(double done, double total, double baseline) const;

  std::FILE* out_;
  bool terminal_;
  double plain_step_;
  double next_plain_ = 0.0;
  bool drawn_ = false;
  std::string last_line_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace slamsim::harness

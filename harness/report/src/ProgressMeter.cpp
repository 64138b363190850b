#include "harness/report/ProgressMeter.h"

#include <algorithm>
#include <cmath>

namespace slamsim::harness {
namespace {

constexpr int kBarWidth = 24;

std::string bar(double fraction) {
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kBarWidth));
  return "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "]";
}

std::string formatAmount(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) < 1e12) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  }
  return buf;
}

}  // namespace

ProgressMeter::ProgressMeter(std::FILE* out, bool terminal, double plain_step)
    : out_(out),
      terminal_(terminal),
      plain_step_(plain_step),
      start_(std::chrono::steady_clock::now()) {}

double ProgressMeter::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ProgressMeter::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long total = std::lround(seconds);
  char buf[32];
  if (total < 60) {
    std::snprintf(buf, sizeof buf, "%ld s", total);
  } else if (total < 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  }
  return buf;
}

std::string ProgressMeter::etaText(double done, double total, double baseline) const {
  const double new_work = done - baseline;
  if (new_work <= 0.0) return "ETA ?";
  const double rate = new_work / std::max(elapsed(), 1e-9);
  return "ETA " + formatDuration((total - done) / rate);
}

void ProgressMeter::update(double done, double total, const std::string& detail, double baseline) {
  const double fraction = total > 0.0 ? done / total : 1.0;
  const std::string figures = formatAmount(done) + "/" + formatAmount(total) +
                              (detail.empty() ? "" : " " + detail) + ", elapsed " +
                              formatDuration(elapsed()) + ", " + etaText(done, total, baseline);
  if (terminal_) {
    last_line_ = bar(fraction) + " " + figures;
    std::fprintf(out_, "\r%s\033[K", last_line_.c_str());
    drawn_ = true;
  } else {
    if (fraction + 1e-9 < next_plain_ && fraction < 1.0) return;
    std::fprintf(out_, "progress: %s (%.0f %%)\n", figures.c_str(), 100.0 * fraction);
    if (plain_step_ > 0.0) {
      while (next_plain_ <= fraction + 1e-9) next_plain_ += plain_step_;
    }
  }
  std::fflush(out_);
}

void ProgressMeter::message(const std::string& line) {
  if (terminal_ && drawn_) {
    std::fprintf(out_, "\r\033[K%s\n%s", line.c_str(), last_line_.c_str());
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void ProgressMeter::finish() {
  if (terminal_ && drawn_) std::fprintf(out_, "\n");
  drawn_ = false;
  std::fflush(out_);
}

}  // namespace slamsim::harness

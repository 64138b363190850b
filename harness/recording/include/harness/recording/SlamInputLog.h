#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "harness/recording/SlamInputSink.h"

namespace slamsim::harness {

// sensors/slam_inputs.bin: every call a run made to its SLAM side (SlamInputSink), in order,
// with every number exactly as it was (doubles and floats as stored in memory, little-endian),
// so that `slamsim replay` hands a pipeline the very same messages as the live run. One header
// line "slamsim slam inputs 1\n", then records: a tag byte and the fields (docs/RECORDING.md).
// A message's record is its kind's log tag, the fields its type lists (`fields()`), then the
// truths its kind is scored against (TruthShape).
class SlamInputLogWriter : public SlamInputSink {
 public:
  // Throws core::IoError when the file cannot be created.
  explicit SlamInputLogWriter(const std::string& path);
  ~SlamInputLogWriter() override;
  SlamInputLogWriter(const SlamInputLogWriter&) = delete;
  SlamInputLogWriter& operator=(const SlamInputLogWriter&) = delete;

  void start3d(const Eigen::Isometry3d& base_at_start) override;
  void scanTruth(double start, const core::Pose2& at_start, double end,
                 const core::Pose2& at_end) override;
  void message(const core::SlamMessage& message, const MessageTruth& truth) override;

  // Flushes and closes; throws core::IoError when a write failed.
  void close();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

// What a recording holds, counted while it is read: its messages of each kind.
struct SlamInputCounts {
  std::array<std::int64_t, core::kMessageKindCount> messages{};

  std::int64_t of(core::MessageKind kind) const { return messages[static_cast<size_t>(kind)]; }
};

// A recording, read from its file once: checked and counted on loading (what a replay can
// offer is known before any pipeline is built), then fed to a sink record by record.
class SlamInputLog {
 public:
  // Throws core::IoError naming the file and the record when it is not such a log, or a
  // record is cut short or malformed.
  static SlamInputLog load(const std::string& path);

  const SlamInputCounts& counts() const { return counts_; }
  // Feeds every record to `sink`, in order.
  void replay(SlamInputSink& sink) const;

 private:
  std::string path_;
  std::vector<char> bytes_;
  SlamInputCounts counts_;
};

}  // namespace slamsim::harness

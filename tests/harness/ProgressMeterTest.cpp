// Progress display: duration text, plain lines rationed to one per step for logs, an in-place
// line on a terminal, and messages that are never torn. The meter reads the wall clock, so only
// the parts that do not depend on it are checked (the ETA only for its presence).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/report/ProgressMeter.h"

namespace slamsim::harness {
namespace {

// A FILE* writing into memory, read back as text.
class MemoryFile {
 public:
  MemoryFile() : file_(::open_memstream(&buffer_, &size_)) {
    if (file_ == nullptr) throw std::runtime_error("open_memstream failed");
  }
  ~MemoryFile() {
    std::fclose(file_);
    std::free(buffer_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  std::FILE* file() { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  std::FILE* file_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ProgressMeterTest, FormatDuration) {
  EXPECT_EQ(ProgressMeter::formatDuration(0.0), "0 s");
  EXPECT_EQ(ProgressMeter::formatDuration(12.0), "12 s");
  EXPECT_EQ(ProgressMeter::formatDuration(12.4), "12 s");
  EXPECT_EQ(ProgressMeter::formatDuration(245.0), "4:05");
  EXPECT_EQ(ProgressMeter::formatDuration(3723.0), "1:02:03");
  EXPECT_EQ(ProgressMeter::formatDuration(36000.0), "10:00:00");
  // Rounding happens before the choice of format: 59.6 s is a minute, not "60 s".
  EXPECT_EQ(ProgressMeter::formatDuration(59.6), "1:00");
  EXPECT_EQ(ProgressMeter::formatDuration(3599.7), "1:00:00");
}

TEST(ProgressMeterTest, FormatDurationOfNoEstimateIsAQuestionMark) {
  // No rate yet (inf, NaN) or a clock gone backwards: say so instead of printing nonsense.
  EXPECT_EQ(ProgressMeter::formatDuration(-1.0), "?");
  EXPECT_EQ(ProgressMeter::formatDuration(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(ProgressMeter::formatDuration(std::numeric_limits<double>::quiet_NaN()), "?");
}

TEST(ProgressMeterTest, PlainLinesAtMostOnePerStep) {
  MemoryFile out;
  ProgressMeter meter(out.file(), false, 0.25);
  for (int done = 1; done <= 100; ++done) meter.update(done, 100, "2 failed");
  const std::string text = out.text();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\033'), std::string::npos);  // no terminal control codes in a log
  const std::vector<std::string> got = lines(text);
  // The first update, then one at each quarter, the last at 100 %.
  ASSERT_EQ(got.size(), 5u) << text;
  const char* percent[] = {"(1 %)", "(25 %)", "(50 %)", "(75 %)", "(100 %)"};
  const char* figures[] = {"1/100", "25/100", "50/100", "75/100", "100/100"};
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].rfind("progress: ", 0), 0u) << got[i];
    EXPECT_NE(got[i].find(figures[i]), std::string::npos) << got[i];
    EXPECT_NE(got[i].find("2 failed"), std::string::npos) << got[i];
    EXPECT_NE(got[i].find("ETA "), std::string::npos) << got[i];
    EXPECT_EQ(got[i].substr(got[i].size() - std::string(percent[i]).size()), percent[i]) << got[i];
  }
}

TEST(ProgressMeterTest, PlainLinesWithTheDefaultTenthStep) {
  // Steps of 0.1 add up to slightly less or more than the exact tenths; every tenth still prints
  // exactly once.
  MemoryFile out;
  ProgressMeter meter(out.file(), false);
  for (int done = 0; done <= 100; ++done) meter.update(done, 100, "");
  const std::vector<std::string> got = lines(out.text());
  ASSERT_EQ(got.size(), 11u) << out.text();
  for (int i = 0; i <= 10; ++i) {
    EXPECT_NE(got[i].find("(" + std::to_string(10 * i) + " %)"), std::string::npos) << got[i];
  }
}

TEST(ProgressMeterTest, PlainJumpOverSeveralStepsPrintsOneLine) {
  // A burst of finished runs that crosses three steps at once is one line, not three.
  MemoryFile out;
  ProgressMeter meter(out.file(), false, 0.25);
  meter.update(0, 100, "");
  meter.update(80, 100, "");
  meter.update(85, 100, "");
  meter.update(100, 100, "");
  const std::vector<std::string> got = lines(out.text());
  ASSERT_EQ(got.size(), 3u) << out.text();
  EXPECT_NE(got[0].find("(0 %)"), std::string::npos);
  EXPECT_NE(got[1].find("(80 %)"), std::string::npos);
  EXPECT_NE(got[2].find("(100 %)"), std::string::npos);
}

TEST(ProgressMeterTest, PlainStepZeroPrintsEveryUpdate) {
  MemoryFile out;
  ProgressMeter meter(out.file(), false, 0.0);
  for (int done = 1; done <= 7; ++done) meter.update(done, 1000, "");
  const std::vector<std::string> got = lines(out.text());
  ASSERT_EQ(got.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NE(got[i].find(std::to_string(i + 1) + "/1000"), std::string::npos) << got[i];
  }
}

TEST(ProgressMeterTest, NoNewWorkHasNoEstimate) {
  // A resumed sweep whose only progress so far is the runs it found finished has no rate.
  MemoryFile out;
  ProgressMeter meter(out.file(), false, 0.0);
  meter.update(0, 10, "");
  meter.update(4, 10, "", 4.0);
  const std::vector<std::string> got = lines(out.text());
  ASSERT_EQ(got.size(), 2u);
  EXPECT_NE(got[0].find("ETA ?"), std::string::npos) << got[0];
  EXPECT_NE(got[1].find("ETA ?"), std::string::npos) << got[1];
}

TEST(ProgressMeterTest, PlainMessagesAreWholeLines) {
  MemoryFile out;
  ProgressMeter meter(out.file(), false, 0.5);
  meter.update(1, 4, "");
  meter.message("run 0123456789abcdef failed: exit 2");
  meter.update(2, 4, "");
  const std::vector<std::string> got = lines(out.text());
  ASSERT_EQ(got.size(), 3u) << out.text();
  EXPECT_EQ(got[1], "run 0123456789abcdef failed: exit 2");
  EXPECT_EQ(got[0].rfind("progress: ", 0), 0u);
  EXPECT_EQ(got[2].rfind("progress: ", 0), 0u);
  meter.finish();  // nothing to end on a plain stream
  EXPECT_EQ(lines(out.text()).size(), 3u);
}

TEST(ProgressMeterTest, TerminalRedrawsOneLineAndFinishEndsIt) {
  MemoryFile out;
  ProgressMeter meter(out.file(), true);
  meter.update(1, 4, "x");
  meter.update(2, 4, "x");
  meter.update(3, 4, "x");
  std::string text = out.text();
  // Every update redraws in place: a carriage return each, no line ended yet.
  EXPECT_EQ(countOf(text, "\r"), 3u);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_NE(text.find("[############............] 2/4 x"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA "), std::string::npos);
  meter.finish();
  text = out.text();
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(countOf(text, "\n"), 1u);
  meter.finish();  // a second finish adds no empty line
  EXPECT_EQ(countOf(out.text(), "\n"), 1u);
}

TEST(ProgressMeterTest, TerminalMessageIsAWholeLineAboveTheBar) {
  MemoryFile out;
  ProgressMeter meter(out.file(), true);
  meter.update(1, 2, "");
  const size_t before = out.text().size();
  meter.message("run abc finished");
  const std::string after = out.text().substr(before);
  // The bar is cleared, the message gets a line of its own, then the bar is drawn again below.
  const size_t at = after.find("run abc finished\n");
  ASSERT_NE(at, std::string::npos) << after;
  EXPECT_EQ(after.rfind('\r', at), 0u);
  EXPECT_NE(after.find("] 1/2", at), std::string::npos) << after;
  meter.finish();
  EXPECT_EQ(out.text().back(), '\n');
}

TEST(ProgressMeterTest, TerminalMessageBeforeAnyBarIsAPlainLine) {
  MemoryFile out;
  ProgressMeter meter(out.file(), true);
  meter.message("starting 12 runs");
  meter.finish();  // no bar was drawn, so no line to end
  EXPECT_EQ(out.text(), "starting 12 runs\n");
}

}  // namespace
}  // namespace slamsim::harness

// Output staging: a run's folder appears whole or not at all, an existing one is never touched
// without --force, and staging folders of dead runs are swept away. Needs slam_core only.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "config/ConfigNode.h"
#include "harness/outputs/OutputStaging.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace {

namespace fs = std::filesystem;

// A fresh parent directory per test: staging sweeps the output's parent, which must hold
// nothing but what the test puts there.
class OutputStagingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "/output_staging_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    parent_ = pattern;
    out_ = parent_ + "/out";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(parent_, ec);
  }

  // Names in the parent directory, sorted.
  std::set<std::string> parentEntries() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(parent_)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  static void writeText(const std::string& path, const std::string& text) {
    core::writeFileAtomically(path, text);
  }

  std::string stagingName() const { return "out.partial-" + std::to_string(::getpid()); }

  std::string parent_;
  std::string out_;
};

// A process id that belonged to a process which has exited and been reaped.
pid_t deadProcessId() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_F(OutputStagingTest, StagingFolderIsCreatedEmptyBesideTheOutput) {
  OutputStaging staging(out_);
  EXPECT_EQ(fs::path(staging.path()).parent_path(), fs::path(parent_));
  EXPECT_EQ(fs::path(staging.path()).filename(), stagingName());
  EXPECT_TRUE(fs::is_directory(staging.path()));
  EXPECT_TRUE(fs::is_empty(staging.path()));
  EXPECT_FALSE(fs::exists(out_)) << "nothing appears at the output before commit";
}

TEST_F(OutputStagingTest, TrailingSlashesDoNotMoveTheStagingFolderInside) {
  OutputStaging staging(out_ + "//");
  EXPECT_EQ(fs::path(staging.path()).parent_path(), fs::path(parent_));
  EXPECT_EQ(fs::path(staging.path()).filename(), stagingName());
}

TEST_F(OutputStagingTest, CommitMovesTheStagedFolderIntoPlace) {
  {
    OutputStaging staging(out_);
    fs::create_directories(staging.path() + "/sensors");
    writeText(staging.path() + "/run.json", "{}\n");
    writeText(staging.path() + "/sensors/imu.csv", "t\n");
    staging.commit();
  }
  EXPECT_EQ(core::readFile(out_ + "/run.json"), "{}\n");
  EXPECT_EQ(core::readFile(out_ + "/sensors/imu.csv"), "t\n");
  EXPECT_EQ(parentEntries(), std::set<std::string>{"out"}) << "no staging folder left";
}

TEST_F(OutputStagingTest, RunThatNeverCommitsLeavesNothingBehind) {
  {
    OutputStaging staging(out_);
    writeText(staging.path() + "/metrics.json", "{\"partial\": true}\n");
  }  // e.g. an exception unwinding out of the run
  EXPECT_TRUE(parentEntries().empty());
}

TEST_F(OutputStagingTest, ExistingOutputIsRefusedBeforeAnyWorkWithoutForce) {
  fs::create_directories(out_);
  writeText(out_ + "/run.json", "previous run\n");
  EXPECT_THROW(OutputStaging staging(out_), config::ConfigError);
  EXPECT_EQ(core::readFile(out_ + "/run.json"), "previous run\n");
  EXPECT_EQ(parentEntries(), std::set<std::string>{"out"}) << "no staging folder was made";
}

TEST_F(OutputStagingTest, ForceReplacesTheOldOutputWhole) {
  fs::create_directories(out_);
  writeText(out_ + "/run.json", "old\n");
  writeText(out_ + "/only_in_old_run.txt", "old\n");
  {
    OutputStaging staging(out_, true);
    EXPECT_EQ(core::readFile(out_ + "/run.json"), "old\n") << "the old output stays until commit";
    writeText(staging.path() + "/run.json", "new\n");
    writeText(staging.path() + "/only_in_new_run.txt", "new\n");
    staging.commit();
  }
  EXPECT_EQ(core::readFile(out_ + "/run.json"), "new\n");
  EXPECT_TRUE(fs::exists(out_ + "/only_in_new_run.txt"));
  EXPECT_FALSE(fs::exists(out_ + "/only_in_old_run.txt")) << "outputs of two runs mixed";
  EXPECT_EQ(parentEntries(), std::set<std::string>{"out"}) << "the old run was not cleaned up";
}

TEST_F(OutputStagingTest, CommitWithoutForceNeverReplacesAnOutputThatAppearedDuringTheRun) {
  OutputStaging staging(out_);
  writeText(staging.path() + "/run.json", "this run\n");
  // Another run into the same folder finished first.
  fs::create_directories(out_);
  writeText(out_ + "/run.json", "other run\n");
  EXPECT_THROW(staging.commit(), core::IoError);
  EXPECT_EQ(core::readFile(out_ + "/run.json"), "other run\n");
}

TEST_F(OutputStagingTest, FailedCommitKeepsTheOldOutputInPlace) {
  fs::create_directories(out_);
  writeText(out_ + "/run.json", "old\n");
  {
    OutputStaging staging(out_, true);
    // The staged folder vanishes (disk trouble, a user's rm): the move into place fails.
    fs::remove_all(staging.path());
    EXPECT_THROW(staging.commit(), core::IoError);
  }
  ASSERT_TRUE(fs::exists(out_ + "/run.json")) << "the old output was not put back";
  EXPECT_EQ(core::readFile(out_ + "/run.json"), "old\n");
  EXPECT_EQ(parentEntries(), std::set<std::string>{"out"}) << "the old output was moved aside";
}

TEST_F(OutputStagingTest, AbandonedStagingOfADeadRunIsRemoved) {
  const std::string abandoned = parent_ + "/out.partial-" + std::to_string(deadProcessId());
  fs::create_directories(abandoned + "/sensors");
  writeText(abandoned + "/sensors/imu.csv", "t\n");
  OutputStaging staging(out_);
  EXPECT_FALSE(fs::exists(abandoned));
  EXPECT_EQ(parentEntries(), std::set<std::string>{stagingName()});
}

TEST_F(OutputStagingTest, StagingOfALiveRunAndUnrelatedFoldersAreKept) {
  const std::string dead = std::to_string(deadProcessId());
  const std::set<std::string> kept = {
      "out.partial-" + std::to_string(::getppid()),  // a run that is still going
      "outer.partial-" + dead,                       // staging of another output folder
      "out.partial-" + dead + "x",                   // not a process id
      "out.partial-",
      "out.old",
  };
  for (const std::string& name : kept) fs::create_directories(parent_ + "/" + name);
  OutputStaging staging(out_);
  std::set<std::string> expected = kept;
  expected.insert(stagingName());
  EXPECT_EQ(parentEntries(), expected);
}

TEST_F(OutputStagingTest, StagingNameWithAnImpossibleProcessIdDoesNotStopTheRun) {
  fs::create_directories(parent_ + "/out.partial-99999999999999999999999");
  EXPECT_NO_THROW(OutputStaging staging(out_));
}

}  // namespace
}  // namespace slamsim::harness

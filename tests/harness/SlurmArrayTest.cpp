// Slurm job-array scripts for sweeps: words are quoted so bash reads them back exactly, the
// script has the array range, the per-task shard and the environment, bash accepts its syntax,
// and run with a stand-in executable it passes exactly the intended arguments. Needs bash.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/sweep/SlurmArray.h"

namespace slamsim::harness {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  std::string output;  // stdout only
  int exit_code = -1;
};

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) result.output.append(buf, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// What bash makes of `printf %s <quoted>`: the word back when the quoting is right. The command
// travels in the environment so only bash, not the /bin/sh of popen, parses it.
std::string bashPrintf(const std::string& quoted) {
  ::setenv("SLURM_ARRAY_TEST_COMMAND", ("printf %s " + quoted).c_str(), 1);
  const CommandResult r = runCommand("bash -c \"$SLURM_ARRAY_TEST_COMMAND\"");
  ::unsetenv("SLURM_ARRAY_TEST_COMMAND");
  EXPECT_EQ(r.exit_code, 0) << quoted;
  return r.output;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

class SlurmArrayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "/slurm_array_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  SlurmArraySpec spec() const {
    SlurmArraySpec s;
    s.job_name = "lidar_noise";
    s.out_dir = "/scratch/sweeps/lidar_noise";
    s.executable = "/opt/slamsim/bin/slamsim";
    s.resources_root = "/opt/slamsim/share";
    s.sweep_args = {"/opt/slamsim/share/scenarios/studies/lidar_noise.yaml"};
    s.shards = 4;
    s.cpus_per_task = 2;
    s.runs = 30;
    return s;
  }

  std::string dir_;
};

TEST(ShellQuoteTest, PlainWordsStayAsTheyAre) {
  // Paths and --set overrides stay readable in the script.
  EXPECT_EQ(shellQuote("slamsim"), "slamsim");
  EXPECT_EQ(shellQuote("/opt/slam-sim_1.2/bin/slamsim"), "/opt/slam-sim_1.2/bin/slamsim");
  EXPECT_EQ(shellQuote("--seeds"), "--seeds");
  EXPECT_EQ(shellQuote("slam.pipeline=graph"), "slam.pipeline=graph");
}

TEST(ShellQuoteTest, WordsWithSpecialCharactersAreQuoted) {
  // Unquoted, each of these would be split, expanded or globbed by the shell.
  for (const std::string word :
       {"", "two words", "it's", "a*b", "~user", "$HOME", "a;b", "x|y", "tab\there"}) {
    EXPECT_NE(shellQuote(word), word) << word;
  }
}

TEST(ShellQuoteTest, BashReadsQuotedWordsBackExactly) {
  for (const std::string word :
       {"plain", "two words", "it's", "'", "''", "a'b'c", "$HOME `id` $(id) \"q\" \\ !x",
        "line\nbreak", "*.yaml", "~", "sensors.lidar2d.noise={rate: 200, x: 1}", "-n", "%s %d"}) {
    EXPECT_EQ(bashPrintf(shellQuote(word)), word) << "quoted as " << shellQuote(word);
  }
}

TEST(ShellQuoteTest, EmptyWordSurvivesAsAnArgument) {
  // An unquoted empty word vanishes, and printf would print the same nothing for it; count the
  // arguments bash sees instead.
  ::setenv("SLURM_ARRAY_TEST_COMMAND", ("set -- " + shellQuote("") + "; echo $#").c_str(), 1);
  const CommandResult r = runCommand("bash -c \"$SLURM_ARRAY_TEST_COMMAND\"");
  ::unsetenv("SLURM_ARRAY_TEST_COMMAND");
  EXPECT_EQ(r.output, "1\n");
}

TEST_F(SlurmArrayTest, ScriptHasArrayShardOutDirAndRoot) {
  const std::string script = slurmArrayScript(spec());
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  // Task ids 0..N-1, one per shard.
  EXPECT_NE(script.find("\n#SBATCH --array=0-3\n"), std::string::npos);
  EXPECT_NE(script.find("\n#SBATCH --job-name=lidar_noise\n"), std::string::npos);
  EXPECT_NE(script.find("\n#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/4\""), std::string::npos);
  EXPECT_NE(script.find("--out /scratch/sweeps/lidar_noise"), std::string::npos);
  EXPECT_NE(script.find("\nexport SLAMSIM_ROOT=/opt/slamsim/share\n"), std::string::npos);
  EXPECT_NE(script.find("/opt/slamsim/bin/slamsim sweep "
                        "/opt/slamsim/share/scenarios/studies/lidar_noise.yaml"),
            std::string::npos);
  // sbatch only reads #SBATCH lines before the first command.
  EXPECT_LT(script.rfind("#SBATCH"), script.find("\nset "));
}

TEST_F(SlurmArrayTest, OneShardIsAnArrayOfOne) {
  SlurmArraySpec s = spec();
  s.shards = 1;
  const std::string script = slurmArrayScript(s);
  EXPECT_NE(script.find("\n#SBATCH --array=0-0\n"), std::string::npos);
  EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/1\""), std::string::npos);
}

TEST_F(SlurmArrayTest, BashAcceptsTheScriptSyntax) {
  SlurmArraySpec awkward = spec();
  awkward.sweep_args = {"/data/my study's dir/study.yaml", "--vary", "slam.pipeline=graph,ekf"};
  awkward.resources_root = "/data/slamsim root";
  for (const SlurmArraySpec& s : {spec(), awkward}) {
    const std::string path = dir_ + "/sweep.sbatch";
    writeFile(path, slurmArrayScript(s));
    EXPECT_EQ(runCommand("bash -n " + path + " 2>&1").exit_code, 0) << slurmArrayScript(s);
  }
}

TEST_F(SlurmArrayTest, TaskRunsTheExecutableWithItsShard) {
  // A stand-in for slamsim that prints its arguments, one per line, and the root it was given;
  // running the script as task 2 shows what Slurm would run, down to every quoted character.
  const std::string fake = dir_ + "/fake slamsim";
  writeFile(fake, "#!/bin/bash\nprintf '%s\\n' \"ROOT=$SLAMSIM_ROOT\" \"$@\"\n");
  ASSERT_EQ(::chmod(fake.c_str(), 0755), 0);
  SlurmArraySpec s = spec();
  s.executable = fake;
  s.out_dir = dir_ + "/out dir's";
  s.resources_root = dir_ + "/root $HOME";
  s.sweep_args = {"/data/my study.yaml", "--vary", "slam.pipeline=graph,ekf", "--seeds", "3"};
  const std::string path = dir_ + "/sweep.sbatch";
  writeFile(path, slurmArrayScript(s));
  const CommandResult r =
      runCommand("env -u SLURM_CPUS_PER_TASK SLURM_ARRAY_TASK_ID=2 bash " + path + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string expected = "ROOT=" + s.resources_root + "\nsweep\n/data/my study.yaml\n" +
                               "--vary\nslam.pipeline=graph,ekf\n--seeds\n3\n--out\n" + s.out_dir +
                               "\n--shard\n2/4\n--jobs\n1\n";
  EXPECT_EQ(r.output, expected);
}

}  // namespace
}  // namespace slamsim::harness

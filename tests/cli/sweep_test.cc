// `aerl sweep`: a small grid run as a job queue, rerun (finished runs skipped, interrupted ones
// resumed), sharded, refused where a run of another configuration is.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/sweep_fixture.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;
using testing::kRuns;
using testing::slurp;
using testing::sweep_text;
using SweepTest = testing::SweepTest;

TEST_F(SweepTest, RunsEveryJobTwoAtATimeThenSkipsThemAndReports) {
  ASSERT_EQ(aerl({"sweep", file_.string(), "--jobs", "2", "--no-plots"}).code, 0) << log();
  for (const char* run : kRuns) {
    EXPECT_NE(slurp(root_ / run / "state.json").find("finished"), std::string::npos) << run;
    EXPECT_NE(slurp(root_ / run / "train.log").find("files in"), std::string::npos)
        << run << ": its summary";
    EXPECT_NE(log().find(std::string(run) + " finished in"), std::string::npos) << log();
    EXPECT_NE(log().find((root_ / run).string() + ": 0/3000 steps, no evaluation yet"),
              std::string::npos)
        << "its progress lines";
  }
  EXPECT_NE(log().find("4 jobs, 2 at a time, 1 thread each"), std::string::npos) << log();
  EXPECT_NE(log().find("done: 4 finished, 0 skipped, 0 failed, 0 refused, 0 to go"),
            std::string::npos)
      << log();
  EXPECT_TRUE(fs::exists(root_ / "report" / "report.md"));
  const std::string progress = slurp(root_ / kRuns[1] / "progress.csv");
  ASSERT_EQ(aerl({"sweep", file_.string(), "--no-report"}).code, 0) << log();
  EXPECT_NE(log().find("done: 0 finished, 4 skipped"), std::string::npos) << log();
  EXPECT_EQ(slurp(root_ / kRuns[1] / "progress.csv"), progress)
      << "a finished run is not run again";
}

// Two sweeps on one root at once — the same file, then overlapping shards — run each job once:
// every run ends as a sweep alone makes it, with one start in its log.
TEST_F(SweepTest, ConcurrentSweepsOnOneRootRunEachJobOnce) {
  const fs::path alone = dir_ / "alone";
  std::ofstream(dir_ / "alone.yml") << sweep_text(alone);
  ASSERT_EQ(aerl({"sweep", (dir_ / "alone.yml").string(), "--jobs", "2", "--no-report"}).code, 0)
      << log();
  for (const std::vector<std::string>& shards :
       {std::vector<std::string>{}, std::vector<std::string>{"--shard", "0/2"}}) {
    fs::remove_all(root_);
    std::vector<std::string> first{"sweep", file_.string(), "--jobs", "2", "--no-report"};
    std::vector<std::string> second = first;
    first.insert(first.end(), shards.begin(), shards.end());
    ChildProcess a(AERL_BINARY, first, {}, dir_ / "a.log");
    ChildProcess b(AERL_BINARY, second, {}, dir_ / "b.log");
    EXPECT_EQ(a.wait().code, 0) << slurp(dir_ / "a.log");
    EXPECT_EQ(b.wait().code, 0) << slurp(dir_ / "b.log");
    testing::expect_each_run_once_as(root_, alone);
  }
}

TEST_F(SweepTest, AnInterruptedSweepResumesItsRunsWhereTheyStopped) {
  std::ofstream(file_) << sweep_text(root_, 60000);
  {
    ChildProcess sweep(AERL_BINARY, {"sweep", file_.string(), "--jobs", "2", "--no-report"}, {},
                       dir_ / "log.txt");
    while (!fs::exists(root_ / kRuns[0] / "snapshot" / "state.bin"))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sweep.send(SIGINT);
    EXPECT_EQ(sweep.wait().code, 3) << log();
  }
  EXPECT_NE(slurp(root_ / kRuns[0] / "state.json").find("interrupted"), std::string::npos);
  EXPECT_EQ(aerl({"sweep", file_.string(), "--list"}).code, 0);
  EXPECT_NE(log().find(kRuns[0] + std::string("\tto resume")), std::string::npos) << log();
  EXPECT_NE(log().find(kRuns[2] + std::string("\tto start")), std::string::npos) << log();
}

TEST_F(SweepTest, ItsRunsStartEvenOnceARebuildHasReplacedTheProgram) {
  const fs::path program = dir_ / "aerl";
  fs::copy_file(AERL_BINARY, program);
  ChildProcess sweep(program, {"sweep", file_.string(), "--jobs", "1", "--no-report"}, {},
                     dir_ / "log.txt");
  while (!fs::exists(root_ / kRuns[0] / "config.json"))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  fs::remove(program);  // as a relink does: the running file is unlinked, a new one written
  EXPECT_EQ(sweep.wait().code, 0) << log();
  EXPECT_NE(log().find("done: 4 finished"), std::string::npos) << log();
}

TEST_F(SweepTest, ShardsSplitTheJobsAndARunOfAnotherConfigurationIsRefused) {
  ASSERT_EQ(aerl({"sweep", file_.string(), "--shard", "1/2", "--no-report"}).code, 0) << log();
  EXPECT_FALSE(fs::exists(root_ / kRuns[0])) << "shard 1/2 runs jobs 1 and 3 (from 0)";
  EXPECT_TRUE(fs::exists(root_ / kRuns[1] / "progress.csv"));
  EXPECT_TRUE(fs::exists(root_ / kRuns[3] / "progress.csv"));
  std::ofstream(file_) << sweep_text(root_, 2000);  // another budget
  EXPECT_EQ(aerl({"sweep", file_.string(), "--shard", "1/2", "--no-report"}).code, 4) << log();
  EXPECT_NE(
      log().find(
          "another configuration (config steps: 3000 there, 2000 here); --force starts it anew"),
      std::string::npos)
      << log();
  EXPECT_EQ(aerl({"sweep", file_.string(), "--shard", "2/2"}).code, 2);
  EXPECT_NE(log().find("expected i/n with n ≥ 1 and 0 ≤ i < n"), std::string::npos) << log();
}

TEST_F(SweepTest, BadSweepFilesAreRefusedBeforeAnythingRuns) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"root: r\nenvs: [Pendulm-v1]\nalgos: [td3]\nseeds: 1\nsteps: 100\n",
       "job td3-Pendulm-v1-s0"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3, td3]\nseeds: 1\nsteps: 100\n",
       "two algos entries are labelled 'td3'"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: 1\nsteps: {HalfCheetahBulletEnv-v0: "
       "5}\n",
       "steps gives no value for Pendulum-v1"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: 1\nsteps: 100\neval_every: "
       "{MountainCarContinuous-v0: 5}\n",
       "eval_every gives no value for Pendulum-v1"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: 1\nsteps: 100\nset: [gama=0.9]\n",
       "gama"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: 1\nstep: 100\n", "unknown key 'step'"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: [1, 1]\nsteps: 100\n",
       "seeds repeat a seed"},
      {"root: r\nenvs: [Pendulum-v1]\nalgos: [td3]\nseeds: 1\nsteps: 0\n", "steps must be ≥ 1"},
  };
  for (const auto& [text, needle] : cases) {
    std::ofstream(file_) << text;
    EXPECT_EQ(aerl({"sweep", file_.string()}).code, 2) << text;
    EXPECT_NE(log().find(needle), std::string::npos) << text << "\n" << log();
    EXPECT_FALSE(fs::exists(dir_ / "r")) << text;
  }
  EXPECT_EQ(aerl({"sweep", (dir_ / "missing.yml").string()}).code, 2);
  EXPECT_NE(log().find("not found"), std::string::npos) << log();
}

TEST_F(SweepTest, StepsAndEvaluationsMayBeGivenEnvByEnv) {
  std::ofstream(file_)
      << "root: " << root_.string()
      << "\nenvs: [Pendulum-v1, MountainCarContinuous-v0]\nalgos: [td3]\nseeds: 1\n"
         "steps: {Pendulum-v1: 1000, MountainCarContinuous-v0: 600}\n"
         "eval_every: {Pendulum-v1: 500, MountainCarContinuous-v0: 300}\n"
         "set: [random_steps=100, learning_starts=100, 'actor_hidden=[8]', 'critic_hidden=[8]', "
         "batch_size=8]\n";
  ASSERT_EQ(aerl({"sweep", file_.string(), "--no-report"}).code, 0) << log();
  const auto evaluated_at = [&](const char* run) {
    std::istringstream rows(slurp(root_ / run / "progress.csv"));
    std::string row, steps;
    std::getline(rows, row);  // the header
    while (std::getline(rows, row)) steps += row.substr(0, row.find(',')) + " ";
    return steps;
  };
  EXPECT_EQ(evaluated_at("td3-Pendulum-v1-s0"), "500 1000 ");
  EXPECT_EQ(evaluated_at("td3-MountainCarContinuous-v0-s0"), "300 600 ");
}

TEST_F(SweepTest, CompareKeepsFinishedRunsAndRefusesDuplicatesAndOtherConfigurations) {
  const fs::path out = dir_ / "compare";
  const std::vector<std::string> args{"--threads",   "1",       "compare", "--env",
                                      "Pendulum-v1", "--steps", "400",     "--out",
                                      out.string(),  "--algos", "td3,ddpg"};
  ASSERT_EQ(aerl(args).code, 0) << log();
  const std::string progress = slurp(out / "td3" / "progress.csv");
  ASSERT_EQ(aerl(args).code, 0) << log();
  EXPECT_NE(log().find("== td3 on Pendulum-v1 (400 steps, seed 0): finished before, kept"),
            std::string::npos)
      << log();
  EXPECT_EQ(slurp(out / "td3" / "progress.csv"), progress);
  std::vector<std::string> twice = args;
  twice.back() = "td3,td3";
  EXPECT_EQ(aerl(twice).code, 2);
  EXPECT_NE(log().find("--algos names 'td3' twice"), std::string::npos) << log();
  std::vector<std::string> bad = args;
  bad.back() = "td3:gamma=0.5,ddpg:gamma=5";
  EXPECT_EQ(aerl(bad).code, 2);
  EXPECT_NE(log().find("--algos entry 'ddpg:gamma=5': gamma is 5"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(out / "td3_gamma_0.5"))
      << "no entry trains before every entry is checked";
  std::vector<std::string> longer = args;
  longer[6] = "500";
  EXPECT_EQ(aerl(longer).code, 2);
  EXPECT_NE(log().find("another configuration (config steps: 400 there, 500 here)"),
            std::string::npos)
      << log();
  longer.push_back("--force");
  EXPECT_EQ(aerl(longer).code, 0) << log();
}

TEST_F(SweepTest, TheShippedSweepFilesHoldTheirGrids) {
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/table1.yml", "--list"}).code, 0) << log();
  const std::string table1 = log();
  EXPECT_EQ(std::count(table1.begin(), table1.end(), '\n'), (9 + 5) * 8 * 5)
      << "9 tasks (the 5 robots on both engines), 8 algorithms, 5 seeds";
  EXPECT_NE(table1.find("runs/table1/aerl-td3-Walker2DBulletEnv-v0-s4\tto start"),
            std::string::npos)
      << table1;
  EXPECT_NE(table1.find("runs/table1/pderl-Walker2d-v5-s4\tto start"), std::string::npos) << table1;
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/table1-small.yml", "--list"}).code, 0)
      << log();
  const std::string small = log();
  EXPECT_EQ(std::count(small.begin(), small.end(), '\n'), 2 * 8 * 3);
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/readings.yml", "--list"}).code, 0)
      << log();
  const std::string readings = log();
  EXPECT_EQ(std::count(readings.begin(), readings.end(), '\n'), 2 * 4 * 3)
      << "2 tasks, 4 readings, 3 seeds";
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/learning.yml", "--list"}).code, 0)
      << log();
  const std::string learning = log();
  EXPECT_EQ(std::count(learning.begin(), learning.end(), '\n'), 3 * 5 * 3)
      << "3 tasks, 5 algorithms, 3 seeds";
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/mountaincar-sigma.yml", "--list"}).code, 0)
      << log();
  const std::string sigma = log();
  EXPECT_EQ(std::count(sigma.begin(), sigma.end(), '\n'), 2 * 5) << "2 schedules, 5 seeds";
  ASSERT_EQ(aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/sigma.yml", "--list"}).code, 0) << log();
  const std::string schedules = log();
  EXPECT_EQ(std::count(schedules.begin(), schedules.end(), '\n'), 2 * 3 * 3)
      << "2 tasks, 3 schedules, 3 seeds";
  ASSERT_EQ(
      aerl({"sweep", AERL_SOURCE_DIR "/data/sweeps/table1-classic-lunarlander.yml", "--list"}).code,
      0)
      << log();
  const std::string lunar = log();
  EXPECT_EQ(std::count(lunar.begin(), lunar.end(), '\n'), 4 * 5) << "4 systems, 5 seeds";
}

}  // namespace
}  // namespace aerl

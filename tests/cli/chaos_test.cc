// A sweep under chaos (label `chaos`): SIGKILLs at random moments, from a seeded schedule, to the
// sweep's parent and to its runs, the sweep restarted until every run finished; every run's files
// must then be those of an uninterrupted sweep. AERL_CHAOS_KILLS (default 30) is the least number
// of kills before the sweep may finish (a sweep that finishes before is started anew), and
// AERL_CHAOS_STEPS (default 15000) each run's budget, AERL_CHAOS_SEED (default 1) the schedule's
// seed.

#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/rng.h"
#include "experiment/child_process.h"
#include "tests/cli/sweep_fixture.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;
using testing::progress_without_wall_clock;
using testing::slurp;

long setting(const char* name, long fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atol(value) : fallback;
}

// Eight runs of four algorithms, early termination on for AERL, snapshots every 250 steps.
std::string chaos_sweep(const fs::path& root, long steps) {
  return "root: " + root.string() +
         "\n"
         "envs: [Pendulum-v1]\n"
         "algos:\n"
         "  - td3\n"
         "  - ddpg\n"
         "  - erl\n"
         "  - name: aerl-et\n"
         "    algo: aerl-td3\n"
         "    set: [early_termination=true, population_size=4, stagnation_k=1]\n"
         "seeds: 2\n"
         "steps: " +
         std::to_string(steps) +
         "\n"
         "eval_every: 500\n"
         "set: [learning_starts=200, random_steps=200, snapshot_every=250, 'actor_hidden=[16,16]', "
         "'critic_hidden=[16,16]', batch_size=16]\n";
}

const char* const kChaosRuns[] = {
    "td3-Pendulum-v1-s0", "ddpg-Pendulum-v1-s0", "erl-Pendulum-v1-s0", "aerl-et-Pendulum-v1-s0",
    "td3-Pendulum-v1-s1", "ddpg-Pendulum-v1-s1", "erl-Pendulum-v1-s1", "aerl-et-Pendulum-v1-s1"};

// The processes this one is the parent of: the sweep and, once it was killed, its orphaned runs
// (this process is their subreaper).
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> found;
  const fs::path tasks = fs::path("/proc") / std::to_string(pid) / "task";
  std::error_code error;
  for (const auto& task : fs::directory_iterator(tasks, error)) {
    std::ifstream in(task.path() / "children");
    for (pid_t child = 0; in >> child;) found.push_back(child);
  }
  return found;
}

// Waits until every process this one is the parent of has ended.
void reap_all() {
  while (!children_of(::getpid()).empty()) {
    ::waitpid(-1, nullptr, 0);
  }
}

bool all_finished(const fs::path& root) {
  for (const char* run : kChaosRuns) {
    if (slurp(root / run / "state.json").find("finished") == std::string::npos) return false;
  }
  return true;
}

using ChaosTest = testing::SweepTest;

TEST_F(ChaosTest, ASweepKilledAtRandomEndsAsAnUninterruptedOne) {
  const long steps = setting("AERL_CHAOS_STEPS", 15000), least = setting("AERL_CHAOS_KILLS", 30);
  Rng schedule(static_cast<std::uint64_t>(setting("AERL_CHAOS_SEED", 1)));
  const fs::path reference = dir_ / "reference", chaos = dir_ / "chaos";
  std::ofstream(dir_ / "reference.yml") << chaos_sweep(reference, steps);
  std::ofstream(dir_ / "chaos.yml") << chaos_sweep(chaos, steps);
  ASSERT_EQ(aerl({"sweep", (dir_ / "reference.yml").string(), "--jobs", "2", "--no-report"}).code,
            0)
      << log();

  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  long kills = 0, parent_kills = 0, starts = 0, rounds = 1;
  const auto began = std::chrono::steady_clock::now();
  while (!all_finished(chaos)) {
    ASSERT_LT(std::chrono::steady_clock::now() - began, std::chrono::minutes(30));
    ChildProcess sweep(AERL_BINARY,
                       {"sweep", (dir_ / "chaos.yml").string(), "--jobs", "2", "--no-report"}, {},
                       dir_ / "chaos.log");
    ++starts;
    for (;;) {
      const auto wait = std::chrono::milliseconds(50 + static_cast<long>(schedule.uniform() * 550));
      const auto until = std::chrono::steady_clock::now() + wait;
      bool ended = false;
      while (std::chrono::steady_clock::now() < until && !(ended = sweep.poll().has_value()))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (ended) break;
      // The parent three times in ten, else one of its runs (or of the orphans of a killed one).
      std::vector<pid_t> runs = children_of(sweep.pid());
      for (const pid_t orphan : children_of(::getpid())) {
        if (orphan != sweep.pid()) runs.push_back(orphan);
      }
      const bool parent = runs.empty() || schedule.uniform() < 0.3;
      const pid_t target =
          parent ? sweep.pid()
                 : runs[std::min(runs.size() - 1,
                                 static_cast<std::size_t>(schedule.uniform() * runs.size()))];
      ::kill(target, SIGKILL);
      ++kills;
      parent_kills += parent ? 1 : 0;
      if (parent) {
        sweep.wait();
        break;
      }
    }
    // Orphans reaped as they end; a restarted sweep skips the runs they still hold.
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    if (kills < least && all_finished(chaos)) {
      // Not yet enough kills: the runs of a finished sweep are started anew. An orphan may have
      // written "finished" and still be removing its lock, so every process ends first.
      std::ofstream(dir_ / "chaos.log", std::ios::app)
          << "all finished after " << kills << " kills; again\n";
      reap_all();
      fs::remove_all(chaos);
      ++rounds;
    }
  }
  reap_all();
  std::printf(
      "%ld kills survived (%ld of the sweep's parent, %ld of runs), %ld sweep starts, %ld "
      "round(s) of the sweep\n",
      kills, parent_kills, kills - parent_kills, starts, rounds);
  EXPECT_GE(kills, least);
  for (const char* run : kChaosRuns) {
    SCOPED_TRACE(run);
    EXPECT_EQ(progress_without_wall_clock(chaos / run),
              progress_without_wall_clock(reference / run));
    for (const char* file : {"sigma.csv", "best.ckpt", "last.ckpt"}) {
      EXPECT_EQ(fs::exists(chaos / run / file), fs::exists(reference / run / file)) << file;
      EXPECT_TRUE(slurp(chaos / run / file) == slurp(reference / run / file)) << file;
    }
    EXPECT_FALSE(fs::exists(chaos / run / "snapshot"));
  }
}

}  // namespace
}  // namespace aerl

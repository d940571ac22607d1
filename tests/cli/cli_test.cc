// The `aerl` program as a user runs it: exit codes, one-line errors, JSON and the trace file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "tests/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliTest : public aerl::testing::TempDirTest {
 protected:
  Result run(const std::string& args) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string command = env_ + std::string(AERL_BINARY) + " " + args + " >" + out.string() +
                                " 2>" + err.string() + " </dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  void expect_usage_error(const std::string& args, const std::string& needle) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    ASSERT_FALSE(r.err.empty()) << args;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  }

  std::string env_;  ///< Variable assignments put before the program, e.g. "AERL_PYTHON=x ".
};

TEST_F(CliTest, HelpOnEveryCommand) {
  for (const std::string args : {"--help", "envs --help", "rollout --help", "describe --help",
                                 "train --help", "compare --help", "report --help"}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_NE(run("rollout --help").out.find("--trace"), std::string::npos);
}

TEST_F(CliTest, BadUsageAndInputExitWithTwoAndOneLine) {
  expect_usage_error("", "subcommand");
  expect_usage_error("fly", "fly");
  expect_usage_error("envs --bogus", "--bogus");
  expect_usage_error("rollout", "--env");
  expect_usage_error("rollout --env Nope-v9", "known ids: Pendulum-v1");
  expect_usage_error("rollout --env Pendulum-v1 --episodes 0", "--episodes");
  expect_usage_error("rollout --env Pendulum-v1 --episodes many", "--episodes");
  expect_usage_error("rollout --env Pendulum-v1 --policy clever",
                     "expected zero, random, heuristic or a checkpoint file");
  expect_usage_error("rollout --env Pendulum-v1 --policy heuristic", "no heuristic");
  expect_usage_error("rollout --env Pendulum-v1 --trace /nonexistent/dir/t.csv",
                     "/nonexistent/dir");
  expect_usage_error("describe", "--env");
  expect_usage_error("describe --env Nope-v9", "known ids: Pendulum-v1");
}

TEST_F(CliTest, EnvsJsonListsEveryEnvironment) {
  const Result r = run("envs --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto envs = nlohmann::json::parse(r.out);
  ASSERT_TRUE(envs.is_array());
  bool pendulum = false;
  for (const auto& env : envs) {
    for (const char* key : {"id", "engine", "observation_size", "action_size", "max_episode_steps",
                            "reward_threshold"}) {
      EXPECT_TRUE(env.contains(key)) << key;
    }
    if (env["id"] == "Pendulum-v1") {
      pendulum = true;
      EXPECT_EQ(env["observation_size"], 3);
      EXPECT_EQ(env["action_size"], 1);
      EXPECT_EQ(env["max_episode_steps"], 200);
      EXPECT_TRUE(env["reward_threshold"].is_null());
      EXPECT_EQ(env["engine"], "classic");
    }
  }
  EXPECT_TRUE(pendulum);
  const Result table = run("envs");
  EXPECT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("MountainCarContinuous-v0"), std::string::npos);
}

TEST_F(CliTest, RolloutJsonIsOneObjectWithEveryEpisode) {
  const Result r =
      run("rollout --env MountainCarContinuous-v0 --seed 2 --episodes 3 --policy zero --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["env"], "MountainCarContinuous-v0");
  ASSERT_EQ(j["episodes"].size(), 3u);
  for (const auto& e : j["episodes"]) {
    EXPECT_EQ(e["return"], 0.0);
    EXPECT_EQ(e["length"], 999);
    EXPECT_EQ(e["terminated"], false);
    EXPECT_EQ(e["truncated"], true);
  }
  EXPECT_EQ(j["mean_return"], 0.0);
  EXPECT_EQ(j["std_return"], 0.0);
}

TEST_F(CliTest, DescribeJsonOfABulletRobotListsLinksAndJoints) {
  const Result r = run("describe --env HopperBulletEnv-v0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["id"], "HopperBulletEnv-v0");
  EXPECT_EQ(j["engine"], "bullet");
  EXPECT_EQ(j["substeps"], 4);
  EXPECT_DOUBLE_EQ(j["control_dt"].get<double>(), 0.0165);
  ASSERT_EQ(j["links"].size(), 4u);
  double total = 0.0;
  for (const auto& link : j["links"]) {
    EXPECT_TRUE(link["name"].is_string());
    EXPECT_GT(link["mass"].get<double>(), 0.0);
    total += link["mass"].get<double>();
  }
  EXPECT_NEAR(j["total_mass"].get<double>(), total, 1e-9);
  ASSERT_EQ(j["joints"].size(), 6u);
  int actuated = 0;
  for (const auto& joint : j["joints"]) {
    for (const char* key : {"name", "range", "torque_scale"})
      EXPECT_TRUE(joint.contains(key)) << key;
    if (joint["torque_scale"].get<double>() > 0.0) {
      ++actuated;
      EXPECT_DOUBLE_EQ(joint["torque_scale"].get<double>(), 75.0);
      ASSERT_EQ(joint["range"].size(), 2u);
      EXPECT_LT(joint["range"][0].get<double>(), joint["range"][1].get<double>());
    }
  }
  EXPECT_EQ(actuated, 3);
  const Result text = run("describe --env Walker2DBulletEnv-v0");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("foot_left_joint"), std::string::npos);
  const Result classic = run("describe --env Pendulum-v1 --json");
  ASSERT_EQ(classic.code, 0);
  const auto c = nlohmann::json::parse(classic.out);
  EXPECT_EQ(c["observation_size"], 3);
  EXPECT_FALSE(c.contains("links"));
}

TEST_F(CliTest, DescribeJsonOfAMujocoTaskListsBodiesJointsAndGears) {
  const Result r = run("describe --env Hopper-v5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["engine"], "mujoco");
  EXPECT_EQ(j["frame_skip"], 4);
  EXPECT_DOUBLE_EQ(j["control_dt"].get<double>(), 0.008);
  EXPECT_EQ(j["integrator"], "RK4");
  ASSERT_EQ(j["links"].size(), 4u);
  double total = 0.0;
  for (const auto& link : j["links"]) total += link["mass"].get<double>();
  EXPECT_NEAR(j["total_mass"].get<double>(), total, 1e-9);
  ASSERT_EQ(j["joints"].size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const auto& joint = j["joints"][k];
    if (k < 3) {
      EXPECT_TRUE(joint["action"].is_null()) << joint;
    } else {
      EXPECT_EQ(joint["action"], k - 3);
      EXPECT_DOUBLE_EQ(joint["gear"].get<double>(), 200.0);
      ASSERT_EQ(joint["range"].size(), 2u);
    }
  }
  const Result text = run("describe --env Ant-v5");
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("hip_1: hinge of aux_1"), std::string::npos) << text.out;
}

TEST_F(CliTest, RolloutRunsEveryBulletRobot) {
  for (const std::string id : {"HalfCheetahBulletEnv-v0", "HopperBulletEnv-v0",
                               "Walker2DBulletEnv-v0", "AntBulletEnv-v0", "SwimmerBulletEnv-v0"}) {
    const Result r = run("rollout --env " + id + " --seed 1 --episodes 2 --policy random --json");
    ASSERT_EQ(r.code, 0) << id << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["episodes"].size(), 2u);
    for (const auto& e : j["episodes"])
      EXPECT_TRUE(e["terminated"].get<bool>() || e["truncated"].get<bool>());
  }
}

TEST_F(CliTest, SameSeedSameOutput) {
  const std::string args = "rollout --env Pendulum-v1 --seed 7 --episodes 2 --policy random --json";
  EXPECT_EQ(run(args).out, run(args).out);
  EXPECT_NE(run(args).out, run("rollout --env Pendulum-v1 --seed 8 --episodes 2 --json").out);
}

// Splits one CSV line into numbers.
std::vector<double> parse_row(const std::string& line) {
  std::vector<double> values;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) values.push_back(std::stod(cell));
  return values;
}

TEST_F(CliTest, PendulumTraceIsReproducedByTheReferenceEquations) {
  const fs::path trace = dir_ / "t.csv";
  const Result r = run("rollout --env Pendulum-v1 --seed 3 --episodes 2 --policy random --trace " +
                       trace.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(trace.string() + ".partial"));
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "episode,t,obs_0,obs_1,obs_2,action_0,reward,terminated,truncated");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) rows.push_back(parse_row(line));
  ASSERT_EQ(rows.size(), 400u);

  // Row: episode, t, cos θ, sin θ, θ̇, u, reward, terminated, truncated (obs before the action).
  double worst = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row[0], static_cast<double>(i / 200));
    EXPECT_EQ(row[1], static_cast<double>(i % 200));
    EXPECT_EQ(row[8], i % 200 == 199 ? 1.0 : 0.0);
    EXPECT_EQ(row[7], 0.0);
    const double th = std::atan2(row[3], row[2]), thdot = row[4];
    const double u = std::clamp(row[5], -2.0, 2.0);
    const double reward = -(th * th + 0.1 * thdot * thdot + 0.001 * u * u);
    worst = std::max(worst, std::abs(reward - row[6]));
    if (i % 200 == 199) continue;
    const double v = std::clamp(thdot + (15.0 * std::sin(th) + 3.0 * u) * 0.05, -8.0, 8.0);
    const auto& next = rows[i + 1];
    worst = std::max({worst, std::abs(std::cos(th + v * 0.05) - next[2]),
                      std::abs(std::sin(th + v * 0.05) - next[3]), std::abs(v - next[4])});
  }
  EXPECT_LT(worst, 1e-5);
}

// PPO with normalised observations and rewards: its checkpoints carry the observation statistics
// (version 3), and a rollout acts behind them.
TEST_F(CliTest, PpoCheckpointsCarryTheirObservationNormalizer) {
  const std::string out = (dir_ / "ppo").string();
  const Result r =
      run("train --algo ppo --env Pendulum-v1 --steps 2048 --eval-every 2048 --out " + out +
          " --set n_envs=2 --set n_steps=512 --set normalize_observations=true"
          " --set normalize_rewards=true --set eval_episodes=1");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string ckpt = slurp(dir_ / "ppo" / "last.ckpt");
  ASSERT_GT(ckpt.size(), 12u);
  EXPECT_EQ(ckpt[8], 4) << "checkpoint version";
  const Result replay =
      run("rollout --env Pendulum-v1 --episodes 1 --json --policy " + out + "/last.ckpt");
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out)["episodes"].size(), 1u);
}

TEST_F(CliTest, TrainWritesACompleteRunThatRolloutReplays) {
  const std::string out = (dir_ / "run").string();
  const Result r =
      run("train --algo td3 --env Pendulum-v1 --steps 400 --eval-every 200 --out " + out +
          " --set actor_hidden=[8] --set critic_hidden=[8] --set eval_episodes=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("final evaluation"), std::string::npos) << r.out;
  std::ifstream progress(dir_ / "run" / "progress.csv");
  std::string header;
  std::getline(progress, header);
  EXPECT_EQ(header.rfind("steps,episodes,wall_s,fps,eval_mean,eval_std", 0), 0u) << header;
  const auto config = nlohmann::json::parse(slurp(dir_ / "run" / "config.json"));
  EXPECT_EQ(config["config"]["actor_hidden"], nlohmann::json::array({8}));
  EXPECT_EQ(config["config"]["steps"], 400);
  for (const char* key : {"git_revision", "host", "seed", "libraries"})
    EXPECT_TRUE(config.contains(key)) << key;
  const Result replay =
      run("rollout --env Pendulum-v1 --episodes 2 --json --policy " + out + "/best.ckpt");
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out)["episodes"].size(), 2u);
  // A second run into the same directory is refused unless forced.
  expect_usage_error("train --algo td3 --env Pendulum-v1 --steps 10 --out " + out, "--force");
  // A checkpoint of another env is refused naming both envs; forced, its wrong shape names both
  // shapes.
  expect_usage_error("rollout --env MountainCarContinuous-v0 --policy " + out + "/best.ckpt",
                     "trained on Pendulum-v1, not MountainCarContinuous-v0");
  expect_usage_error(
      "rollout --env MountainCarContinuous-v0 --force --policy " + out + "/best.ckpt", "3 → 1");
}

TEST_F(CliTest, TrainRefusesBadAlgorithmsKeysAndValues) {
  const std::string out = " --out " + (dir_ / "bad").string();
  expect_usage_error("train --algo sax --env Pendulum-v1 --steps 10" + out,
                     "expected td3, ddpg, sac, ppo, aerl-td3");
  expect_usage_error("train --algo td3 --env Pendulum-v1 --steps 10 --set gama=0.9" + out,
                     "unknown key 'gama'");
  expect_usage_error("train --algo td3 --env Pendulum-v1 --steps 10 --set batch_size=big" + out,
                     "batch_size");
  expect_usage_error("train --algo td3 --env Pendulum-v1 --steps 10 --set tau=2" + out, "tau");
  expect_usage_error("train --algo td3 --env Pendulum-v1" + out, "--steps");
  std::ofstream(dir_ / "junk.ckpt") << "not a checkpoint";
  expect_usage_error("rollout --env Pendulum-v1 --policy " + (dir_ / "junk.ckpt").string(),
                     "not an AERL checkpoint");
}

TEST_F(CliTest, CompareTabulatesEveryEntry) {
  const Result r = run("compare --env Pendulum-v1 --steps 300 --eval-every 300 --out " +
                       (dir_ / "cmp").string() +
                       " --algos td3:actor_hidden=[8]:critic_hidden=[8]:eval_episodes=1,"
                       "aerl-td3:actor_hidden=[8]:critic_hidden=[8]:eval_episodes=1:stagnation_k=0:"
                       "population_size=2:elite_fraction=0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("pop steps saved"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "cmp" /
                         "aerl-td3_actor_hidden_[8]_critic_hidden_[8]_eval_episodes_1_stagnation_k_"
                         "0_population_size_2_elite_fraction_0.5" /
                         "sigma.csv"));
}

// The policies bench_early_termination mutates are trained ones: each still earns, over episodes
// of seeds 0–4, well above what its env gives an untrained policy.
TEST_F(CliTest, ShippedPoliciesAreTrained) {
  for (const auto& [env, floor] :
       {std::pair{"LunarLanderContinuous-v3", 200.0}, std::pair{"BipedalWalker-v3", 250.0},
        std::pair{"HalfCheetahBulletEnv-v0", 1800.0}}) {
    const Result r = run(std::string("rollout --episodes 5 --seed 0 --json --env ") + env +
                         " --policy " + aerl::data_dir().string() + "/policies/" + env + ".ckpt");
    ASSERT_EQ(r.code, 0) << env << ": " << r.err;
    EXPECT_GE(nlohmann::json::parse(r.out)["mean_return"].get<double>(), floor) << env;
  }
}

TEST_F(CliTest, ReportGroupsSeedsAndRefusesWhatIsNotARun) {
  const std::string tiny =
      " --env Pendulum-v1 --steps 400 --eval-every 200 --set actor_hidden=[8] --set "
      "critic_hidden=[8]"
      " --set eval_episodes=1";
  for (const char* seed : {"0", "1"}) {
    ASSERT_EQ(run(std::string("train --algo td3 --seed ") + seed + tiny + " --out " +
                  (dir_ / "runs" / seed).string())
                  .code,
              0);
  }
  ASSERT_EQ(run("train --algo td3 --set gamma=0.5" + tiny + " --out " +
                (dir_ / "runs" / "variant").string())
                .code,
            0);
  // 600 steps: the RL actor's episode and both individuals' make one whole generation.
  std::string aerl_tiny = tiny;
  aerl_tiny.replace(aerl_tiny.find("--steps 400"), 11, "--steps 600");
  ASSERT_EQ(run("train --algo aerl-td3 --set stagnation_k=0 --set population_size=2 --set "
                "elite_fraction=0.5" +
                aerl_tiny + " --out " + (dir_ / "runs" / "aerl").string())
                .code,
            0);
  const Result r = run("report " + (dir_ / "runs").string());
  ASSERT_EQ(r.code, 0) << r.err;
  // The two TD3 seeds of one configuration form one row whose mean and std are those of their last
  // evaluations; the TD3 run configured otherwise is a row of its own, each labelled by the key
  // that differs.
  double finals[2];
  for (int s = 0; s < 2; ++s) {
    std::ifstream progress(dir_ / "runs" / std::to_string(s) / "progress.csv");
    std::string line, last;
    while (std::getline(progress, line)) last = line;
    std::stringstream cells(last);
    std::string cell;
    for (int column = 0; column <= 4; ++column) std::getline(cells, cell, ',');  // eval_mean
    finals[s] = std::stod(cell);
  }
  char expected[128];
  std::snprintf(expected, sizeof expected, "| s0 %.1f, s1 %.1f | %.1f ± %.1f |", finals[0],
                finals[1], (finals[0] + finals[1]) / 2, std::abs(finals[0] - finals[1]) / 2);
  const std::string td3_row = "| Pendulum-v1 | td3 (gamma=0.98) | 400 ";
  EXPECT_NE(r.out.find(td3_row), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  EXPECT_NE(r.out.find("| Pendulum-v1 | td3 (gamma=0.5) | 400 | s0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| Pendulum-v1 | aerl-td3 | 600 | s0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("s0 0.1 → "), std::string::npos) << "σ's path: " << r.out;

  expect_usage_error("report " + (dir_ / "absent").string(), "neither a run directory");
  fs::create_directories(dir_ / "empty");
  expect_usage_error("report " + (dir_ / "empty").string(), "holds no run");
  std::ofstream(dir_ / "runs" / "0" / "progress.csv") << "steps,eval_mean\n10,oops\n";
  expect_usage_error("report " + (dir_ / "runs").string(), "'oops' is not a number");
}

TEST_F(CliTest, TrainSpeaksOncePerEvaluationWhenStderrIsNotATerminal) {
  const std::string out = (dir_ / "td3").string();
  const Result r =
      run("train --algo td3 --env Pendulum-v1 --steps 400 --eval-every 200 --set actor_hidden=[8]"
          " --set critic_hidden=[8] --set eval_episodes=1 --out " +
          out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> lines;
  std::stringstream err(r.err);
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u) << r.err;
  EXPECT_EQ(lines[0], out + ": 0/400 steps, no evaluation yet (the first at 200 steps)");
  // The rate is shown once a second of work is behind it; this run takes less.
  const std::regex evaluation(
      out + R"(: (200|400)/400 steps, (\d+ steps/s, ETA \d+s|rate after 1 s), eval -?\d+\.\d)");
  EXPECT_TRUE(std::regex_match(lines[1], evaluation)) << lines[1];
  EXPECT_TRUE(std::regex_match(lines[2], evaluation)) << lines[2];
  EXPECT_NE(lines[2].find(" 400/400 "), std::string::npos) << lines[2];
}

// A finished run keeps no lock file and records its float fields in their shortest decimal form;
// its checkpoint rolls out without --env; the summary counts one snapshot in the singular.
TEST_F(CliTest, AFinishedRunIsTidyAndItsCheckpointNamesItsEnv) {
  const std::string out = (dir_ / "tidy").string();
  const Result r =
      run("train --algo td3 --env Pendulum-v1 --steps 800 --eval-every 400 --out " + out +
          " --set actor_hidden=[8] --set critic_hidden=[8] --set eval_episodes=1"
          " --set snapshot_every=500 --set actor_lr=1e-3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "tidy" / ".lock"));
  // Nor does a refused second run into it.
  expect_usage_error("train --algo td3 --env Pendulum-v1 --steps 10 --out " + out, "--force");
  EXPECT_FALSE(fs::exists(dir_ / "tidy" / ".lock"));
  EXPECT_NE(slurp(dir_ / "tidy" / "config.json").find("\"actor_lr\": 0.001,"), std::string::npos);
  EXPECT_NE(r.out.find("\n1 snapshot, "), std::string::npos) << r.out;
  // One evaluation episode: no spread; under a second of work: no rate.
  EXPECT_EQ(r.out.find("±"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("steps/s"), std::string::npos) << r.out;
  const Result replay = run("rollout --policy " + out + "/best.ckpt");
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(replay.out.rfind("Pendulum-v1: 1 episode of policy", 0), 0u) << replay.out;
  EXPECT_EQ(replay.out.find(" ± "), std::string::npos)
      << "one episode has no spread: " << replay.out;
}

// ESAC records σ alone (no u, no l): its report still draws its σ figure, captioned so.
TEST_F(CliTest, ReportDrawsTheSigmaOfARunWithoutBounds) {
  const fs::path run_dir = dir_ / "runs" / "esac";
  ASSERT_EQ(run("train --algo esac --env Pendulum-v1 --steps 800 --eval-every 400 --set "
                "actor_hidden=[8] --set critic_hidden=[8] --set population_size=1 --set "
                "grad_models=0 --set eval_episodes=1 --out " +
                run_dir.string())
                .code,
            0);
  const fs::path out = dir_ / "report";
  const Result r = run("report " + (dir_ / "runs").string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(slurp(out / "sigma-Pendulum-v1-esac.png").size(), 1000u);
  EXPECT_NE(slurp(out / "index.html").find("ESAC's σ, PDERL's mean |Δw|"), std::string::npos)
      << slurp(out / "index.html");
}

// The fixture of the report: two algorithms × two seeds, the AERL runs with a sigma.csv.
class ReportCliTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const std::string tiny =
        " --env Pendulum-v1 --eval-every 200 --set actor_hidden=[8] --set critic_hidden=[8]"
        " --set eval_episodes=1";
    for (const char* seed : {"0", "1"}) {
      ASSERT_EQ(run(std::string("train --algo td3 --steps 400 --seed ") + seed + tiny + " --out " +
                    (dir_ / "runs" / (std::string("td3-s") + seed)).string())
                    .code,
                0);
      // 600 steps: the RL actor's episode and both individuals' make one whole generation.
      ASSERT_EQ(
          run(std::string("train --algo aerl-td3 --steps 600 --seed ") + seed + tiny +
              " --set stagnation_k=0 --set population_size=2 --set elite_fraction=0.5 --out " +
              (dir_ / "runs" / (std::string("aerl-s") + seed)).string())
              .code,
          0);
    }
  }

  // The final evaluation (eval_mean of the last row) of the run in runs/`name`.
  double final_eval(const std::string& name) {
    std::ifstream progress(dir_ / "runs" / name / "progress.csv");
    std::string line, last;
    while (std::getline(progress, line)) last = line;
    std::stringstream cells(last);
    std::string cell;
    for (int column = 0; column <= 4; ++column) std::getline(cells, cell, ',');
    return std::stod(cell);
  }

  // Every src="…" and href="…" of a page.
  static std::vector<std::string> references(const std::string& html) {
    std::vector<std::string> refs;
    const std::regex ref(R"re((src|href)="([^"]*)")re");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), ref);
         it != std::sregex_iterator(); ++it) {
      refs.push_back((*it)[2]);
    }
    return refs;
  }
};

TEST_F(ReportCliTest, ReportDrawsEveryFigureAndItsPageReferencesOnlyFilesThatExist) {
  const fs::path out = dir_ / "report";
  const Result r = run("report " + (dir_ / "runs").string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("report: " + (out / "index.html").string() + " (4 figures;"),
            std::string::npos)
      << r.out;

  std::ifstream figures_file(out / "data" / "figures.json");
  const nlohmann::json figures = nlohmann::json::parse(figures_file)["figures"];
  std::vector<std::string> kinds;
  for (const auto& f : figures) {
    kinds.push_back(f["kind"]);
    const std::string png = slurp(out / f["file"].get<std::string>());
    ASSERT_GT(png.size(), 1000u) << f["file"];
    EXPECT_EQ(png.substr(1, 3), "PNG") << f["file"];
  }
  EXPECT_EQ(kinds, (std::vector<std::string>{"curves", "curves", "sigma", "steps"}));

  const std::string html = slurp(out / "index.html");
  const std::vector<std::string> refs = references(html);
  EXPECT_EQ(refs.size(), figures.size());
  for (const std::string& ref : refs) {
    EXPECT_EQ(ref.find(':'), std::string::npos) << "a relative file, no URL: " << ref;
    EXPECT_TRUE(fs::exists(out / ref)) << ref;
  }

  // Table 1's numbers recomputed from the runs' files: two seeds, so the IQM is the mean and its
  // bootstrap interval spans the two values.
  for (const char* algo : {"td3", "aerl"}) {
    const double a = final_eval(std::string(algo) + "-s0"),
                 b = final_eval(std::string(algo) + "-s1");
    char expected[240];
    std::snprintf(expected, sizeof expected, "| %.1f ± %.1f | %.1f [%.1f, %.1f] |", (a + b) / 2,
                  std::abs(a - b) / 2, (a + b) / 2, std::min(a, b), std::max(a, b));
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
    std::snprintf(expected, sizeof expected, "<td>%.1f ± %.1f</td><td>%.1f [%.1f, %.1f]</td>",
                  (a + b) / 2, std::abs(a - b) / 2, (a + b) / 2, std::min(a, b), std::max(a, b));
    EXPECT_NE(html.find(expected), std::string::npos) << "the page has them too: " << expected;
  }
  EXPECT_NE(r.out.find("| Pendulum-v1 | td3 | 400 | 2 | 400 | "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| TD3 -153 ± 24, budget not stated | TD3 -151.9 ± 90.2 at 20k |"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(out / "report.md"));
}

TEST_F(ReportCliTest, NoPlotsWritesTheTablesAndNoImage) {
  const fs::path out = dir_ / "tables";
  const Result r =
      run("report " + (dir_ / "runs").string() + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(
      r.out.find("report: " + (out / "index.html").string() + " (figures not drawn: --no-plots;"),
      std::string::npos)
      << r.out;
  const std::string html = slurp(out / "index.html");
  EXPECT_TRUE(references(html).empty()) << html;
  EXPECT_NE(html.find("Table 1"), std::string::npos);
  EXPECT_NE(slurp(out / "report.md").find("| Pendulum-v1 | aerl-td3 | 600 | 2 |"),
            std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
  expect_usage_error("report --no-plots " + (dir_ / "runs").string(), "--no-plots needs --out");
}

// The time to a score: the paper's TD3 target for Pendulum by default, a target given by hand
// instead, and what --target refuses.
TEST_F(ReportCliTest, TimeToScoreUsesThePapersTd3OrTheGivenTargetAndRefusesBadOnes) {
  const fs::path out = dir_ / "timed";
  const std::string runs = (dir_ / "runs").string();
  Result r = run("report " + runs + " --out " + out.string() + " --no-plots");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("## Time to a score"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| Pendulum-v1 | -201 (the paper's TD3 -153 − 2 × 24) | td3 | 400 |"),
            std::string::npos)
      << r.out;
  r = run("report " + runs + " --out " + out.string() + " --no-plots --target Pendulum-v1=-1e6");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| Pendulum-v1 | -1000000 (--target) | td3 | 400 | 2 of 2 | s0 "),
            std::string::npos)
      << "every evaluation is above -1e6: " << r.out;
  EXPECT_NE(slurp(out / "index.html").find("<h2>Time to a score</h2>"), std::string::npos);
  for (const char* bad :
       {"Pendulum-v1", "Pendulum-v1=", "=5", "Pendulum-v1=abc", "Pendulum-v1=inf"})
    expect_usage_error("report " + runs + " --out " + out.string() + " --target " + bad,
                       "--target wants ENV=SCORE");
  expect_usage_error("report " + runs + " --out " + out.string() + " --target Hopper-v5=1",
                     "--target names 'Hopper-v5', which no run of the report ran");
  expect_usage_error("report " + runs + " --target Pendulum-v1=1", "--target needs --out");
}

// A second run of one seed is refused with the flag that resolves it; with --skip-duplicates the
// newer is kept and the older named. A compare's runs (one level down) are included, and a
// one-seed row shows no spread.
TEST_F(ReportCliTest, DuplicateSeedsAreSkippedOnRequestAndCompareRunsAreIncluded) {
  fs::copy(dir_ / "runs" / "td3-s0", dir_ / "runs" / "td3-s0-again", fs::copy_options::recursive);
  fs::last_write_time(
      dir_ / "runs" / "td3-s0-again" / "progress.csv",
      fs::last_write_time(dir_ / "runs" / "td3-s0" / "progress.csv") + std::chrono::seconds(5));
  const std::string runs = (dir_ / "runs").string();
  expect_usage_error("report " + runs, "pass --skip-duplicates to keep the newer of each");
  Result r = run("report --skip-duplicates " + runs);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("'" + (dir_ / "runs" / "td3-s0").string() + "' skipped: seed 0 of td3"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir_ / "runs" / "td3-s0-again");
  ASSERT_EQ(run("compare --env Pendulum-v1 --steps 200 --eval-every 200 --algos "
                "ddpg:actor_hidden=[8]:critic_hidden=[8]:eval_episodes=1 --out " +
                (dir_ / "runs" / "compare-a").string())
                .code,
            0);
  r = run("report " + runs);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t row = r.out.find("| Pendulum-v1 | ddpg | 200 |");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_EQ(line.find("±"), std::string::npos) << line;
}

TEST_F(ReportCliTest, MissingPlottingStackIsOneLineNamingThePackage) {
  env_ = "AERL_PYTHON=" + (dir_ / "no-python").string() + " ";
  expect_usage_error("report " + (dir_ / "runs").string() + " --out " + (dir_ / "a").string(),
                     "python3-matplotlib");
  // A Python without its site packages (-S) cannot import Debian's matplotlib.
  const fs::path bare = dir_ / "bare-python";
  std::ofstream(bare) << "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n";
  fs::permissions(bare, fs::perms::owner_all);
  env_ = "AERL_PYTHON=" + bare.string() + " ";
  expect_usage_error("report " + (dir_ / "runs").string() + " --out " + (dir_ / "b").string(),
                     "matplotlib cannot be imported by '" + bare.string() +
                         "': install Debian's python3-matplotlib");
}

}  // namespace

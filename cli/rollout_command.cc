// `aerl rollout`: runs K episodes of a policy (seeds N, N+1, ...) and summarises their returns.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/action_replay.h"
#include "cli/commands.h"
#include "cli/number_checks.h"
#include "cli/stop_signal.h"
#include "cli/trace_csv.h"
#include "core/atomic_file.h"
#include "core/checkpoint.h"
#include "core/rollout.h"
#include "envs/policy_factory.h"
#include "envs/registry.h"
#include "report/number_text.h"

namespace aerl::cli {
namespace {

/// The options of one `aerl rollout` call.
struct RolloutOptions {
  std::string env;
  std::uint64_t seed = 0;
  int episodes = 1;
  std::string policy = "random";
  std::string trace;
  std::string actions;
  std::string draws;
  bool json = false;
  bool force = false;
};

std::string ending(const Episode& e) {
  if (e.terminated) return "terminated";
  return std::string("truncated (") + to_string(e.truncation) + ")";
}

void print_text(const RolloutOptions& options, const std::vector<Episode>& episodes) {
  const MeanStd stats = return_stats(episodes);
  const auto n = static_cast<long>(episodes.size());
  std::cout << options.env << ": " << count_of(n, "episode") << " of policy '" << options.policy
            << "'\n";
  std::cout << std::right << std::setw(8) << "episode" << std::setw(22) << "seed" << std::setw(14)
            << "return" << std::setw(8) << "length"
            << "  end\n";
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const Episode& e = episodes[i];
    std::cout << std::setw(8) << i << std::setw(22) << e.seed << std::setw(14)
              << fixed(e.total_reward, 3) << std::setw(8) << e.length << "  " << ending(e) << '\n';
  }
  std::cout << "mean return " << mean_spread(stats.mean, stats.std, episodes.size(), 3)
            << (n > 1 ? " (std over " + count_of(n, "episode") + ")" : "") << '\n';
}

void print_json(const RolloutOptions& options, const std::vector<Episode>& episodes) {
  const MeanStd stats = return_stats(episodes);
  nlohmann::ordered_json j;
  j["env"] = options.env;
  j["episodes"] = nlohmann::ordered_json::array();
  for (const Episode& e : episodes) {
    j["episodes"].push_back({{"return", e.total_reward},
                             {"length", e.length},
                             {"terminated", e.terminated},
                             {"truncated", e.truncated}});
  }
  j["mean_return"] = stats.mean;
  j["std_return"] = stats.std;
  std::cout << j.dump() << '\n';
}

// The env of a rollout: --env, else the one a checkpoint --policy records.
std::string env_of(const RolloutOptions& options) {
  if (!options.env.empty()) return options.env;
  const std::filesystem::path policy(options.policy);
  if (options.actions.empty() && std::filesystem::is_regular_file(policy)) {
    const std::string recorded = load_checkpoint(policy).env_id;
    if (recorded.empty()) {
      throw std::invalid_argument("--env is required: checkpoint '" + options.policy +
                                  "' is of version 1, which records no env");
    }
    return recorded;
  }
  throw std::invalid_argument(
      "--env is required (it may be left out only with a checkpoint --policy, which records its "
      "env)");
}

void run(RolloutOptions options) {
  options.env = env_of(options);
  const EnvEntry& entry = find_env(options.env);
  if (options.seed > std::numeric_limits<std::uint64_t>::max() -
                         static_cast<std::uint64_t>(options.episodes - 1)) {
    throw std::invalid_argument("--seed " + std::to_string(options.seed) + " with --episodes " +
                                std::to_string(options.episodes) +
                                " runs past the largest seed, 2^64 - 1");
  }
  auto env = entry.make();
  std::unique_ptr<Policy> policy =
      options.actions.empty()
          ? make_policy(options.policy, entry, options.force)
          : std::make_unique<ActionReplay>(options.actions, env->spec().action_space.size());
  std::optional<TraceCsv> trace;
  if (!options.trace.empty()) {
    trace.emplace(options.trace, env->spec().observation_space.size(),
                  env->spec().action_space.size());
  }
  // A signal during a traced rollout ends it between two steps, so that the trace's temporary
  // file is removed.
  const std::atomic<bool>* stop = trace ? &install_stop_handlers() : nullptr;

  std::vector<Episode> episodes;
  nlohmann::ordered_json draws = nlohmann::ordered_json::array();
  for (int k = 0; k < options.episodes; ++k) {
    StepObserver observer;
    if (trace) {
      observer = [&trace, stop, k](int t, std::span<const float> obs, std::span<const float> action,
                                   const StepResult& result) {
        if (stop->load())
          throw CLI::RuntimeError("aerl: rollout interrupted; no trace written", 130);
        trace->write(k, t, obs, action, result);
      };
    }
    episodes.push_back(run_episode(*env, *policy, options.seed + k, observer));
    draws.push_back({{"seed", options.seed + k}, {"draws", env->reset_draws()}});
  }
  if (trace) trace->commit();
  if (!options.draws.empty()) write_file_atomically(options.draws, draws.dump() + "\n");
  options.json ? print_json(options, episodes) : print_text(options, episodes);
}

}  // namespace

void add_rollout_command(CLI::App& app) {
  auto options = std::make_shared<RolloutOptions>();
  auto* cmd = app.add_subcommand("rollout", "Run a policy for some episodes and summarise them");
  cmd->add_option("--env", options->env,
                  "Environment id (see `aerl envs`); by default the one a checkpoint --policy "
                  "records");
  cmd->add_option("--seed", options->seed, "Seed of the first episode; episode k uses seed+k")
      ->check(seed_range())
      ->capture_default_str();
  cmd->add_option("--episodes", options->episodes, "Number of episodes")
      ->check(at_least_one())
      ->capture_default_str();
  cmd->add_option("--policy", options->policy,
                  "zero, random, heuristic or the path of a policy checkpoint")
      ->capture_default_str();
  cmd->add_option(
      "--trace", options->trace,
      "Write one CSV row per step: episode,t,obs_*,action_*,reward,terminated,truncated");
  cmd->add_option("--actions", options->actions,
                  "Replay the action_* columns of this CSV (e.g. a --trace file), row by row "
                  "across episodes")
      ->excludes("--policy");
  cmd->add_option("--draws", options->draws,
                  "Write each episode's draws (the reset's, then its steps'; the reference's order "
                  "and units) as a JSON array");
  cmd->add_flag("--json", options->json, "Print exactly one JSON object instead of the table");
  cmd->add_flag("--force", options->force, "Use a checkpoint recorded for another environment");
  cmd->callback([options] { run(*options); });
}

}  // namespace aerl::cli

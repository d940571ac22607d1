#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "algos/aerl.h"
#include "algos/ddpg.h"
#include "algos/erl.h"
#include "algos/off_policy.h"
#include "algos/presets.h"
#include "algos/td3.h"
#include "run/trainer.h"
#include "run/build_info.h"
#include "run/training.h"
#include "cli/stop_signal.h"
#include "core/data_dir.h"
#include "core/run_log.h"
#include "envs/registry.h"

namespace aerl::cli {
namespace {

// Stream indices of a run's generators, derived from its seed.
constexpr std::uint64_t kLearnerStream = 1, kTrainingStream = 2;


nlohmann::ordered_json run_metadata(const TrainOptions& o) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char started[32];
  std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"algo", o.algo},
          {"env", o.env},
          {"seed", o.seed},
          {"overrides", o.overrides},
          {"git_revision", build_info::kGitRevision},
          {"host", host},
          {"started_at", started},
          {"build", {{"type", build_info::kBuildType}, {"compiler", build_info::kCompiler}, {"native", build_info::kNative}}},
          {"libraries",
           {{"eigen", build_info::kEigen},
            {"box2d", build_info::kBox2d},
            {"bullet", build_info::kBullet},
            {"yaml-cpp", build_info::kYamlCpp},
            {"nlohmann-json", build_info::kNlohmannJson},
            {"cli11", build_info::kCli11}}}};
}

/// An algorithm ready to train, with its resolved configuration.
struct Setup {
  std::unique_ptr<Algorithm> algorithm;
  EvolutionaryAlgorithm* evolutionary = nullptr;  ///< The same object when it has a population.
  nlohmann::ordered_json config;
};

// Resolves the configs (preset defaults, preset env overrides, --steps/--eval-every, each --set
// in order), validates them and builds the algorithm around a `Learner` with `LearnerConfig`.
template <class Learner, class LearnerConfig, class AlgorithmConfig>
Setup build(const TrainOptions& o, Env& env, TrainerConfig& trainer) {
  LearnerConfig learner_config;
  AlgorithmConfig algorithm_config;
  ConfigFields fields = learner_config.fields();
  if constexpr (!std::is_same_v<AlgorithmConfig, std::monostate>) {
    fields = concat(std::move(fields), algorithm_config.fields());
  }
  fields = concat(std::move(fields), trainer.fields());
  apply_preset(std::filesystem::path(o.presets) / (o.algo + ".yml"), o.env, fields);
  trainer.steps = o.steps;
  if (o.eval_every > 0) trainer.eval_every = o.eval_every;
  for (const std::string& assignment : o.overrides) apply_override(fields, assignment);
  learner_config.validate();
  trainer.validate();

  const int obs = static_cast<int>(env.spec().observation_space.size());
  const int act = static_cast<int>(env.spec().action_space.size());
  auto learner = std::make_unique<Learner>(obs, act, learner_config, Rng(o.seed, kLearnerStream));
  Setup setup;
  setup.config = to_json(fields);
  const Rng rng(o.seed, kTrainingStream);
  if constexpr (std::is_same_v<AlgorithmConfig, std::monostate>) {
    setup.algorithm = std::make_unique<OffPolicyAlgorithm>(std::move(learner), env, rng);
  } else if constexpr (std::is_same_v<AlgorithmConfig, AerlConfig>) {
    algorithm_config.validate();
    auto a = std::make_unique<AerlAlgorithm>(std::move(learner), env, algorithm_config, rng);
    setup.evolutionary = a.get();
    setup.algorithm = std::move(a);
  } else {
    algorithm_config.validate();
    auto a = std::make_unique<ErlAlgorithm>(std::move(learner), env, algorithm_config, rng);
    setup.evolutionary = a.get();
    setup.algorithm = std::move(a);
  }
  return setup;
}

Setup build_algorithm(const TrainOptions& o, Env& env, TrainerConfig& trainer) {
  if (o.algo == "td3") return build<Td3, Td3Config, std::monostate>(o, env, trainer);
  if (o.algo == "ddpg") return build<Ddpg, DdpgConfig, std::monostate>(o, env, trainer);
  if (o.algo == "aerl-td3") return build<Td3, Td3Config, AerlConfig>(o, env, trainer);
  if (o.algo == "aerl-ddpg") return build<Ddpg, DdpgConfig, AerlConfig>(o, env, trainer);
  if (o.algo == "erl") return build<Ddpg, DdpgConfig, ErlConfig>(o, env, trainer);
  throw std::invalid_argument("unknown algorithm '" + o.algo + "'; expected " + kAlgorithms);
}

void print_summary(const TrainOptions& o, const TrainSummary& s) {
  const TrainResult& r = s.result;
  std::printf("%s on %s, seed %llu: %ld steps, %ld episodes, %.1f s (%.0f steps/s)%s\n", o.algo.c_str(), o.env.c_str(),
              static_cast<unsigned long long>(o.seed), r.steps, r.episodes, r.wall_s, r.steps / std::max(r.wall_s, 1e-9),
              r.interrupted ? ", interrupted" : "");
  if (s.pop_steps > 0) {
    std::printf("%ld generations; steps: RL actor %ld, population %ld; %ld evaluations stopped early, "
                "%ld steps discarded, %ld population steps saved (%.1f%%)\n",
                s.generations, s.rl_steps, s.pop_steps, s.evals_stopped, s.steps_discarded, s.pop_steps_saved,
                100.0 * saved_fraction(s));
  }
  std::printf("final evaluation %.2f ± %.2f, best %.2f; files in %s\n", r.final_eval_mean, r.final_eval_std,
              r.best_eval_mean, s.dir.string().c_str());
}

}  // namespace

std::string default_presets_dir() {
  const char* env = std::getenv("AERL_DATA_DIR");
  return data_path("presets").string();
}

double saved_fraction(const TrainSummary& s) {
  const double full = static_cast<double>(s.pop_steps + s.pop_steps_saved);
  return full > 0 ? static_cast<double>(s.pop_steps_saved) / full : 0.0;
}

TrainSummary run_training(const TrainOptions& o, bool report) {
  const EnvEntry& entry = find_env(o.env);
  auto env = entry.make();
  auto eval_env = entry.make();
  TrainerConfig trainer_config;
  Setup setup = build_algorithm(o, *env, trainer_config);

  const std::filesystem::path dir = o.out.empty() ? std::filesystem::path("runs") / (o.algo + "-" + o.env + "-s" + std::to_string(o.seed))
                                                  : std::filesystem::path(o.out);
  if (std::filesystem::exists(dir / "progress.csv") && !o.force) {
    throw std::invalid_argument("run directory '" + dir.string() + "' already holds a run; choose another --out or pass --force");
  }
  const RunLog log(dir);
  nlohmann::ordered_json config_json = run_metadata(o);
  config_json["config"] = setup.config;
  log.write("config.json", config_json.dump(2) + "\n");
  std::optional<RunLog::Table> sigma_log;
  if (setup.evolutionary != nullptr) {
    sigma_log.emplace(log.table("sigma.csv", EvolutionaryAlgorithm::generation_log_columns()));
    setup.evolutionary->set_generation_log([&](const std::vector<double>& row) { sigma_log->append(row); });
  }

  Trainer trainer(trainer_config, *setup.algorithm, *eval_env, log, o.seed);
  const auto& stop = install_stop_handlers();
  TrainSummary summary;
  summary.algo = o.algo;
  summary.dir = dir;
  summary.result = trainer.run(stop, ::isatty(STDERR_FILENO) == 1);
  summary.rl_steps = summary.result.steps;
  if (setup.evolutionary != nullptr) {
    const EvolutionaryAlgorithm& e = *setup.evolutionary;
    summary.generations = e.generations();
    summary.rl_steps = e.rl_steps();
    summary.pop_steps = e.pop_steps();
    summary.evals_stopped = e.evals_stopped();
    summary.steps_discarded = e.steps_discarded();
    summary.pop_steps_saved = e.pop_steps_saved();
  }
  if (report) print_summary(o, summary);
  return summary;
}

}  // namespace aerl::cli

// `aerl train`: trains an algorithm on an environment with a preset, writing runs/<name>/.

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/number_checks.h"
#include "cli/progress_output.h"
#include "cli/stop_signal.h"
#include "cli/train_summary.h"
#include "core/data_dir.h"
#include "envs/registry.h"
#include "run/memory_estimate.h"
#include "run/training.h"

namespace aerl::cli {
namespace {

// Runs that allocate more than this are announced before they allocate.
constexpr double kAnnouncedBytes = 1e9;

// Says on stderr how much memory the run of `spec` will take when that is much.
void announce_memory(const ExperimentSpec& spec) {
  const EnvSpec& env = *find_env(spec.env).spec();
  const nlohmann::ordered_json config = resolve_config(spec);
  const MemoryEstimate memory = estimate_memory(config, static_cast<int>(env.observation_space.size()),
                                                static_cast<int>(env.action_space.size()));
  require_memory(memory, config, physical_memory());
  if (memory.total() >= kAnnouncedBytes) std::fprintf(stderr, "aerl: this run allocates %s\n", memory.describe(config).c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto r = std::make_shared<TrainRequest>();
  auto out = std::make_shared<std::string>();
  auto presets = std::make_shared<std::string>(data_path("presets").string());
  ExperimentSpec& e = r->experiment;
  auto* cmd = app.add_subcommand("train", "Train an algorithm on an environment (files in runs/<name>/)");
  cmd->add_option("--algo", e.algo, std::string(kAlgorithms))->required();
  cmd->add_option("--env", e.env, "Environment id (see `aerl envs`)")->required();
  cmd->add_option("--steps", e.steps, "Environment-step budget")->required()->check(at_least_one());
  cmd->add_option("--seed", e.seed, "Run seed")->check(seed_range())->capture_default_str();
  cmd->add_option("--out", *out, "Run directory (default runs/<algo>-<env>-s<seed>)");
  cmd->add_option("--eval-every", e.eval_every, "Evaluate every E steps (default: the preset's)")
      ->check(at_least_one());
  cmd->add_option("--set", e.overrides, "Override a config field: key=value (repeatable)");
  cmd->add_option("--presets", *presets, "Directory of <algo>.yml presets")->capture_default_str();
  cmd->add_flag("--force", r->force, "Overwrite an existing run directory");
  cmd->callback([r, out, presets] {
    r->out = *out;
    r->experiment.presets = *presets;
    r->progress = stderr_progress();
    announce_memory(r->experiment);
    const TrainSummary summary = train(*r, install_stop_handlers());
    print_summary(summary);
    // A learner that diverged is a configuration that cannot train: exit 2 after the summary.
    if (!summary.result.diverged.empty()) throw std::invalid_argument(summary.result.diverged);
  });
}

}  // namespace aerl::cli

// `aerl train`: trains an algorithm on an environment with a preset, writing runs/<name>/.

#include <memory>
#include <string>

#include "cli/commands.h"
#include "run/training.h"

namespace aerl::cli {

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  o->presets = default_presets_dir();
  auto* cmd = app.add_subcommand("train", "Train an algorithm on an environment (files in runs/<name>/)");
  cmd->add_option("--algo", o->algo, std::string(kAlgorithms))->required();
  cmd->add_option("--env", o->env, "Environment id (see `aerl envs`)")->required();
  cmd->add_option("--steps", o->steps, "Environment-step budget")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Run seed")->capture_default_str();
  cmd->add_option("--out", o->out, "Run directory (default runs/<algo>-<env>-s<seed>)");
  cmd->add_option("--eval-every", o->eval_every, "Evaluate every E steps (default: the preset's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", o->overrides, "Override a config field: key=value (repeatable)");
  cmd->add_option("--presets", o->presets, "Directory of <algo>.yml presets")->capture_default_str();
  cmd->add_flag("--force", o->force, "Overwrite an existing run directory");
  cmd->callback([o] { run_training(*o, true); });
}

}  // namespace aerl::cli

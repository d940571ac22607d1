// `aerl train`: trains an algorithm on an environment with a preset, writing runs/<name>/.

#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/progress_output.h"
#include "cli/stop_signal.h"
#include "cli/train_summary.h"
#include "core/data_dir.h"
#include "run/training.h"

namespace aerl::cli {

void add_train_command(CLI::App& app) {
  auto r = std::make_shared<TrainRequest>();
  auto out = std::make_shared<std::string>();
  auto presets = std::make_shared<std::string>(data_path("presets").string());
  ExperimentSpec& e = r->experiment;
  auto* cmd = app.add_subcommand("train", "Train an algorithm on an environment (files in runs/<name>/)");
  cmd->add_option("--algo", e.algo, std::string(kAlgorithms))->required();
  cmd->add_option("--env", e.env, "Environment id (see `aerl envs`)")->required();
  cmd->add_option("--steps", e.steps, "Environment-step budget")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", e.seed, "Run seed")->capture_default_str();
  cmd->add_option("--out", *out, "Run directory (default runs/<algo>-<env>-s<seed>)");
  cmd->add_option("--eval-every", e.eval_every, "Evaluate every E steps (default: the preset's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", e.overrides, "Override a config field: key=value (repeatable)");
  cmd->add_option("--presets", *presets, "Directory of <algo>.yml presets")->capture_default_str();
  cmd->add_flag("--force", r->force, "Overwrite an existing run directory");
  cmd->callback([r, out, presets] {
    r->out = *out;
    r->experiment.presets = *presets;
    r->progress = stderr_progress();
    print_summary(train(*r, install_stop_handlers()));
  });
}

}  // namespace aerl::cli

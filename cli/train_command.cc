// `aerl train`: trains an algorithm on an environment with a preset, writing runs/<name>/, or
// resumes such a run from its snapshot.

#include <memory>
#include <stdexcept>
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
  auto resume = std::make_shared<std::string>();
  auto presets = std::make_shared<std::string>(data_path("presets").string());
  auto progress = std::make_shared<std::string>("auto");
  ExperimentSpec& e = r->experiment;
  auto* cmd = app.add_subcommand("train", "Train an algorithm on an environment (files in runs/<name>/), or resume a run");
  auto* algo = cmd->add_option("--algo", e.algo, std::string(kAlgorithms) + " (required unless --resume)");
  auto* env = cmd->add_option("--env", e.env, "Environment id (see `aerl envs`; required unless --resume)");
  auto* steps = cmd->add_option("--steps", e.steps, "Environment-step budget (required unless --resume)")
                    ->check(CLI::PositiveNumber);
  auto* seed = cmd->add_option("--seed", e.seed, "Run seed")->capture_default_str();
  cmd->add_option("--out", *out, "Run directory (default runs/<algo>-<env>-s<seed>)");
  auto* eval_every = cmd->add_option("--eval-every", e.eval_every, "Evaluate every E steps (default: the preset's)")
                         ->check(CLI::PositiveNumber);
  auto* set = cmd->add_option("--set", e.overrides, "Override a config field: key=value (repeatable)");
  auto* presets_option = cmd->add_option("--presets", *presets, "Directory of <algo>.yml presets")->capture_default_str();
  auto* force = cmd->add_flag("--force", r->force, "Delete a run already in the run directory and start anew");
  cmd->add_option("--resume", *resume,
                  "Go on with the run in DIR from its snapshot, with its own configuration (bit for bit as if "
                  "never interrupted)");
  cmd->add_option("--progress", *progress,
                  "Progress on stderr: auto (a line rewritten in place on a terminal, else lines), terminal, lines "
                  "(one per evaluation) or none")
      ->capture_default_str();
  cmd->add_flag("--keep-snapshot", r->keep_snapshot, "Keep the snapshot when the run finishes (deleted otherwise)");
  cmd->callback([=] {
    if (!resume->empty()) {
      for (const CLI::Option* o : {algo, env, steps, seed, eval_every, set, presets_option, force}) {
        if (o->count() > 0) {
          throw std::invalid_argument(o->get_name() + " cannot go with --resume, which takes the run's own configuration");
        }
      }
      if (!out->empty()) throw std::invalid_argument("--out cannot go with --resume, which names the run directory");
      r->resume = true;
      r->out = *resume;
    } else {
      for (const CLI::Option* o : {algo, env, steps}) {
        if (o->count() == 0) throw std::invalid_argument(o->get_name() + " is required (or --resume DIR)");
      }
      r->out = *out;
      r->experiment.presets = *presets;
    }
    r->progress = progress_output(*progress);
    const TrainSummary summary = train(*r, install_stop_handlers());
    print_summary(summary);
    if (summary.result.interrupted) throw Interrupted{};
  });
}

}  // namespace aerl::cli

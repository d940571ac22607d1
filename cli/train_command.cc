// `aerl train`: trains an algorithm on an environment with a preset, writing runs/<name>/, or
// resumes such a run from its snapshot.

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
#include "experiment/memory_estimate.h"
#include "experiment/training.h"

namespace aerl::cli {
namespace {

// Runs that allocate more than this are announced before they allocate.
constexpr double kAnnouncedBytes = 1e9;

// Says on stderr how much memory the run of `spec` will take when that is much.
void announce_memory(const ExperimentSpec& spec) {
  const EnvSpec& env = *find_env(spec.env).spec();
  const nlohmann::ordered_json config = resolve_config(spec);
  const MemoryEstimate memory =
      estimate_memory(config, static_cast<int>(env.observation_space.size()),
                      static_cast<int>(env.action_space.size()));
  require_memory(memory, config, physical_memory());
  if (memory.total() >= kAnnouncedBytes)
    std::fprintf(stderr, "aerl: this run allocates %s\n", memory.describe(config).c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto r = std::make_shared<TrainRequest>();
  auto out = std::make_shared<std::string>();
  auto resume = std::make_shared<std::string>();
  auto presets = std::make_shared<std::string>(data_path("presets").string());
  auto progress = std::make_shared<std::string>("auto");
  ExperimentSpec& e = r->experiment;
  auto* cmd = app.add_subcommand(
      "train", "Train an algorithm on an environment (files in runs/<name>/), or resume a run");
  auto* algo =
      cmd->add_option("--algo", e.algo, std::string(kAlgorithms) + " (required unless --resume)");
  auto* env =
      cmd->add_option("--env", e.env, "Environment id (see `aerl envs`; required unless --resume)");
  auto* steps =
      cmd->add_option("--steps", e.steps, "Environment-step budget (required unless --resume)")
          ->check(at_least_one());
  auto* seed =
      cmd->add_option("--seed", e.seed, "Run seed")->check(seed_range())->capture_default_str();
  cmd->add_option("--out", *out, "Run directory (default runs/<algo>-<env>-s<seed>)");
  auto* eval_every = cmd->add_option("--eval-every", e.eval_every,
                                     "Evaluate every E steps (default: the preset's)")
                         ->check(at_least_one());
  auto* set =
      cmd->add_option("--set", e.overrides, "Override a config field: key=value (repeatable)");
  auto* presets_option =
      cmd->add_option("--presets", *presets,
                      "Directory of <algo>.yml presets, or the name of a set shipped under the "
                      "default one (zoo: rl-baselines3-zoo's tuned settings)")
          ->capture_default_str();
  auto* force = cmd->add_flag("--force", r->force,
                              "Delete a run already in the run directory and start anew");
  cmd->add_option(
      "--resume", *resume,
      "Go on with the run in DIR from its snapshot, with its own configuration (bit for bit as if "
      "never interrupted)");
  cmd->add_option("--progress", *progress,
                  "Progress on stderr: auto (a line rewritten in place on a terminal, else lines), "
                  "terminal, lines "
                  "(one per evaluation) or none")
      ->capture_default_str();
  cmd->add_flag("--keep-snapshot", r->keep_snapshot,
                "Keep the snapshot when the run finishes (deleted otherwise)");
  cmd->callback([=] {
    if (!resume->empty()) {
      for (const CLI::Option* o :
           {algo, env, steps, seed, eval_every, set, presets_option, force}) {
        if (o->count() > 0) {
          throw std::invalid_argument(
              o->get_name() + " cannot go with --resume, which takes the run's own configuration");
        }
      }
      if (!out->empty())
        throw std::invalid_argument("--out cannot go with --resume, which names the run directory");
      r->resume = true;
      r->out = *resume;
    } else {
      for (const CLI::Option* o : {algo, env, steps}) {
        if (o->count() == 0)
          throw std::invalid_argument(o->get_name() + " is required (or --resume DIR)");
      }
      r->out = *out;
      r->experiment.presets = *presets;
    }
    r->progress = progress_output(*progress);
    announce_memory(r->resume ? recorded_experiment(r->out) : r->experiment);
    const TrainSummary summary = train(*r, install_stop_handlers());
    print_summary(summary);
    // A learner that diverged is a configuration that cannot train: exit 2 after the summary.
    if (!summary.result.diverged.empty()) throw std::invalid_argument(summary.result.diverged);
    if (summary.result.interrupted) throw Interrupted{};
  });
}

}  // namespace aerl::cli

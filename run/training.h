#pragma once
/// @file One training run as `aerl train` and `aerl compare` make it: configs resolved from
/// presets, flags and overrides, the algorithm built around its learner, the run directory
/// written, the summary returned.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "run/trainer.h"

namespace aerl::cli {

/// What a training run is asked to do.
struct TrainOptions {
  std::string algo;                    ///< td3, ddpg, aerl-td3, aerl-ddpg or erl.
  std::string env;                     ///< Environment id.
  long steps = 0;                      ///< Step budget.
  std::uint64_t seed = 0;              ///< Run seed.
  std::string out;                     ///< Run directory (empty: runs/<algo>-<env>-s<seed>).
  long eval_every = 0;                 ///< Evaluation period (0: the preset's).
  std::vector<std::string> overrides;  ///< key=value overrides, applied last.
  std::string presets;                 ///< Directory of <algo>.yml presets.
  bool force = false;                  ///< Overwrite an existing run directory.
};

/// The names `--algo` accepts, for help and messages.
inline constexpr const char* kAlgorithms = "td3, ddpg, aerl-td3, aerl-ddpg or erl";

/// The presets directory: $AERL_DATA_DIR/presets, else the source tree's data/presets.
std::string default_presets_dir();

/// How a run went.
struct TrainSummary {
  std::string algo;           ///< Algorithm name.
  std::filesystem::path dir;  ///< Its run directory.
  TrainResult result;         ///< Steps, wall-clock and evaluations.
  long generations = 0;       ///< EA generations (AERL, ERL).
  long rl_steps = 0;          ///< Steps of the RL actor (every step for TD3 and DDPG).
  long pop_steps = 0;         ///< Steps of the population.
  long evals_stopped = 0;     ///< Evaluations stopped early.
  long steps_discarded = 0;   ///< Steps of stopped evaluations, whose experience was dropped.
  long pop_steps_saved = 0;   ///< Population steps early termination saved (up to the time limit).
};

/// Fraction of the population's evaluation steps that early termination saved.
double saved_fraction(const TrainSummary& s);

/// Trains as `o` says, writing config.json, progress.csv, sigma.csv (AERL, ERL) and checkpoints;
/// prints a summary to stdout when `report`. Throws std::invalid_argument for bad options.
TrainSummary run_training(const TrainOptions& o, bool report);

}  // namespace aerl::cli

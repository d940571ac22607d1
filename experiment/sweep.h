#pragma once
/// @file A sweep: the grid of runs a sweep file names, and what each of its run directories
/// needs (start, resume, nothing, or a refusal).
///
/// A sweep file (YAML) holds
///   root: DIR              where the runs go (relative paths: to the current directory)
///   envs: [ID, ...]        environment ids
///   algos: [ENTRY, ...]    an algorithm name, or {name: LABEL, algo: NAME, set: [key=value, ...]}
///   seeds: [S, ...] | N    the seeds, or N for 0…N−1
///   steps: N | {ID: N}     the budget, one for all or one per env (every env needs one)
///   eval_every: N          optional: the evaluation period (default: each preset's)
///   set: [key=value, ...]  optional: overrides for every run, before the entry's own
/// Each run goes to ROOT/<label>-<env>-s<seed>. Jobs are ordered seed by seed, then env by env,
/// then entry by entry, so that a sweep cut short has every task at its first seeds.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/experiment.h"

namespace aerl {

/// One run of a sweep.
struct SweepJob {
  std::string label;          ///< The entry's label (its algorithm name unless named).
  ExperimentSpec spec;        ///< What to train.
  std::filesystem::path dir;  ///< Its run directory, ROOT/<label>-<env>-s<seed>.
  /// The run id printed in lines: the directory's name.
  [[nodiscard]] std::string id() const { return dir.filename().string(); }
};

/// A sweep file read.
struct Sweep {
  std::filesystem::path root;  ///< Where the runs go.
  std::vector<SweepJob> jobs;  ///< Every run, in order.
};

/// `file` if it exists; else, for a relative path, the shipped sweep it names: the path under
/// the data directory (without a leading data/), or its file name in the data's sweeps/ (so that
/// `data/sweeps/X.yml` works from any directory with an installed `aerl`); else `file`.
std::filesystem::path find_sweep_file(const std::filesystem::path& file);

/// Reads and checks `file` (found by find_sweep_file()): every job's configuration resolved
/// before any runs, labels unique.
/// Throws std::invalid_argument naming the file and the key (and, for a job whose
/// configuration is refused, the job) on any problem.
Sweep read_sweep(const std::filesystem::path& file);

/// What a job's run directory needs.
enum class JobAction {
  start,     ///< No run there yet: start it.
  resume,    ///< An unfinished run of the same configuration: resume it.
  done,      ///< A finished run of the same configuration: nothing.
  busy,      ///< Another process runs it now: nothing.
  conflict,  ///< A run of another configuration, or damaged files: refused unless forced.
};

/// A job's action with the reason for it.
struct JobPlan {
  JobAction action = JobAction::start;  ///< What to do.
  std::string reason;  ///< Why, for busy and conflict (and a resume of a failed run).
};

/// What `job` needs, judging by its directory: a run whose config.json records another
/// algorithm, env, seed or resolved configuration is a conflict, which `force` turns into a
/// start anew (unless another process runs it).
JobPlan plan_job(const SweepJob& job, bool force);

/// The jobs of shard `index` of `count` (index from 0): every count-th job from the index-th.
/// Throws std::invalid_argument unless 0 ≤ index < count.
std::vector<SweepJob> shard(const std::vector<SweepJob>& jobs, int index, int count);

}  // namespace aerl

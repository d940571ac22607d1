// `aerl compare`: trains several algorithms on one env with the same budget and seed, then
// prints their final scores, wall-clock, environment steps and what early termination saved.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/number_checks.h"
#include "cli/progress_output.h"
#include "cli/stop_signal.h"
#include "cli/train_summary.h"
#include "core/data_dir.h"
#include "experiment/run_dir.h"
#include "experiment/sweep.h"
#include "experiment/training.h"
#include "report/number_text.h"

namespace aerl::cli {
namespace {

/// The options of one `aerl compare` call.
struct CompareOptions {
  std::string env;
  long steps = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> algos{"aerl-td3", "erl", "td3"};
  std::string out;
  long eval_every = 0;
  std::string presets;
  bool force = false;
};

// "name[:key=value[:key=value...]]" → the entry's job: its algorithm, overrides and directory.
SweepJob entry_job(const CompareOptions& c, const std::string& entry) {
  SweepJob job{.label = entry};
  ExperimentSpec& o = job.spec;
  std::stringstream parts(entry);
  std::getline(parts, o.algo, ':');
  for (std::string kv; std::getline(parts, kv, ':');) o.overrides.push_back(kv);
  o.env = c.env;
  o.steps = c.steps;
  o.seed = c.seed;
  o.eval_every = c.eval_every;
  o.presets = c.presets;
  std::string label = entry;
  for (char& ch : label) {
    if (ch == ':' || ch == '=' || ch == '/') ch = '_';
  }
  const std::string base =
      c.out.empty() ? "runs/compare-" + c.env + "-s" + std::to_string(c.seed) : c.out;
  job.dir = std::filesystem::path(base) / label;
  return job;
}

// The summary of a finished run, from its files.
TrainSummary recorded_summary(const SweepJob& job) {
  const RunRecord r = read_run(job.dir);
  const ProgressRow& last = r.progress.back();
  TrainSummary s{
      .experiment = job.spec, .dir = job.dir, .steps = r.steps, .population = r.population};
  s.result = {.steps = last.steps,
              .episodes = last.episodes,
              .wall_s = last.wall_s,
              .final_eval_mean = last.eval_mean,
              .final_eval_std = last.eval_std,
              .evaluations = static_cast<int>(r.progress.size())};
  s.result.best_eval_mean = last.eval_mean;
  for (const ProgressRow& row : r.progress)
    s.result.best_eval_mean = std::max(s.result.best_eval_mean, row.eval_mean);
  return s;
}

// The entries' jobs, every one validated and planned before any trains: the same rules as
// `aerl sweep` (finished runs kept, unfinished ones resumed, another configuration refused
// unless --force).
std::vector<std::pair<SweepJob, JobPlan>> planned_jobs(const CompareOptions& c) {
  std::vector<std::pair<SweepJob, JobPlan>> jobs;
  for (const std::string& entry : c.algos) {
    SweepJob job = entry_job(c, entry);
    for (const auto& [other, plan] : jobs) {
      if (other.dir == job.dir) throw std::invalid_argument("--algos names '" + entry + "' twice");
    }
    try {
      resolve_config(job.spec);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("--algos entry '" + entry + "': " + error.what());
    }
    const JobPlan plan = plan_job(job, c.force);
    if (plan.action == JobAction::busy || plan.action == JobAction::conflict) {
      throw std::invalid_argument("'" + job.dir.string() + "': " + plan.reason);
    }
    jobs.emplace_back(std::move(job), plan);
  }
  return jobs;
}

void run(const CompareOptions& c) {
  std::vector<std::pair<std::string, TrainSummary>> rows;
  for (const auto& [job, plan] : planned_jobs(c)) {
    std::printf("== %s on %s (%ld steps, seed %llu)%s\n", job.label.c_str(), c.env.c_str(), c.steps,
                static_cast<unsigned long long>(c.seed),
                plan.action == JobAction::done     ? ": finished before, kept"
                : plan.action == JobAction::resume ? ": resumed"
                                                   : "");
    std::fflush(stdout);
    if (plan.action == JobAction::done) {
      rows.emplace_back(job.label, recorded_summary(job));
    } else {
      const TrainRequest request{.experiment = job.spec,
                                 .out = job.dir,
                                 .force = true,
                                 .resume = plan.action == JobAction::resume,
                                 .progress = stderr_progress()};
      rows.emplace_back(job.label, train(request, install_stop_handlers()));
      if (rows.back().second.result.interrupted) {
        print_summary(rows.back().second);
        throw Interrupted{};
      }
    }
    print_summary(rows.back().second);
  }
  std::printf(
      "\n%s, seed %llu, budget %ld environment steps per run (every individual's counted)\n",
      c.env.c_str(), static_cast<unsigned long long>(c.seed), c.steps);
  std::printf("%-34s %20s %10s %8s %9s %9s %9s %8s %16s\n", "algorithm", "final eval", "best",
              "wall s", "steps", "RL steps", "pop steps", "stopped", "pop steps saved");
  for (const auto& [entry, s] : rows) {
    const TrainResult& r = s.result;
    const std::string score =
        right_aligned(fixed(r.final_eval_mean) + " ± " + fixed(r.final_eval_std), 20);
    char saved[32];
    const StepAccount& a = s.steps;
    std::snprintf(saved, sizeof saved, "%ld (%.1f%%)", a.pop_steps_saved,
                  100.0 * a.saved_fraction());
    std::printf("%-34s %s %10s %8.1f %9ld %9ld %9ld %8ld %16s\n", entry.c_str(), score.c_str(),
                fixed(r.best_eval_mean).c_str(), r.wall_s, r.steps, a.rl_steps, a.pop_steps,
                a.evals_stopped, saved);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto c = std::make_shared<CompareOptions>();
  c->presets = data_path("presets").string();
  auto* cmd = app.add_subcommand(
      "compare", "Train several algorithms with one budget and seed, and compare them");
  cmd->add_option("--env", c->env, "Environment id (see `aerl envs`)")->required();
  cmd->add_option("--steps", c->steps, "Environment-step budget of each run")
      ->required()
      ->check(at_least_one());
  cmd->add_option("--seed", c->seed, "Run seed (the same for every algorithm)")
      ->check(seed_range())
      ->capture_default_str();
  cmd->add_option("--algos", c->algos,
                  std::string("Entries NAME[:key=value...], NAME one of ") + kAlgorithms +
                      "; e.g. aerl-td3:early_termination=true")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--out", c->out, "Directory of the runs (default runs/compare-<env>-s<seed>)");
  cmd->add_option("--eval-every", c->eval_every, "Evaluate every E steps (default: each preset's)")
      ->check(at_least_one());
  cmd->add_option("--presets", c->presets, "Directory of <algo>.yml presets")
      ->capture_default_str();
  cmd->add_flag("--force", c->force,
                "Start anew the entries whose directory holds a run of another configuration");
  cmd->footer(
      "Each entry's run goes to OUT/<entry>; as in `aerl sweep`, a finished run of the same "
      "configuration is\n"
      "kept (not trained again), an unfinished one resumed, a run of another configuration refused "
      "unless --force.\n"
      "Every entry is checked before the first one trains.");
  cmd->callback([c] { run(*c); });
}

}  // namespace aerl::cli

#include "cli/train_summary.h"

#include <algorithm>
#include <cstdio>

#include "report/number_text.h"

namespace aerl::cli {

void print_summary(const TrainSummary& s) {
  const TrainResult& r = s.result;
  const StepAccount& a = s.steps;
  // A rate over less than a second of work says nothing about the run's speed.
  char rate[48] = "";
  if (r.wall_s >= 1.0) std::snprintf(rate, sizeof rate, " (%.0f steps/s)", r.steps / r.wall_s);
  std::printf("%s on %s, seed %llu: %ld steps, %s, %.1f s%s%s\n", s.experiment.algo.c_str(),
              s.experiment.env.c_str(), static_cast<unsigned long long>(s.experiment.seed), r.steps,
              count_of(r.episodes, "episode").c_str(), r.wall_s, rate,
              r.interrupted        ? ", interrupted"
              : r.diverged.empty() ? ""
                                   : ", diverged");
  if (a.pop_steps > 0) {
    std::printf(
        "%s; steps: RL actor %ld, population %ld; %s stopped early, %ld steps discarded, %ld "
        "population steps saved (%.1f%%)\n",
        count_of(a.generations, "generation").c_str(), a.rl_steps, a.pop_steps,
        count_of(a.evals_stopped, "evaluation").c_str(), a.steps_discarded, a.pop_steps_saved,
        100.0 * a.saved_fraction());
  }
  if (r.evaluations == 0) {
    std::printf("no evaluation yet; files in %s\n", s.dir.string().c_str());
  } else {
    const char* which = !r.diverged.empty() ? "last evaluation before it"
                        : r.interrupted     ? "last evaluation"
                                            : "final evaluation";
    std::printf("%s %s, best %s; files in %s\n", which,
                mean_spread(r.final_eval_mean, r.final_eval_std,
                            static_cast<std::size_t>(r.eval_episodes), 2)
                    .c_str(),
                fixed(r.best_eval_mean, 2).c_str(), s.dir.string().c_str());
  }
  if (r.snapshots > 0) {
    std::printf("%s, %.3f s each on average; the last wrote %.1f MB (%.1f MB on disk)\n",
                count_of(r.snapshots, "snapshot").c_str(),
                r.snapshot_seconds / static_cast<double>(r.snapshots),
                r.last_snapshot.written_bytes / 1e6, r.last_snapshot.total_bytes / 1e6);
  }
  if (r.interrupted) {
    std::printf("interrupted; resume with: aerl train --resume %s\n", s.dir.string().c_str());
  } else if (r.resumed_at >= 0) {
    std::printf("resumed at step %ld (its snapshot: %.1f MB read in %.2f s)\n", r.resumed_at,
                r.resume_bytes / 1e6, r.resume_seconds);
  }
}

}  // namespace aerl::cli

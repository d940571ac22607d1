#include "cli/train_summary.h"

#include <algorithm>
#include <cstdio>

namespace aerl::cli {

void print_summary(const TrainSummary& s) {
  const TrainResult& r = s.result;
  const StepAccount& a = s.steps;
  std::printf("%s on %s, seed %llu: %ld steps, %ld episodes, %.1f s (%.0f steps/s)%s\n", s.experiment.algo.c_str(),
              s.experiment.env.c_str(), static_cast<unsigned long long>(s.experiment.seed), r.steps, r.episodes, r.wall_s,
              r.steps / std::max(r.wall_s, 1e-9), r.interrupted ? ", interrupted" : r.diverged.empty() ? "" : ", diverged");
  if (a.pop_steps > 0) {
    std::printf("%ld generations; steps: RL actor %ld, population %ld; %ld evaluations stopped early, "
                "%ld steps discarded, %ld population steps saved (%.1f%%)\n",
                a.generations, a.rl_steps, a.pop_steps, a.evals_stopped, a.steps_discarded, a.pop_steps_saved,
                100.0 * a.saved_fraction());
  }
  if (r.evaluations == 0) {
    std::printf("no evaluation; files in %s\n", s.dir.string().c_str());
    return;
  }
  std::printf("%s %.2f ± %.2f, best %.2f; files in %s\n", r.diverged.empty() ? "final evaluation" : "last evaluation before it",
              r.final_eval_mean, r.final_eval_std, r.best_eval_mean, s.dir.string().c_str());
}

}  // namespace aerl::cli

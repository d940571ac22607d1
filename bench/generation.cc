#include "bench/generation.h"

#include <stdexcept>
#include <string>

#include "core/adaptive_mutation.h"
#include "core/checkpoint.h"

namespace aerl::bench {

namespace {

// A population member acts on raw observations: a network trained behind a normaliser would not
// act as it was trained.
Mlp bare_network(Checkpoint checkpoint, const std::filesystem::path& path) {
  if (checkpoint.normalizer) {
    throw std::invalid_argument("checkpoint '" + path.string() +
                                "' was trained behind an observation normaliser (PPO's "
                                "normalize_observations); a population member acts on raw "
                                "observations");
  }
  return std::move(checkpoint.net);
}

}  // namespace

GenerationWorkload::GenerationWorkload(const EnvEntry& entry, const std::filesystem::path& policy,
                                       int min_steps, bool early_termination)
    : env_(entry.make()),
      trained_(bare_network(load_checkpoint(policy), policy)),
      child_(trained_.spec()),
      rule_{early_termination, min_steps},
      staging_(env_->spec().max_episode_steps, trained_.input_size(), trained_.output_size()),
      replay_(200'000, trained_.input_size(), trained_.output_size()) {}

void GenerationWorkload::run(GenerationCounts& counts) {
  const long limit = env_->spec().max_episode_steps;
  const Actor act = [this](auto obs, auto a) { child_.forward(obs, a); };
  for (int i = 0; i < kPopulation; ++i) {
    mutate_gaussian(trained_.parameters(), child_.parameters(), kSigma, rng_);
    const Evaluation e = evaluate_with_early_termination(*env_, rng_.next_u64(), act, rule_,
                                                         average_, staging_, replay_);
    counts.steps += e.steps;
    if (e.stopped) {
      counts.saved += limit - e.steps;
      ++counts.stopped;
    }
  }
}

}  // namespace aerl::bench

#include "core/rollout.h"

#include <cmath>

namespace aerl {

Episode run_episode(Env& env, Policy& policy, std::uint64_t seed, const StepObserver& observer) {
  const EnvSpec& spec = env.spec();
  std::vector<float> observation(spec.observation_space.size());
  std::vector<float> next(spec.observation_space.size());
  std::vector<float> action(spec.action_space.size());

  Episode episode;
  episode.seed = seed;
  env.reset(seed, observation);
  policy.reset(seed);
  for (;;) {
    policy.act(observation, action);
    const StepResult result = env.step(action, next);
    if (observer) observer(episode.length, observation, action, result);
    episode.total_reward += result.reward;
    ++episode.length;
    if (result.terminated || result.truncated) {
      episode.terminated = result.terminated;
      episode.truncated = result.truncated;
      episode.truncation = result.truncation;
      return episode;
    }
    observation.swap(next);
  }
}

ReturnStats return_stats(std::span<const Episode> episodes) {
  ReturnStats stats;
  if (episodes.empty()) return stats;
  for (const Episode& e : episodes) stats.mean += e.total_reward;
  stats.mean /= static_cast<double>(episodes.size());
  double sq = 0.0;
  for (const Episode& e : episodes) sq += (e.total_reward - stats.mean) * (e.total_reward - stats.mean);
  stats.std = std::sqrt(sq / static_cast<double>(episodes.size()));
  return stats;
}

}  // namespace aerl

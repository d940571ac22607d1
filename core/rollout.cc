#include "core/rollout.h"

#include <cmath>
#include <vector>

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

MeanStd return_stats(std::span<const Episode> episodes) {
  std::vector<double> returns;
  for (const Episode& e : episodes) returns.push_back(e.total_reward);
  return mean_std(returns);
}

}  // namespace aerl

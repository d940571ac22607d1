#include "algos/rollout_buffer.h"

#include <cassert>

namespace aerl {

RolloutBuffer::RolloutBuffer(int n_steps, int n_envs, int obs_dim, int act_dim)
    : obs(obs_dim, n_steps * n_envs),
      action(act_dim, n_steps * n_envs),
      value(n_steps * n_envs),
      log_prob(n_steps * n_envs),
      advantage(n_steps * n_envs),
      returns(n_steps * n_envs),
      n_envs_(n_envs),
      reward_(n_steps * n_envs),
      episode_start_(n_steps * n_envs) {}

void RolloutBuffer::add(int t, const Matrix& o, const Matrix& a, std::span<const float> reward,
                        std::span<const float> episode_start, const Eigen::RowVectorXf& v,
                        const Eigen::RowVectorXf& lp) {
  assert(o.cols() == n_envs_ && a.cols() == n_envs_);
  const Eigen::Index c = static_cast<Eigen::Index>(t) * n_envs_;
  obs.middleCols(c, n_envs_) = o;
  action.middleCols(c, n_envs_) = a;
  value.segment(c, n_envs_) = v;
  log_prob.segment(c, n_envs_) = lp;
  for (int e = 0; e < n_envs_; ++e) {
    reward_[c + e] = reward[e];
    episode_start_[c + e] = episode_start[e];
  }
}

void RolloutBuffer::compute_advantages(const Eigen::RowVectorXf& last_value,
                                       std::span<const float> last_episode_start, float gamma,
                                       float lambda) {
  const int steps = size() / n_envs_;
  for (int e = 0; e < n_envs_; ++e) {
    float gae = 0.0f;
    for (int t = steps - 1; t >= 0; --t) {
      const Eigen::Index c = static_cast<Eigen::Index>(t) * n_envs_ + e, next = c + n_envs_;
      const bool last = t == steps - 1;
      const float not_start = 1.0f - (last ? last_episode_start[e] : episode_start_[next]);
      const float next_value = last ? last_value[e] : value[next];
      const float delta = reward_[c] + gamma * next_value * not_start - value[c];
      gae = delta + gamma * lambda * not_start * gae;
      advantage[c] = gae;
    }
  }
  returns = advantage + value;
}

}  // namespace aerl

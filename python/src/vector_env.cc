#include "python/src/vector_env.h"

#include <exception>
#include <stdexcept>
#include <string>

#include "core/episode_seed.h"
#include "envs/registry.h"

namespace aerl::python {
namespace {

void check_size(std::string_view what, std::size_t size, std::size_t expected) {
  if (size != expected) {
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(size) +
                                " elements, expected " + std::to_string(expected));
  }
}

}  // namespace

VectorEnv::VectorEnv(std::string_view id, int num_envs, int num_threads)
    : num_threads_(num_threads) {
  const EnvEntry& entry = find_env(id);
  if (num_envs < 1) {
    throw std::invalid_argument("num_envs is " + std::to_string(num_envs) +
                                ", expected at least 1");
  }
  if (num_threads < 1) {
    throw std::invalid_argument("num_threads is " + std::to_string(num_threads) +
                                ", expected at least 1");
  }
  envs_.reserve(static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i) envs_.push_back(entry.make());
  seeds_.assign(envs_.size(), 0);
  ended_.assign(envs_.size(), 0);
}

void VectorEnv::reset(std::span<const std::uint64_t> seeds, std::span<float> observations) {
  const std::size_t n = envs_.size(), obs_size = spec().observation_space.size();
  check_size("seeds", seeds.size(), n);
  check_size("observation buffer", observations.size(), n * obs_size);
  for (std::size_t i = 0; i < n; ++i) {
    envs_[i]->reset(seeds[i], observations.subspan(i * obs_size, obs_size));
    seeds_[i] = seeds[i];
    ended_[i] = 0;
  }
  started_ = true;
}

void VectorEnv::step_one(std::size_t i, std::span<const float> action, std::span<float> observation,
                         double& reward, bool& terminated, bool& truncated) {
  if (ended_[i] != 0) {
    seeds_[i] = next_episode_seed(seeds_[i]);
    envs_[i]->reset(seeds_[i], observation);
    ended_[i] = 0;
    reward = 0.0;
    terminated = truncated = false;
    return;
  }
  const StepResult r = envs_[i]->step(action, observation);
  reward = r.reward;
  terminated = r.terminated;
  truncated = r.truncated;
  ended_[i] = r.terminated || r.truncated ? 1 : 0;
}

void VectorEnv::step(std::span<const float> actions, std::span<float> observations,
                     std::span<double> rewards, std::span<bool> terminated,
                     std::span<bool> truncated) {
  const std::size_t n = envs_.size(), obs_size = spec().observation_space.size(),
                    act_size = spec().action_space.size();
  check_size("actions", actions.size(), n * act_size);
  check_size("observation buffer", observations.size(), n * obs_size);
  check_size("rewards buffer", rewards.size(), n);
  check_size("terminated buffer", terminated.size(), n);
  check_size("truncated buffer", truncated.size(), n);
  if (!started_) {
    throw std::logic_error(spec().id + ": step() called before reset(); call reset() first");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (ended_[i] != 0) continue;  // its action is ignored: it resets
    try {
      envs_[i]->check_action(actions.subspan(i * act_size, act_size));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("sub-env " + std::to_string(i) + ": " + e.what());
    }
  }

  // A sub-env's failure is rethrown after the loop (exceptions must not leave an OpenMP region);
  // the lowest index wins, whatever the threads' timing.
  std::vector<std::exception_ptr> errors(n);
  const long count = static_cast<long>(n);
#pragma omp parallel for num_threads(num_threads_) schedule(static) if (num_threads_ > 1)
  for (long k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    try {
      step_one(i, actions.subspan(i * act_size, act_size),
               observations.subspan(i * obs_size, obs_size), rewards[i], terminated[i],
               truncated[i]);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace aerl::python

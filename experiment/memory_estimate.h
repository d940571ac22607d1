#pragma once
/// @file The memory a run will allocate, computed from its resolved configuration before anything
/// is allocated, so that a configuration too large for the machine is refused naming its keys.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace aerl {

/// A run's memory, in bytes, by what holds it.
struct MemoryEstimate {
  /// The learner's networks, their targets, gradients and Adam moments, and the population's
  /// actors (actor_hidden, critic_hidden, population_size).
  double networks = 0.0;
  double batch = 0.0;   ///< One minibatch's activations and gradients (batch_size × the widths).
  double buffer = 0.0;  ///< The replay buffer (buffer_size transitions), or PPO's rollout.
  /// Everything.
  [[nodiscard]] double total() const { return networks + batch + buffer; }
  /// "about 3.6 GB: replay buffer 3.6 GB (buffer_size=100000000), networks …", largest first,
  /// naming the keys of each part as `config` holds them.
  [[nodiscard]] std::string describe(const nlohmann::ordered_json& config) const;
};

/// The estimate for a resolved configuration (config.json's "config") on an environment with
/// `obs` observation and `act` action components.
MemoryEstimate estimate_memory(const nlohmann::ordered_json& config, int obs, int act);

/// This machine's physical memory in bytes.
double physical_memory();

/// Throws std::invalid_argument naming the keys and the bytes when `estimate` exceeds
/// `available` bytes.
void require_memory(const MemoryEstimate& estimate, const nlohmann::ordered_json& config,
                    double available);

}  // namespace aerl

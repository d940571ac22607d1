#include "core/mlp_policy.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aerl {

MlpPolicy::MlpPolicy(std::shared_ptr<Mlp> net, std::size_t observation_size, Box action_space,
                     std::optional<ObservationNormalizer> normalizer)
    : net_(std::move(net)),
      space_(std::move(action_space)),
      normalizer_(std::move(normalizer)),
      normalized_(normalizer_ ? observation_size : 0) {
  if (normalizer_ && static_cast<std::size_t>(normalizer_->mean.size()) != observation_size) {
    throw std::invalid_argument(
        "observation normaliser of " + std::to_string(normalizer_->mean.size()) +
        " components, the environment has " + std::to_string(observation_size));
  }
  if (static_cast<std::size_t>(net_->input_size()) != observation_size ||
      static_cast<std::size_t>(net_->output_size()) != space_.size()) {
    throw std::invalid_argument("policy network maps " + std::to_string(net_->input_size()) +
                                " → " + std::to_string(net_->output_size()) +
                                ", the environment needs " + std::to_string(observation_size) +
                                " → " + std::to_string(space_.size()));
  }
  for (std::size_t i = 0; i < space_.size(); ++i) {
    if (!std::isfinite(space_.low[i]) || !std::isfinite(space_.high[i])) {
      throw std::invalid_argument("policy network needs a bounded action box, got " +
                                  space_.describe());
    }
  }
}

void MlpPolicy::act(std::span<const float> observation, std::span<float> action) {
  if (normalizer_) {
    normalizer_->apply(observation, normalized_);
    net_->forward(normalized_, action);
  } else {
    net_->forward(observation, action);
  }
  scale_to_box(space_, action);
}

}  // namespace aerl

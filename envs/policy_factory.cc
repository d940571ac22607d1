#include "envs/policy_factory.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/checkpoint.h"
#include "core/mlp_policy.h"

namespace aerl {

std::unique_ptr<Policy> make_policy(std::string_view name, const EnvEntry& entry, bool force,
                                    std::string_view force_flag) {
  if (name == "zero") return std::make_unique<ZeroPolicy>();
  if (name == "random") return std::make_unique<RandomPolicy>(entry.spec()->action_space);
  if (name == "heuristic") return make_heuristic(entry.id);
  const std::filesystem::path path(name);
  if (!std::filesystem::exists(path)) {
    // A name with a directory or an extension is taken for a file.
    if (path.has_parent_path() || path.has_extension()) {
      throw std::invalid_argument("policy file '" + std::string(name) + "' not found");
    }
    throw std::invalid_argument("unknown policy '" + std::string(name) +
                                "'; expected zero, random, heuristic or a checkpoint file");
  }
  Checkpoint checkpoint = load_checkpoint(path);
  if (!checkpoint.env_id.empty() && checkpoint.env_id != entry.id && !force) {
    throw std::invalid_argument("checkpoint '" + std::string(name) + "' was trained on " +
                                checkpoint.env_id + ", not " + entry.id + "; pass " +
                                std::string(force_flag) + " to use it anyway");
  }
  const auto spec = entry.spec();
  return std::make_unique<MlpPolicy>(std::make_shared<Mlp>(std::move(checkpoint.net)),
                                     spec->observation_space.size(), spec->action_space,
                                     std::move(checkpoint.normalizer));
}

}  // namespace aerl

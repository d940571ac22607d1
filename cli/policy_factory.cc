#include "cli/policy_factory.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/checkpoint.h"
#include "core/mlp_policy.h"

namespace aerl::cli {

std::unique_ptr<Policy> make_policy(std::string_view name, const EnvEntry& entry) {
  if (name == "zero") return std::make_unique<ZeroPolicy>();
  if (name == "random") return std::make_unique<RandomPolicy>(entry.spec()->action_space);
  if (name == "heuristic") return make_heuristic(entry.id);
  const std::filesystem::path path(name);
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument("unknown policy '" + std::string(name) +
                                "'; expected zero, random, heuristic or a checkpoint file");
  }
  const auto spec = entry.spec();
  return std::make_unique<MlpPolicy>(std::make_shared<Mlp>(load_checkpoint(path)),
                                     spec->observation_space.size(), spec->action_space);
}

}  // namespace aerl::cli

#pragma once
/// @file A policy that replays the actions of a CSV file, as `aerl rollout --actions` runs it.

#include <filesystem>
#include <vector>

#include "core/policy.h"

namespace aerl::cli {

/// Acts with the rows of a CSV file in order, across episodes: each row's action_0 … action_{m-1}
/// columns (other columns are ignored, so a `--trace` file replays as it was recorded).
class ActionReplay final : public Policy {
 public:
  /// Reads `path` for actions of `action_size` elements. Throws std::runtime_error naming the file
  /// when it cannot be read, lacks an action column or holds no row.
  ActionReplay(const std::filesystem::path& path, std::size_t action_size);
  /// Writes the next row's action; throws std::runtime_error when every row was used.
  void act(std::span<const float> observation, std::span<float> action) override;

 private:
  std::filesystem::path path_;
  std::vector<std::vector<float>> actions_;
  std::size_t next_ = 0;
};

}  // namespace aerl::cli

#pragma once
/// @file The per-step trace CSV of `aerl rollout --trace`.

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <span>

#include "core/env.h"

namespace aerl::cli {

/// Writes `episode,t,obs_0..,action_0..,reward,terminated,truncated`, one row per step, where
/// `obs` is the observation before that row's action.
///
/// Rows go to a temporary file beside `path` that commit() renames onto it, so `path` is never
/// left half-written; a writer destroyed without commit() removes its temporary file.
class TraceCsv {
 public:
  /// Opens the temporary file and writes the header. Throws std::invalid_argument when `path` is
  /// a directory or its directory does not exist, std::runtime_error when it cannot be written.
  TraceCsv(std::filesystem::path path, std::size_t observation_size, std::size_t action_size);
  ~TraceCsv();
  TraceCsv(const TraceCsv&) = delete;
  TraceCsv& operator=(const TraceCsv&) = delete;

  /// Appends the row of step `t` of episode `episode`.
  void write(int episode, int t, std::span<const float> observation, std::span<const float> action,
             const StepResult& result);
  /// Flushes, closes and renames the file onto its path; throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace aerl::cli

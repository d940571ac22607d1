#pragma once
/// @file The one lookup of the suite's data directory (models, presets, policies, references).

#include <filesystem>
#include <string_view>

namespace aerl {

/// The data directory: $AERL_DATA_DIR when it is set and not empty, else the source tree's
/// data/ this build was configured from.
std::filesystem::path data_dir();

/// `relative` (e.g. "models/hopper.xml", "presets") under data_dir().
std::filesystem::path data_path(std::string_view relative);

}  // namespace aerl

#pragma once
/// @file Writing a file so that it is never seen half-written.

#include <filesystem>
#include <string_view>

namespace aerl {

/// Writes `content` to a temporary file beside `path`, then renames it onto `path`: readers see
/// the old file or the new one, never a part. Throws std::runtime_error naming `path` on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace aerl

#pragma once
/// @file What `aerl --version` prints.

#include <string>

namespace aerl::cli {

/// The version, git revision, build type, the kernels the products run on and the libraries'
/// versions and the data directory in use, one fact a line.
std::string version_text();

}  // namespace aerl::cli

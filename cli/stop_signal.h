#pragma once
/// @file SIGINT and SIGTERM as a polite stop request for long runs.

#include <atomic>

namespace aerl::cli {

/// Installs handlers for SIGINT and SIGTERM that set the returned flag (a second signal of
/// either kind then ends the process at once, as usual). Long loops poll the flag.
const std::atomic<bool>& install_stop_handlers();

}  // namespace aerl::cli

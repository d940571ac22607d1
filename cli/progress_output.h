#pragma once
/// @file How `aerl train` and `aerl compare` report a run's progress.

#include "run/trainer.h"

namespace aerl::cli {

/// A line rewritten in place when stderr is a terminal; else one line per evaluation, for logs.
ProgressOutput stderr_progress();

}  // namespace aerl::cli

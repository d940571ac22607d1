#include "cli/progress_output.h"

#include <unistd.h>

namespace aerl::cli {

ProgressOutput stderr_progress() {
  return ::isatty(STDERR_FILENO) == 1 ? ProgressOutput::terminal : ProgressOutput::lines;
}

}  // namespace aerl::cli

#include "cli/progress_output.h"

#include <unistd.h>

#include <stdexcept>

namespace aerl::cli {

ProgressOutput stderr_progress() {
  return ::isatty(STDERR_FILENO) == 1 ? ProgressOutput::terminal : ProgressOutput::lines;
}

ProgressOutput progress_output(const std::string& name) {
  if (name == "auto") return stderr_progress();
  if (name == "terminal") return ProgressOutput::terminal;
  if (name == "lines") return ProgressOutput::lines;
  if (name == "none") return ProgressOutput::none;
  throw std::invalid_argument("--progress " + name + ": expected auto, terminal, lines or none");
}

}  // namespace aerl::cli

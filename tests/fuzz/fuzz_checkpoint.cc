// libFuzzer target: the checkpoint reader. Any input must load or be refused with a
// std::runtime_error naming the problem.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "core/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const aerl::Checkpoint checkpoint =
        aerl::parse_checkpoint(std::span<const unsigned char>(data, size), "fuzz.ckpt");
    (void)checkpoint.net.parameter_count();
  } catch (const std::runtime_error&) {
  }
  return 0;
}

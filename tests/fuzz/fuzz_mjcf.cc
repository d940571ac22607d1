// libFuzzer target: the MJCF loader, from the file's text to the parsed model (not the Bullet
// world). Any input must load or be refused with a ModelError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "envs/bullet/mjcf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const aerl::mjcf::Model model =
        aerl::mjcf::parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.xml");
    (void)model.total_mass();
  } catch (const aerl::mjcf::ModelError&) {
  }
  return 0;
}

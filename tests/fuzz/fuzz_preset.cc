// libFuzzer target: the preset parser and `--set key=value`. The input is written as a preset
// file (beside a base preset it may name) and applied to fields of every kind a config has; its
// first line is also applied as one `--set` assignment. Any input must apply or be refused with
// a std::invalid_argument.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "algos/presets.h"

namespace {

namespace fs = std::filesystem;

// One field of each type the configs use.
struct Fields {
  int count = 0;
  long steps = 0;
  float rate = 0;
  double fraction = 0;
  bool flag = false;
  std::vector<int> widths;
  aerl::Activation activation = aerl::Activation::relu;

  aerl::ConfigFields fields() {
    return {aerl::config_field("batch_size", count),
            aerl::config_field("steps", steps),
            aerl::config_field("actor_lr", rate),
            aerl::config_field("elite_fraction", fraction),
            aerl::config_field("early_termination", flag),
            aerl::config_field("actor_hidden", widths),
            aerl::config_field("actor_activation", activation)};
  }
};

// This process's directory of preset files, with a base preset the input may name: in memory
// (/dev/shm) where there is one, since rewriting a file on ext4 waits for the disk. Kept for the
// whole process (never freed, so that the exit handler that removes it can still read it).
const fs::path& preset_dir() {
  static const fs::path* const dir =
      [] {
        const fs::path parent =
            fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
        auto* d = new fs::path(parent / ("aerl_fuzz_preset_" + std::to_string(::getpid())));
        fs::create_directories(*d);
        std::ofstream(*d / "td3.yml")
            << "defaults:\n  batch_size: 100\nenvs:\n  Pendulum-v1:\n    actor_lr: 0.001\n";
        // Removed when the fuzzer exits normally (after a crash it stays beside the crashing
        // input).
        std::atexit([] {
          std::error_code ignored;
          fs::remove_all(preset_dir(), ignored);
        });
        return d;
      }();
  return *dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fs::path file = preset_dir() / "fuzz.yml";
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  static const std::vector<std::string> env_ids = {"Pendulum-v1", "HopperBulletEnv-v0"};
  Fields values;
  aerl::ConfigFields fields = values.fields();
  try {
    aerl::apply_preset(file, "Pendulum-v1", env_ids, fields);
  } catch (const std::invalid_argument&) {
  }
  try {
    aerl::apply_override(fields, text.substr(0, text.find('\n')));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

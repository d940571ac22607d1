#include "core/data_dir.h"

#include <cstdlib>
#include <utility>

namespace aerl {
namespace {

std::filesystem::path& default_data_dir() {
  static std::filesystem::path dir(AERL_DEFAULT_DATA_DIR);
  return dir;
}

}  // namespace

std::filesystem::path data_dir() {
  const char* env = std::getenv("AERL_DATA_DIR");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env) : default_data_dir();
}

void set_default_data_dir(std::filesystem::path dir) { default_data_dir() = std::move(dir); }

std::filesystem::path data_path(std::string_view relative) { return data_dir() / relative; }

}  // namespace aerl

#include "core/data_dir.h"

#include <cstdlib>

namespace aerl {

std::filesystem::path data_dir() {
  const char* env = std::getenv("AERL_DATA_DIR");
  return std::filesystem::path(env != nullptr && *env != '\0' ? env : AERL_DEFAULT_DATA_DIR);
}

std::filesystem::path data_path(std::string_view relative) { return data_dir() / relative; }

}  // namespace aerl

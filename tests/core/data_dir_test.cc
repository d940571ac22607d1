// The data directory's lookup order: $AERL_DATA_DIR, then the default a package set, then the
// build's.

#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace aerl {
namespace {

/// Restores $AERL_DATA_DIR and the default when a test ends.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* env = std::getenv("AERL_DATA_DIR");
    saved_env_ = env != nullptr ? std::optional<std::string>(env) : std::nullopt;
    unsetenv("AERL_DATA_DIR");
    saved_default_ = data_dir();  // the default in force, to restore
  }
  void TearDown() override {
    set_default_data_dir(saved_default_);
    if (saved_env_) {
      setenv("AERL_DATA_DIR", saved_env_->c_str(), 1);
    } else {
      unsetenv("AERL_DATA_DIR");
    }
  }

 private:
  std::optional<std::string> saved_env_;
  std::filesystem::path saved_default_;
};

TEST_F(DataDirTest, DefaultIsTheBuildsDataDirectory) {
  EXPECT_EQ(data_dir(), std::filesystem::path(AERL_SOURCE_DATA_DIR));
  EXPECT_EQ(data_path("presets"), std::filesystem::path(AERL_SOURCE_DATA_DIR) / "presets");
}

TEST_F(DataDirTest, SetDefaultReplacesTheBuildsDirectory) {
  set_default_data_dir("/opt/pkg/aerl/data");
  EXPECT_EQ(data_dir(), std::filesystem::path("/opt/pkg/aerl/data"));
  EXPECT_EQ(data_path("models/hopper.xml"),
            std::filesystem::path("/opt/pkg/aerl/data/models/hopper.xml"));
}

TEST_F(DataDirTest, EnvironmentVariableWinsOverTheDefault) {
  set_default_data_dir("/opt/pkg/aerl/data");
  setenv("AERL_DATA_DIR", "/srv/my-data", 1);
  EXPECT_EQ(data_dir(), std::filesystem::path("/srv/my-data"));
  setenv("AERL_DATA_DIR", "", 1);  // empty counts as unset
  EXPECT_EQ(data_dir(), std::filesystem::path("/opt/pkg/aerl/data"));
}

}  // namespace
}  // namespace aerl

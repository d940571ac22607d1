#pragma once
/// @file A test fixture with a fresh directory of its own.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace aerl::testing {

/// Gives each test `dir_`: an empty directory under the system's temporary one, named after the
/// process (several checkouts may run their tests at once) and the test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aerl_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;  ///< The test's directory.
};

}  // namespace aerl::testing

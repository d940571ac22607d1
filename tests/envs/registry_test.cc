#include "envs/registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace aerl {
namespace {

TEST(RegistryTest, EveryEntryBuildsAnEnvWithItsSpec) {
  ASSERT_FALSE(env_entries().empty());
  for (const EnvEntry& entry : env_entries()) {
    const auto env = make_env(entry.id);
    EXPECT_EQ(env->spec().id, entry.id);
    EXPECT_EQ(&env->spec(), entry.spec().get()) << "spec is shared, not copied";
    EXPECT_GT(env->spec().max_episode_steps, 0);
  }
}

TEST(RegistryTest, UnknownIdListsTheKnownOnes) {
  try {
    make_env("Pendulum-v0");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'Pendulum-v0'"), std::string::npos) << message;
    for (const EnvEntry& entry : env_entries()) {
      EXPECT_NE(message.find(entry.id), std::string::npos) << message;
    }
  }
}

TEST(RegistryTest, HeuristicIsRefusedWhereThereIsNone) {
  try {
    make_heuristic("Pendulum-v1");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no heuristic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerl

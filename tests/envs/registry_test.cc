#include "envs/registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "envs/bullet/robot_env.h"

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

TEST(RegistryTest, EveryBulletEntryAndOnlyThoseBuildsARobot) {
  int robots = 0;
  for (const EnvEntry& entry : env_entries()) {
    EXPECT_EQ(entry.make_robot != nullptr, entry.spec()->engine == "bullet") << entry.id;
    if (entry.make_robot == nullptr) continue;
    const auto robot = entry.make_robot();
    EXPECT_EQ(&robot->spec(), entry.spec().get()) << entry.id;
    const auto actions = static_cast<int>(robot->spec().action_space.size());
    for (int k = 0; k < actions; ++k) {
      EXPECT_LT(robot->actuated_joint(k), static_cast<int>(robot->world().joints().size()));
      EXPECT_GT(robot->torque_scale(k), 0.0);
    }
    EXPECT_EQ(robot->medium().has_value(), entry.id == "SwimmerBulletEnv-v0") << entry.id;
    ++robots;
  }
  EXPECT_EQ(robots, 5);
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

// Presets and `--set` overrides reaching config fields, and their errors.

#include "algos/presets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "algos/td3.h"
#include "experiment/training_loop.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kEnvIds = {"Pendulum-v1", "MountainCarContinuous-v0"};

class PresetsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() /
            ("aerl_preset_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yml");
    fields_ = config_.fields();
    fields_ = concat(std::move(fields_), trainer_.fields());
  }
  void TearDown() override { fs::remove(file_); }
  void write(const std::string& text) { std::ofstream(file_) << text; }
  void expect_error(const std::string& env, const std::string& needle) {
    try {
      apply_preset(file_, env, kEnvIds, fields_);
      FAIL() << "accepted; expected: " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }

  fs::path file_;
  Td3Config config_;
  TrainingLoopConfig trainer_;
  ConfigFields fields_;
};

TEST_F(PresetsTest, DefaultsThenEnvOverrides) {
  write(
      "defaults:\n  batch_size: 100\n  tau: 0.01\n  eval_every: 777\nenvs:\n  Pendulum-v1:\n    "
      "tau: 0.02\n    actor_hidden: [64, 32]\n");
  apply_preset(file_, "Pendulum-v1", kEnvIds, fields_);
  EXPECT_EQ(config_.base.batch_size, 100);
  EXPECT_FLOAT_EQ(config_.base.tau, 0.02f);
  EXPECT_EQ(config_.base.actor_hidden, (std::vector<int>{64, 32}));
  EXPECT_EQ(trainer_.eval_every, 777);
  Td3Config other;
  ConfigFields other_fields = other.fields();
  write("defaults:\n  tau: 0.01\nenvs:\n  Pendulum-v1:\n    tau: 0.02\n");
  apply_preset(file_, "MountainCarContinuous-v0", kEnvIds, other_fields);
  EXPECT_FLOAT_EQ(other.base.tau, 0.01f);
}

TEST_F(PresetsTest, UnknownKeyIsNamedWithFileAndLine) {
  write("defaults:\n  batch_size: 100\n  bacth_size: 3\n");
  expect_error("Pendulum-v1", "unknown key 'bacth_size'");
  expect_error("Pendulum-v1", "line 3");
  expect_error("Pendulum-v1", file_.string());
}

TEST_F(PresetsTest, BadValueIsNamed) {
  write("envs:\n  Pendulum-v1:\n    batch_size: many\n");
  expect_error("Pendulum-v1", "bad value 'many' for 'batch_size': expected an integer");
  write("defaults:\n  actor_activation: swish\n");
  expect_error("Pendulum-v1", "actor_activation");
}

TEST_F(PresetsTest, UnknownSectionAndMalformedYaml) {
  write("default:\n  tau: 0.1\n");
  expect_error("Pendulum-v1", "unknown section 'default'");
  write("defaults:\n  tau: [0.1\n");
  expect_error("Pendulum-v1", "line");
  fs::remove(file_);
  expect_error("Pendulum-v1", "not found");
}

TEST_F(PresetsTest, EnvKeyThatIsNoEnvIdIsNamedWithTheKnownIds) {
  write("defaults:\n  tau: 0.01\nenvs:\n  Pendulm-v1:\n    tau: 0.02\n");
  expect_error("Pendulum-v1",
               "line 4: 'Pendulm-v1' under envs is no env id; known ids: Pendulum-v1, "
               "MountainCarContinuous-v0");
  expect_error("MountainCarContinuous-v0", "Pendulm-v1");
}

TEST_F(PresetsTest, DuplicateKeysAreRefusedNamingBothLines) {
  write("defaults:\n  tau: 0.01\n  gamma: 0.9\n  tau: 0.02\n");
  expect_error("Pendulum-v1", "defaults: key 'tau' appears twice (lines 2 and 4)");
  write("envs:\n  Pendulum-v1:\n    tau: 0.01\n  Pendulum-v1:\n    tau: 0.02\n");
  expect_error("Pendulum-v1", "envs: key 'Pendulum-v1' appears twice (lines 2 and 4)");
  write("defaults:\n  tau: 0.01\ndefaults:\n  tau: 0.02\n");
  expect_error("Pendulum-v1", "key 'defaults' appears twice (lines 1 and 3)");
}

TEST_F(PresetsTest, BaseChainThatLoopsIsRefused) {
  const fs::path other =
      file_.parent_path() / ("aerl_preset_loop_" + file_.stem().string() + ".yml");
  std::ofstream(other) << "base: " << file_.stem().string() << "\n";
  write("base: " + other.stem().string() + "\n");
  expect_error("Pendulum-v1", "leads back to");
  fs::remove(other);
}

TEST_F(PresetsTest, SetOverridesAnyFieldAndRefusesBadOnes) {
  apply_override(fields_, "critic_hidden=[16, 16]");
  apply_override(fields_, "exploration_noise=0.3");
  apply_override(fields_, "steps=1234");
  EXPECT_EQ(config_.base.critic_hidden, (std::vector<int>{16, 16}));
  EXPECT_FLOAT_EQ(config_.exploration_noise, 0.3f);
  EXPECT_EQ(trainer_.steps, 1234);
  EXPECT_THROW(apply_override(fields_, "nonsense"), std::invalid_argument);
  EXPECT_THROW(apply_override(fields_, "=3"), std::invalid_argument);
  try {
    apply_override(fields_, "gama=0.9");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'gama'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << "lists the known keys";
  }
  EXPECT_THROW(apply_override(fields_, "policy_delay=2.5"), std::invalid_argument);
}

// A layer-norm key takes a boolean (every hidden layer or none) or flags from the first hidden
// layer on, the last one for every deeper layer; config.json records the form given.
TEST_F(PresetsTest, LayerNormTakesABooleanOrFlagsFromTheFirstHiddenLayerOn) {
  EXPECT_EQ(to_json(fields_)["critic_layer_norm"], false);
  EXPECT_EQ(config_.base.critic_layer_norm.flags(2), (std::vector<bool>{false, false}));
  apply_override(fields_, "critic_layer_norm=true");
  EXPECT_EQ(config_.base.critic_layer_norm.flags(2), (std::vector<bool>{true, true}));
  apply_override(fields_, "critic_layer_norm=[false, true]");
  EXPECT_EQ(to_json(fields_)["critic_layer_norm"], nlohmann::ordered_json::parse("[false, true]"));
  EXPECT_EQ(config_.base.critic_layer_norm.flags(2), (std::vector<bool>{false, true}));
  EXPECT_EQ(config_.base.critic_layer_norm.flags(3), (std::vector<bool>{false, true, true}));
  EXPECT_EQ(config_.base.critic_layer_norm.flags(1), std::vector<bool>{false});
  EXPECT_THROW(apply_override(fields_, "critic_layer_norm=[]"), std::invalid_argument);
  EXPECT_THROW(apply_override(fields_, "critic_layer_norm=[1.5]"), std::invalid_argument);
  EXPECT_THROW(apply_override(fields_, "critic_layer_norm=often"), std::invalid_argument);
}

}  // namespace
}  // namespace aerl

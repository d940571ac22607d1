// PyBullet's WalkerBase task logic on every Bullet robot: spaces, reset state, observation
// bounds, the reward terms against their formulas, determinism, out-of-box actions and the
// truncation of an exploding simulation.

#include "envs/bullet/locomotion_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <ostream>
#include <vector>

#include "core/rng.h"
#include "envs/bullet/ant.h"
#include "envs/bullet/half_cheetah.h"
#include "envs/bullet/hopper.h"
#include "envs/bullet/walker2d.h"
#include "envs/registry.h"

namespace aerl {
namespace {

template <class R>
std::unique_ptr<LocomotionEnv> make_task() {
  return std::make_unique<R>();
}

struct Robot {
  const char* id;
  std::size_t observations, actions, feet;
  double threshold;
  std::unique_ptr<LocomotionEnv> (*make)();
};

// Names the robot in test listings instead of dumping its bytes.
void PrintTo(const Robot& robot, std::ostream* out) { *out << robot.id; }

class LocomotionTaskTest : public ::testing::TestWithParam<Robot> {
 protected:
  void SetUp() override {
    env_ = GetParam().make();
    obs_.resize(env_->spec().observation_space.size());
    action_.resize(env_->spec().action_space.size());
  }

  // The parts' mean (x, y) as PyBullet counts them: body COMs, joint pivots, the floor's origin,
  // at the poses PyBullet reports (links as cached when the last substep began).
  double distance_to_target() const {
    const MultibodyWorld& w = env_->world();
    double x = 0.0, y = 0.0;
    for (std::size_t b = 0; b < w.bodies().size(); ++b) {
      x += w.reported_com_transform(static_cast<int>(b)).getOrigin().x();
      y += w.reported_com_transform(static_cast<int>(b)).getOrigin().y();
    }
    for (std::size_t j = 0; j < w.joints().size(); ++j) {
      x += w.reported_joint_pivot(static_cast<int>(j)).x();
      y += w.reported_joint_pivot(static_cast<int>(j)).y();
    }
    const double parts = static_cast<double>(w.bodies().size() + w.joints().size() + 1);
    return std::hypot(1000.0 - x / parts, y / parts);
  }

  std::unique_ptr<LocomotionEnv> env_;
  std::vector<float> obs_, action_;
};

TEST_P(LocomotionTaskTest, SpecIsPyBullets) {
  const EnvSpec& spec = env_->spec();
  EXPECT_EQ(spec.id, GetParam().id);
  EXPECT_EQ(spec.engine, "bullet");
  EXPECT_EQ(spec.observation_space.size(), GetParam().observations);
  EXPECT_EQ(spec.action_space.size(), GetParam().actions);
  EXPECT_EQ(spec.max_episode_steps, 1000);
  EXPECT_EQ(spec.reward_threshold, GetParam().threshold);
  EXPECT_EQ(spec.action_space.low, std::vector<float>(GetParam().actions, -1.0f));
  EXPECT_EQ(spec.observation_space.high, std::vector<float>(GetParam().observations, 5.0f));
  EXPECT_EQ(GetParam().observations, 8 + 2 * GetParam().actions + GetParam().feet);
}

TEST_P(LocomotionTaskTest, ResetPutsEachJointWithinATenthOfARadianAtRest) {
  const MultibodyWorld& w = env_->world();
  bool moved = false;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env_->reset(seed, obs_);
    EXPECT_EQ(obs_[0], 0.0f);          // height relative to the height at reset
    EXPECT_NEAR(obs_[1], 0.0f, 1e-3);  // the target lies straight ahead
    EXPECT_NEAR(obs_[2], 1.0f, 1e-6);
    for (int i = 3; i < 6; ++i) EXPECT_EQ(obs_[i], 0.0f);
    for (std::size_t k = 0; k < action_.size(); ++k) {
      const JointInfo& j = w.joints()[env_->actuated_joint(static_cast<int>(k))];
      const double q = 0.5 * (j.lower + j.upper) + 0.5 * obs_[8 + 2 * k] * (j.upper - j.lower);
      EXPECT_LE(std::abs(q), 0.1 + 1e-6);
      EXPECT_NEAR(q, w.joint_position(env_->actuated_joint(static_cast<int>(k))), 1e-6);
      EXPECT_EQ(obs_[8 + 2 * k + 1], 0.0f);
      moved = moved || std::abs(q) > 0.01;
    }
    for (std::size_t f = 0; f < GetParam().feet; ++f)
      EXPECT_EQ(obs_[8 + 2 * action_.size() + f], 0.0f);
  }
  EXPECT_TRUE(moved);
}

TEST_P(LocomotionTaskTest, RewardTermsFollowTheirFormulas) {
  const double dt = env_->world().settings().control_dt;
  const std::size_t n = action_.size();
  Rng rng(7);
  int steps = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    env_->reset(seed, obs_);
    double distance = distance_to_target();
    for (int t = 0; t < 150; ++t) {
      for (float& a : action_) a = static_cast<float>(rng.uniform(-1.2, 1.2));
      const StepResult r = env_->step(action_, obs_);
      const auto& terms = env_->reward_terms();
      for (const float v : obs_) ASSERT_LE(std::abs(v), 5.0f);
      EXPECT_NEAR(r.reward, terms[0] + terms[1] + terms[2] + terms[3], 1e-12);
      EXPECT_TRUE(terms[0] == 1.0 || terms[0] == -1.0);
      // Progress: the change of -distance/dt.
      const double new_distance = distance_to_target();
      EXPECT_NEAR(terms[1], (distance - new_distance) / dt, 1e-6);
      distance = new_distance;
      // Electricity on the unclipped action and the observed speeds; joints at their limits.
      double power = 0.0, squares = 0.0;
      int at_limit = 0;
      bool speeds_clipped = false;
      for (std::size_t k = 0; k < n; ++k) {
        power += std::abs(action_[k] * obs_[8 + 2 * k + 1]);
        squares += action_[k] * action_[k];
        at_limit += std::abs(obs_[8 + 2 * k]) > 0.99f;
        speeds_clipped = speeds_clipped || std::abs(obs_[8 + 2 * k + 1]) >= 5.0f;
      }
      if (!speeds_clipped) {
        EXPECT_NEAR(terms[2], -2.0 * power / n - 0.1 * squares / n, 1e-5);
      }
      EXPECT_DOUBLE_EQ(terms[3], -0.1 * at_limit);
      ++steps;
      if (r.terminated || r.truncated) break;
    }
  }
  EXPECT_GT(steps, 20);
}

TEST_P(LocomotionTaskTest, SameSeedSameEpisodeDifferentSeedAnother) {
  auto other = make_env(GetParam().id);
  std::vector<float> a(obs_.size()), b(obs_.size());
  auto rollout = [this](Env& env, std::uint64_t seed, std::vector<float>& obs) {
    Rng rng(3);
    std::vector<double> trace;
    env.reset(seed, obs);
    for (int t = 0; t < 200; ++t) {
      for (float& x : action_) x = static_cast<float>(rng.uniform(-1.0, 1.0));
      const StepResult r = env.step(action_, obs);
      trace.push_back(r.reward);
      trace.insert(trace.end(), obs.begin(), obs.end());
      if (r.terminated || r.truncated) break;
    }
    return trace;
  };
  const auto first = rollout(*env_, 11, a);
  rollout(*env_, 12, a);  // another episode in between
  EXPECT_EQ(rollout(*env_, 11, a), first);
  EXPECT_EQ(rollout(*other, 11, b), first);
  EXPECT_NE(rollout(*other, 12, b), first);
}

TEST_P(LocomotionTaskTest, ActionsBeyondTheBoxDriveLikeTheBoundButCostMore) {
  auto other = GetParam().make();
  std::vector<float> obs_other(obs_.size());
  env_->reset(5, obs_);
  other->reset(5, obs_other);
  std::vector<float> big(action_.size());
  for (std::size_t k = 0; k < action_.size(); ++k) {
    action_[k] = k % 2 ? 1.0f : -1.0f;
    big[k] = 3.0f * action_[k];
  }
  const StepResult r = env_->step(action_, obs_);
  const StepResult s = other->step(big, obs_other);
  EXPECT_EQ(obs_, obs_other);
  EXPECT_EQ(env_->reward_terms()[1], other->reward_terms()[1]);
  // The stall cost -0.1·mean(a²) grows ninefold; the speed cost threefold.
  EXPECT_LT(s.reward, r.reward);
  EXPECT_NEAR(other->reward_terms()[2], 3.0 * env_->reward_terms()[2] - 0.1 * (9.0 - 3.0), 1e-5);
}

TEST_P(LocomotionTaskTest, ZeroActionNeverSinksThroughTheGround) {
  std::fill(action_.begin(), action_.end(), 0.0f);
  env_->reset(1, obs_);
  const MultibodyWorld& w = env_->world();
  for (int t = 0; t < 300; ++t) {
    const StepResult r = env_->step(action_, obs_);
    for (std::size_t b = 0; b < w.bodies().size(); ++b) {
      ASSERT_GT(w.com_transform(static_cast<int>(b)).getOrigin().z(), 0.02)
          << w.bodies()[b].name << " step " << t;
    }
    if (r.terminated) break;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, LocomotionTaskTest,
    ::testing::Values(Robot{"HopperBulletEnv-v0", 15, 3, 1, 2500.0, &make_task<Hopper>},
                      Robot{"Walker2DBulletEnv-v0", 22, 6, 2, 2500.0, &make_task<Walker2D>},
                      Robot{"HalfCheetahBulletEnv-v0", 26, 6, 6, 3000.0, &make_task<HalfCheetah>},
                      Robot{"AntBulletEnv-v0", 28, 8, 4, 2500.0, &make_task<Ant>}),
    [](const auto& info) {
      std::string id = info.param.id;
      return id.substr(0, id.find("BulletEnv"));
    });

// A one-joint robot in a world whose gravity is `gravity`.
class Exploding final : public LocomotionEnv {
 public:
  explicit Exploding(const std::string& path, double gravity = 9.8)
      : LocomotionEnv(make_spec("Exploding-v0", 1, 0, 1.0),
                      WalkerConfig{.model_file = path,
                                   .torso = "torso",
                                   .power = 1.0,
                                   .joints = {{"spin", 10.0}},
                                   .world = WorldSettings{.gravity = gravity}}) {}

 protected:
  [[nodiscard]] double alive_bonus(double, double) const override { return 1.0; }
};

TEST(LocomotionTaskBadStateTest, ANonFiniteSimulationIsTruncatedAndCounted) {
  const auto path = std::filesystem::temp_directory_path() / "aerl_exploding.xml";
  std::ofstream(path) << R"(<mujoco model="exploding"><worldbody>
    <body name="torso" pos="0 0 2"><joint name="x" type="slide" axis="1 0 0"/><geom size="0.01"/>
      <body name="wheel"><joint name="spin" axis="0 1 0" limited="true" range="-1 1"/><geom size="0.1"/></body>
    </body></worldbody><actuator><motor joint="spin" gear="10"/></actuator></mujoco>)";
  // A NaN entering the simulation (here through gravity) must end the episode, not the program.
  Exploding env(path.string(), std::numeric_limits<double>::quiet_NaN());
  std::vector<float> obs(10), action{1.0f};
  env.reset(0, obs);
  StepResult r;
  int steps = 0;
  do {
    r = env.step(action, obs);
    ++steps;
  } while (!r.truncated && !r.terminated && steps < 10);
  std::filesystem::remove(path);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.truncation, Truncation::non_finite);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(env.bad_states(), 1);
  EXPECT_EQ(steps, 1);
  env.reset(1, obs);  // the next episode starts from a fresh world
  EXPECT_EQ(env.elapsed_steps(), 0);
}

TEST(LocomotionTaskBadStateTest, MotorsMustMatchTheRobotsPowers) {
  const auto path = std::filesystem::temp_directory_path() / "aerl_wrong_gear.xml";
  std::ofstream(path) << R"(<mujoco model="w"><worldbody>
    <body name="torso"><joint name="x" type="slide" axis="1 0 0"/><geom size="0.1"/>
      <body name="wheel"><joint name="spin" axis="0 1 0" limited="true" range="-1 1"/><geom size="0.1"/></body>
    </body></worldbody><actuator><motor joint="spin" gear="5"/></actuator></mujoco>)";
  try {
    Exploding env(path.string());
    FAIL() << "no exception";
  } catch (const mjcf::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 'spin' with gear"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace aerl

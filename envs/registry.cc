#include "envs/registry.h"

#include <array>
#include <stdexcept>

#include "core/nearest_name.h"
#include "envs/box2d/bipedal_walker.h"
#include "envs/box2d/heuristics.h"
#include "envs/box2d/lunar_lander.h"
#include "envs/bullet/ant.h"
#include "envs/bullet/half_cheetah.h"
#include "envs/bullet/hopper.h"
#include "envs/bullet/robot_env.h"
#include "envs/bullet/swimmer.h"
#include "envs/bullet/walker2d.h"
#include "envs/classic/mountain_car_continuous.h"
#include "envs/classic/pendulum.h"
#include "envs/mujoco/ant_v5.h"
#include "envs/mujoco/half_cheetah_v5.h"
#include "envs/mujoco/hopper_v5.h"
#include "envs/mujoco/swimmer_v5.h"
#include "envs/mujoco/walker2d_v5.h"

namespace aerl {
namespace {

template <class E>
std::unique_ptr<Env> make() {
  return std::make_unique<E>();
}

template <class R>
std::unique_ptr<RobotEnv> make_robot() {
  return std::make_unique<R>();
}

template <class P>
std::unique_ptr<Policy> make_policy() {
  return std::make_unique<P>();
}

std::unique_ptr<Env> make_bipedal_walker_hardcore() {
  return std::make_unique<BipedalWalker>(/*hardcore=*/true);
}

const std::array kEntries = {
    EnvEntry{"Pendulum-v1", &Pendulum::make_spec, &make<Pendulum>},
    EnvEntry{"MountainCarContinuous-v0", &MountainCarContinuous::make_spec,
             &make<MountainCarContinuous>},
    EnvEntry{"LunarLanderContinuous-v3", &LunarLander::make_spec, &make<LunarLander>,
             &make_policy<LunarLanderHeuristic>},
    EnvEntry{"BipedalWalker-v3", &BipedalWalker::make_spec, &make<BipedalWalker>,
             &make_policy<BipedalWalkerHeuristic>},
    EnvEntry{"BipedalWalkerHardcore-v3", &BipedalWalker::make_hardcore_spec,
             &make_bipedal_walker_hardcore, &make_policy<BipedalWalkerHeuristic>},
    EnvEntry{"HalfCheetahBulletEnv-v0", &HalfCheetah::make_spec, &make<HalfCheetah>, nullptr,
             &make_robot<HalfCheetah>},
    EnvEntry{"HopperBulletEnv-v0", &Hopper::make_spec, &make<Hopper>, nullptr, &make_robot<Hopper>},
    EnvEntry{"Walker2DBulletEnv-v0", &Walker2D::make_spec, &make<Walker2D>, nullptr,
             &make_robot<Walker2D>},
    EnvEntry{"AntBulletEnv-v0", &Ant::make_spec, &make<Ant>, nullptr, &make_robot<Ant>},
    EnvEntry{"SwimmerBulletEnv-v0", &Swimmer::make_spec, &make<Swimmer>, nullptr,
             &make_robot<Swimmer>},
    EnvEntry{"HalfCheetah-v5", &HalfCheetahV5::make_spec, &make<HalfCheetahV5>},
    EnvEntry{"Hopper-v5", &HopperV5::make_spec, &make<HopperV5>},
    EnvEntry{"Walker2d-v5", &Walker2dV5::make_spec, &make<Walker2dV5>},
    EnvEntry{"Ant-v5", &AntV5::make_spec, &make<AntV5>},
    EnvEntry{"Swimmer-v5", &SwimmerV5::make_spec, &make<SwimmerV5>},
};

std::string known_ids() {
  std::string ids;
  for (const auto& entry : kEntries) ids += (ids.empty() ? "" : ", ") + entry.id;
  return ids;
}

// The entry of `id`, or null.
const EnvEntry* entry_of(std::string_view id) {
  for (const auto& entry : kEntries) {
    if (entry.id == id) return &entry;
  }
  return nullptr;
}

}  // namespace

std::span<const EnvEntry> env_entries() { return kEntries; }

const EnvEntry& find_env(std::string_view id) {
  if (const EnvEntry* entry = entry_of(id)) return *entry;
  std::vector<std::string> ids;
  for (const auto& entry : kEntries) ids.emplace_back(entry.id);
  throw std::invalid_argument("unknown environment id '" + std::string(id) + "'" +
                              did_you_mean(id, ids) + "; known ids: " + known_ids());
}

std::shared_ptr<const EnvSpec> registered_spec(std::string_view id) {
  const EnvEntry* entry = entry_of(id);
  return entry != nullptr ? entry->spec() : nullptr;
}

std::unique_ptr<Env> make_env(std::string_view id) { return find_env(id).make(); }

std::unique_ptr<Policy> make_heuristic(std::string_view id) {
  const EnvEntry& entry = find_env(id);
  if (entry.heuristic == nullptr) {
    std::string with;
    for (const auto& e : kEntries) {
      if (e.heuristic != nullptr) with += (with.empty() ? "" : ", ") + e.id;
    }
    throw std::invalid_argument(
        "environment '" + entry.id + "' has no heuristic controller" +
        (with.empty() ? std::string(" (no environment has one yet)") : "; envs with one: " + with));
  }
  return entry.heuristic();
}

}  // namespace aerl

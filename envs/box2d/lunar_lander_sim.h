#pragma once
/// @file The physics of Gymnasium's LunarLander: the Box2D world with the moon, the lander and
/// its legs, and the engines' impulses. The task (observation, reward, end) is LunarLander's.

#include <box2d/box2d.h>

#include <array>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "envs/box2d/box2d_v23.h"

namespace aerl::box2d {

/// Owns the b2World of one LunarLander episode; reset() builds a fresh world every time.
class LunarLanderSim {
 public:
  static constexpr double kFps = 50.0;               ///< Steps per second.
  static constexpr double kScale = 30.0;             ///< Pixels per metre of Gymnasium's drawing.
  static constexpr double kMainEnginePower = 13.0;   ///< Impulse scale of the main engine.
  static constexpr double kSideEnginePower = 0.6;    ///< Impulse scale of the side engines.
  static constexpr double kInitialRandom = 1000.0;   ///< Bound of the initial push (N).
  static constexpr double kLegAway = 20.0;           ///< Leg offset from the centre (px).
  static constexpr double kLegDown = 18.0;           ///< Leg anchor below the centre (px).
  static constexpr double kLegW = 2.0;               ///< Leg half-width (px).
  static constexpr double kLegH = 8.0;               ///< Leg half-height (px).
  static constexpr double kLegSpringTorque = 40.0;   ///< Maximum torque of the leg motors.
  static constexpr double kSideEngineHeight = 14.0;  ///< Side engine height above the centre (px).
  static constexpr double kSideEngineAway = 12.0;    ///< Side engine offset (px).
  static constexpr double kMainEngineYLocation = 4.0;  ///< Main engine below the centre (px).
  static constexpr double kW = 600.0 / kScale;         ///< Width of the scene (m).
  static constexpr double kH = 400.0 / kScale;         ///< Height of the scene (m).
  static constexpr int kChunks = 11;                   ///< Terrain points.
  static constexpr double kHelipadY = kH / 4.0;        ///< Height of the helipad (m).
  static constexpr float kDt = 1.0f / 50.0f;           ///< Time step given to b2World::Step.
  static constexpr int kVelocityIterations = 6 * 30;   ///< Velocity iterations per step.
  static constexpr int kPositionIterations = 2 * 30;   ///< Position iterations per step.

  /// Engine throttles of one step: main in {0} ∪ [0.5, 1], side in {0} ∪ [0.5, 1] with a
  /// direction of -1 (left engine) or +1 (right engine).
  struct Engines {
    double main = 0.0;            ///< Main engine power.
    double side = 0.0;            ///< Side engine power.
    double side_direction = 0.0;  ///< -1 or +1 when side > 0.
  };

  /// An empty simulator: reset() builds the world.
  LunarLanderSim();
  ~LunarLanderSim();
  LunarLanderSim(const LunarLanderSim&) = delete;
  LunarLanderSim& operator=(const LunarLanderSim&) = delete;

  /// Builds a new world: terrain heights and the initial push are drawn from `rng`, in
  /// Gymnasium's order (12 heights, then the push's x and y).
  void reset(Rng& rng);

  /// The values the last reset drew, in order and in Gymnasium's units: the 12 heights (m),
  /// then the push's x and y (N).
  [[nodiscard]] const std::vector<double>& reset_draws() const { return draws_; }

  /// Applies the engines' impulses for one step; `dispersion` are the two U(-1, 1)/SCALE draws
  /// of the step (drawn by the caller whether or not an engine fires).
  void fire(const Engines& engines, std::array<double, 2> dispersion);

  /// Advances the world by one step of 1/50 s with 180 velocity and 60 position iterations,
  /// with 2.3's joint limits and contact order (box2d_v23.h).
  void step();

  /// The lander body (valid after reset).
  [[nodiscard]] const b2Body& lander() const { return *lander_; }
  /// Whether leg `i` touches the ground, as Gymnasium tracks it: set by any contact that
  /// begins, cleared by any that ends. Leg 0 is Gymnasium's legs[0], on the +x side.
  [[nodiscard]] bool leg_contact(int i) const { return leg_contact_[i]; }
  /// Leg body `i` (valid after reset).
  [[nodiscard]] const b2Body& leg(int i) const { return *legs_[i]; }
  /// True once the lander body itself has touched the ground in this episode.
  [[nodiscard]] bool game_over() const { return game_over_; }
  /// Terrain heights at the 11 chunk points (m); the helipad spans points 4 to 6.
  [[nodiscard]] const std::array<double, kChunks>& terrain_heights() const { return smooth_y_; }
  /// The world itself, for baselines that time b2World::Step alone.
  [[nodiscard]] b2World& world() { return *world_; }

 private:
  class ContactListener : public b2ContactListener {
   public:
    explicit ContactListener(LunarLanderSim& sim) : sim_(sim) {}
    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;

   private:
    LunarLanderSim& sim_;
  };

  void build_terrain(Rng& rng);
  void build_lander(Rng& rng);
  // Draws U(lo, hi) from `rng` and records it in draws_.
  double uniform(Rng& rng, double lo, double hi);

  ContactListener listener_;
  ContactOrderV23 contact_order_;   // the world's contact filter; outlives world_
  std::unique_ptr<b2World> world_;  // owns every body and joint; destroyed before listener_
  b2Body* lander_ = nullptr;
  std::array<b2Body*, 2> legs_{};
  std::array<b2RevoluteJoint*, 2> joints_{};
  std::array<bool, 2> leg_contact_{};
  bool game_over_ = false;
  std::array<double, kChunks> smooth_y_{};
  std::vector<double> draws_;
};

}  // namespace aerl::box2d

#pragma once
/// @file The physics of Gymnasium's BipedalWalker: the Box2D world with the generated terrain
/// (hardcore: stumps, stairs and pits), the walker's hull, legs and motors, and the lidar.
/// The task (observation, reward, end) is BipedalWalker's.

#include <box2d/box2d.h>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "envs/box2d/box2d_v23.h"

namespace aerl::box2d {

/// Owns the b2World of one BipedalWalker episode; reset() builds a fresh world every time.
class BipedalWalkerSim {
 public:
  static constexpr double kFps = 50.0;           ///< Steps per second.
  static constexpr double kScale = 30.0;         ///< Pixels per metre of Gymnasium's drawing.
  static constexpr double kMotorsTorque = 80.0;  ///< Maximum motor torque.
  static constexpr double kSpeedHip = 4.0;       ///< Hip motor speed (rad/s).
  static constexpr double kSpeedKnee = 6.0;      ///< Knee motor speed (rad/s).
  static constexpr double kLidarRange = 160.0 / kScale;  ///< Length of a lidar ray (m).
  static constexpr double kInitialRandom = 5.0;          ///< Bound of the initial push (N).
  static constexpr double kLegDown = -8.0 / kScale;      ///< Hip anchor below the hull centre (m).
  static constexpr double kLegW = 8.0 / kScale;          ///< Upper leg width (m).
  static constexpr double kLegH = 34.0 / kScale;         ///< Leg segment length (m).
  static constexpr double kViewportW = 600.0;            ///< Gymnasium's viewport width (px).
  static constexpr double kViewportH = 400.0;            ///< Gymnasium's viewport height (px).
  static constexpr double kTerrainStep = 14.0 / kScale;  ///< Spacing of terrain points (m).
  static constexpr int kTerrainLength = 200;             ///< Terrain points.
  static constexpr double kTerrainHeight = kViewportH / kScale / 4.0;  ///< Mean ground height.
  static constexpr int kTerrainGrass = 10;            ///< Grass stretches last 5 to 9 steps.
  static constexpr int kTerrainStartpad = 20;         ///< Flat steps at the start.
  static constexpr double kFriction = 2.5;            ///< Friction of the terrain.
  static constexpr int kLidarRays = 10;               ///< Number of lidar rays.
  static constexpr float kDt = 1.0f / 50.0f;          ///< Time step given to b2World::Step.
  static constexpr int kVelocityIterations = 6 * 30;  ///< Velocity iterations per step.
  static constexpr int kPositionIterations = 2 * 30;  ///< Position iterations per step.

  /// An empty simulator: reset() builds the world.
  BipedalWalkerSim();
  ~BipedalWalkerSim();
  BipedalWalkerSim(const BipedalWalkerSim&) = delete;
  BipedalWalkerSim& operator=(const BipedalWalkerSim&) = delete;

  /// Builds a new world: the terrain (with obstacles when `hardcore`) and then the hull's
  /// initial push are drawn from `rng`.
  void reset(Rng& rng, bool hardcore);

  /// The values the last reset drew, in order and in Gymnasium's units: the terrain's draws
  /// (uniform(-1, 1) grass slopes, integers as the integer drawn, random() for a stair's
  /// direction), then the push's x (N). Gymnasium's render-only clouds, drawn between the two
  /// in Gymnasium, are not drawn here.
  [[nodiscard]] const std::vector<double>& reset_draws() const { return draws_; }

  /// Drives joint i (hip 0, knee 0, hip 1, knee 1) at speed SPEED·sign(a_i) with at most
  /// 80·clip(|a_i|, 0, 1) of torque; `action` has 4 finite elements.
  void set_motors(std::span<const float> action);

  /// Advances the world by one step of 1/50 s with 180 velocity and 60 position iterations,
  /// with 2.3's joint limits and contact order (box2d_v23.h).
  void step();

  /// Casts the 10 lidar rays from the hull and writes each closest terrain hit as a fraction
  /// of the range (1 when nothing is hit) into `fractions` (10 elements). Same result as
  /// b2World::RayCast keeping the closest fixture of category bit 1, as Gymnasium does, but
  /// tests only the terrain fixtures the ray can reach, in order along x.
  void lidar(std::span<float> fractions) const;

  /// The hull body (valid after reset).
  [[nodiscard]] const b2Body& hull() const { return *hull_; }
  /// Leg segment i: upper 0, lower 0, upper 1, lower 1 (valid after reset); joint i drives it.
  [[nodiscard]] const b2Body& leg(int i) const { return *legs_[i]; }
  /// Joint i: hip 0, knee 0, hip 1, knee 1 (valid after reset).
  [[nodiscard]] const b2RevoluteJoint& joint(int i) const { return *joints_[i]; }
  /// Whether lower leg `leg` (0 or 1) touches the ground, as Gymnasium tracks it: set by any
  /// contact that begins, cleared by any that ends.
  [[nodiscard]] bool ground_contact(int leg) const { return ground_contact_[leg]; }
  /// True once the hull has touched the ground in this episode.
  [[nodiscard]] bool game_over() const { return game_over_; }
  /// Terrain points (x, y) of the ground line (m).
  [[nodiscard]] const std::vector<b2Vec2>& terrain() const { return terrain_; }
  /// The world itself (bodies, for tests; b2World::Step alone, for baselines).
  [[nodiscard]] b2World& world() { return *world_; }
  /// The world, read-only.
  [[nodiscard]] const b2World& world() const { return *world_; }

 private:
  class ContactListener : public b2ContactListener {
   public:
    explicit ContactListener(BipedalWalkerSim& sim) : sim_(sim) {}
    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;

   private:
    BipedalWalkerSim& sim_;
  };

  // A terrain fixture and its x extent, for the lidar.
  struct LidarTarget {
    float min_x, max_x;
    const b2Fixture* fixture;
  };

  // Draws from `rng` as NumPy's uniform(lo, hi), integers(lo, hi) and random(), recording
  // each value in draws_.
  double uniform(Rng& rng, double lo, double hi);
  int integers(Rng& rng, int lo, int hi);
  double random(Rng& rng);
  void generate_terrain(Rng& rng, bool hardcore);
  void add_terrain_polygon(std::span<const b2Vec2> vertices);
  void index_lidar_targets();
  void build_walker(Rng& rng);

  ContactListener listener_;
  ContactOrderV23 contact_order_;   // the world's contact filter; outlives world_
  std::unique_ptr<b2World> world_;  // owns every body and joint; destroyed before listener_
  std::vector<b2Vec2> terrain_;
  std::vector<LidarTarget> lidar_targets_;  // every terrain fixture, sorted by min_x
  float lidar_target_width_ = 0.0f;         // the widest target's extent
  b2Body* hull_ = nullptr;
  std::array<b2Body*, 4> legs_{};  // upper 0, lower 0, upper 1, lower 1
  std::array<b2RevoluteJoint*, 4> joints_{};
  std::array<bool, 2> ground_contact_{};
  bool game_over_ = false;
  std::vector<double> draws_;
};

}  // namespace aerl::box2d

// BipedalWalkerSim against Gymnasium's scene: terrain generator and obstacles, walker bodies
// and joints, lidar geometry, and Box2D 2.3's waking rule for the motors.

#include "envs/box2d/bipedal_walker_sim.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace aerl::box2d {
namespace {

using Sim = BipedalWalkerSim;
constexpr double kStep = Sim::kTerrainStep;

// Width and height of every polygon of a static body, in terrain steps.
std::vector<std::pair<double, double>> obstacle_sizes(const b2World& world) {
  std::vector<std::pair<double, double>> sizes;
  for (const b2Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->GetType() != b2Shape::e_polygon) continue;
      const auto& poly = *static_cast<const b2PolygonShape*>(f->GetShape());
      float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
      for (int i = 0; i < poly.m_count; ++i) {
        x0 = std::min(x0, poly.m_vertices[i].x), x1 = std::max(x1, poly.m_vertices[i].x);
        y0 = std::min(y0, poly.m_vertices[i].y), y1 = std::max(y1, poly.m_vertices[i].y);
      }
      sizes.emplace_back((x1 - x0) / kStep, (y1 - y0) / kStep);
    }
  }
  return sizes;
}

bool near(double a, double b) { return std::abs(a - b) < 1e-4; }

TEST(BipedalWalkerSimTest, NormalTerrainIsGrassWithAFlatStartPad) {
  Sim sim;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    Rng rng(seed);
    sim.reset(rng, false);
    const auto& terrain = sim.terrain();
    ASSERT_EQ(terrain.size(), 200u);
    for (int i = 0; i < 200; ++i) EXPECT_NEAR(terrain[i].x, i * kStep, 1e-4);
    // Up to the first random draw (point 21) the ground is flat at TERRAIN_HEIGHT.
    for (int i = 0; i <= Sim::kTerrainStartpad; ++i) {
      EXPECT_FLOAT_EQ(terrain[i].y, static_cast<float>(Sim::kTerrainHeight));
    }
    double lo = 1e9, hi = -1e9;
    for (const b2Vec2& p : terrain) lo = std::min<double>(lo, p.y), hi = std::max<double>(hi, p.y);
    EXPECT_LT(hi - lo, 4.0);  // grass only: no stairs, no pits
    EXPECT_GT(hi - lo, 0.05);
    EXPECT_TRUE(obstacle_sizes(sim.world()).empty());
    // 199 edge bodies, the hull and four leg segments.
    EXPECT_EQ(sim.world().GetBodyCount(), 199 + 5);
  }
}

TEST(BipedalWalkerSimTest, HardcoreTerrainHasStumpsStairsAndPits) {
  Sim sim;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    Rng rng(seed);
    sim.reset(rng, true);
    int stumps = 0, stairs = 0, pit_walls = 0, other = 0;
    for (const auto& [w, h] : obstacle_sizes(sim.world())) {
      if (near(w, h) && (near(w, 1) || near(w, 2)))
        ++stumps;
      else if (near(w, 4) && near(h, 1))
        ++stairs;
      else if (near(w, 1) && near(h, 4))
        ++pit_walls;
      else
        ++other;
    }
    EXPECT_GT(stumps, 0) << seed;
    EXPECT_GE(stairs, 3) << seed;  // a flight has 3 or 4 steps
    EXPECT_GT(pit_walls, 0) << seed;
    EXPECT_EQ(pit_walls % 2, 0) << seed;  // walls come in pairs
    EXPECT_EQ(other, 0) << seed;
    // A pit's floor is 4 steps below its rim in the ground line.
    const auto& terrain = sim.terrain();
    bool drop = false;
    for (std::size_t i = 0; i + 1 < terrain.size(); ++i) {
      drop = drop || near((terrain[i].y - terrain[i + 1].y) / kStep, 4.0);
    }
    EXPECT_TRUE(drop) << seed;
  }
}

TEST(BipedalWalkerSimTest, WalkerHasGymnasiumsBodiesAndJoints) {
  Sim sim;
  Rng rng(1);
  sim.reset(rng, false);
  const b2Body& hull = sim.hull();
  const double init_x = kStep * Sim::kTerrainStartpad / 2;
  EXPECT_FLOAT_EQ(hull.GetPosition().x, static_cast<float>(init_x));
  EXPECT_FLOAT_EQ(hull.GetPosition().y, static_cast<float>(Sim::kTerrainHeight + 2 * 34.0 / 30));
  // Hull polygon area in px²: the 36x17 rectangle behind x = 6, then the nose trapezoid.
  const double area_px = 36.0 * 17.0 + 0.5 * (17.0 + 9.0) * 28.0;
  EXPECT_NEAR(hull.GetMass(), 5.0 * area_px / 900.0, 1e-4);
  EXPECT_EQ(hull.GetFixtureList()->GetFilterData().categoryBits, 0x0020);
  EXPECT_EQ(hull.GetFixtureList()->GetFilterData().maskBits, 0x0001);
  EXPECT_EQ(sim.world().GetJointCount(), 4);
  for (int j = 0; j < 4; ++j) {
    const b2RevoluteJoint& joint = sim.joint(j);
    EXPECT_TRUE(joint.IsLimitEnabled());
    EXPECT_TRUE(joint.IsMotorEnabled());
    EXPECT_FLOAT_EQ(joint.GetLowerLimit(), j % 2 == 0 ? -0.8f : -1.6f);
    EXPECT_FLOAT_EQ(joint.GetUpperLimit(), j % 2 == 0 ? 1.1f : -0.1f);
    // pybox2d's reference angle: the hips start at 0 from the legs' ±0.05, the knees at 0.
    const b2Body& parent = j % 2 == 0 ? hull : sim.leg(j - 1);
    EXPECT_FLOAT_EQ(joint.GetReferenceAngle(), sim.leg(j).GetAngle() - parent.GetAngle());
    EXPECT_NEAR(joint.GetReferenceAngle(), j % 2 == 0 ? (j == 0 ? -0.05 : 0.05) : 0.0, 1e-7);
    EXPECT_FLOAT_EQ(joint.GetJointAngle(), 0.0f);
    const b2Body& segment = sim.leg(j);
    const double half_w = (j % 2 == 0 ? 1.0 : 0.8) * 4.0 / 30;
    EXPECT_NEAR(segment.GetMass(), 4.0 * half_w * 17.0 / 30, 1e-6);
    EXPECT_FLOAT_EQ(segment.GetFixtureList()->GetFriction(), 0.2f);
  }
  // Each joint links a segment to the hull (hips) or to the upper segment (knees).
  for (int j = 0; j < 4; ++j) {
    const b2JointEdge* edge = sim.leg(j).GetJointList();
    int links = 0;
    for (; edge != nullptr; edge = edge->next) {
      const b2Body* other = edge->other;
      links += other == (j % 2 == 0 ? &hull : &sim.leg(j - 1)) ||
               (j % 2 == 0 && other == &sim.leg(j + 1));
    }
    EXPECT_EQ(links, j % 2 == 0 ? 2 : 1) << j;
  }
}

TEST(BipedalWalkerSimTest, LidarMeasuresTheGroundBelowTheHull) {
  Sim sim;
  Rng rng(2);
  sim.reset(rng, false);
  std::vector<float> fractions(10);
  sim.lidar(fractions);
  // Ray 0 points straight down onto the flat start pad.
  const double height = sim.hull().GetPosition().y - Sim::kTerrainHeight;
  EXPECT_NEAR(fractions[0], height / Sim::kLidarRange, 1e-5);
  // Ray i leaves at 0.15·i rad from the vertical: a flat ground is height / cos further.
  for (int i = 1; i < 10; ++i) {
    const double along = height / std::cos(0.15 * i);
    if (along < Sim::kLidarRange &&
        sim.hull().GetPosition().x + along * std::sin(0.15 * i) < 20 * kStep) {
      EXPECT_NEAR(fractions[i], along / Sim::kLidarRange, 1e-4) << i;
    }
    EXPECT_GE(fractions[i], 0.0f);
    EXPECT_LE(fractions[i], 1.0f);
  }
}

// Gymnasium's lidar callback on b2World::RayCast: terrain only, each hit clips the ray.
class ReferenceLidar final : public b2RayCastCallback {
 public:
  float fraction = 1.0f;
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float f) override {
    if ((fixture->GetFilterData().categoryBits & 1) == 0) return -1.0f;
    fraction = f;
    return f;
  }
};

TEST(BipedalWalkerSimTest, LidarEqualsTheWorldRayCastOnEveryTerrain) {
  Sim sim;
  std::vector<float> fractions(10);
  int hits = 0;
  for (const bool hardcore : {false, true}) {
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      Rng rng(seed);
      sim.reset(rng, hardcore);
      Rng actions(seed + 50);
      for (int t = 0; t < 300 && !sim.game_over(); ++t) {
        std::vector<float> a(4);
        for (float& v : a) v = static_cast<float>(actions.uniform(-1.0, 1.0));
        a[0] = a[2] = 0.8f;  // keep it moving forward over the obstacles
        sim.set_motors(a);
        sim.step();
        sim.lidar(fractions);
        const b2Vec2 p1 = sim.hull().GetPosition();
        for (int i = 0; i < 10; ++i) {
          const double angle = 1.5 * i / 10.0;
          const b2Vec2 p2(static_cast<float>(p1.x + std::sin(angle) * Sim::kLidarRange),
                          static_cast<float>(p1.y - std::cos(angle) * Sim::kLidarRange));
          ReferenceLidar reference;
          sim.world().RayCast(&reference, p1, p2);
          ASSERT_EQ(fractions[i], reference.fraction) << hardcore << " " << seed << " " << t;
          hits += reference.fraction < 1.0f;
        }
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(BipedalWalkerSimTest, SettingMotorsWakesASleepingWalkerAsBox2D23Did) {
  Sim sim;
  Rng rng(0);
  sim.reset(rng, false);
  const std::vector<float> command{0.5f, -0.5f, 0.5f, -0.5f};
  sim.set_motors(command);
  sim.step();
  // Put the walker to sleep, then repeat the same command: 2.4.1's setters would leave it asleep.
  for (b2Body* b = sim.world().GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b->GetType() == b2_dynamicBody) b->SetAwake(false);
  }
  ASSERT_FALSE(sim.hull().IsAwake());
  sim.set_motors(command);
  EXPECT_TRUE(sim.hull().IsAwake());
  for (int j = 0; j < 4; ++j) {
    EXPECT_TRUE(sim.leg(j).IsAwake()) << j;
    EXPECT_FLOAT_EQ(sim.joint(j).GetMotorSpeed(), (j % 2 == 0 ? 4.0f : -6.0f));
    EXPECT_FLOAT_EQ(sim.joint(j).GetMaxMotorTorque(), 40.0f);
  }
}

TEST(BipedalWalkerSimTest, ResetRecordsTheTerrainsDrawsAndThePush) {
  Sim sim;
  for (const bool hardcore : {false, true}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      Rng rng(seed);
      sim.reset(rng, hardcore);
      const std::vector<double>& draws = sim.reset_draws();
      ASSERT_GT(draws.size(), 100u);
      // The last one is the push (N); before it slopes in [-1, 1), stair coins in [0, 1) and
      // integers (counters, obstacle kinds and sizes, all < 10). The parity test checks their
      // number against Gymnasium's.
      EXPECT_LE(std::abs(draws.back()), Sim::kInitialRandom);
      for (std::size_t i = 0; i + 1 < draws.size(); ++i) {
        const double d = draws[i];
        EXPECT_TRUE(std::abs(d) < 1.0 || (d == std::floor(d) && d >= 1.0 && d < 10.0)) << d;
      }
      // The first is the start pad's counter, integers(5, 10).
      EXPECT_TRUE(draws[0] >= 5.0 && draws[0] < 10.0 && draws[0] == std::floor(draws[0]));
    }
  }
}

TEST(BipedalWalkerSimTest, LimitsActOnlyWhereBox2D23SolvesThem) {
  Sim sim;
  Rng rng(0);
  sim.reset(rng, false);
  const std::vector<float> idle(4, 0.0f);
  sim.set_motors(idle);
  sim.step();
  sim.step();
  // The next step solves a joint's limit only if the joint starts it at or beyond a limit.
  std::array<float, 4> angles{};
  for (int j = 0; j < 4; ++j) angles[j] = sim.joint(j).GetJointAngle();
  sim.step();
  int inside = 0;
  for (int j = 0; j < 4; ++j) {
    const b2RevoluteJoint& joint = sim.joint(j);
    const bool at_limit = angles[j] <= joint.GetLowerLimit() || angles[j] >= joint.GetUpperLimit();
    EXPECT_EQ(joint.IsLimitEnabled(), at_limit) << "joint " << j << " at " << angles[j];
    inside += !at_limit;
  }
  EXPECT_GT(inside, 0);
  // A sleeping walker keeps its limits as they are (changing one would wake it).
  for (b2Body* b = sim.world().GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b->GetType() == b2_dynamicBody) b->SetAwake(false);
  }
  sim.step();
  EXPECT_FALSE(sim.hull().IsAwake());
}

TEST(BipedalWalkerSimTest, ContactsOfAStepAreCreatedInBox2D23sOrder) {
  // The walker starts over a terrain point, so after the first step each foot touches the edge
  // on its left and the edge on its right. 2.3 creates a step's contacts sorted by proxy id
  // (the left edge, built first, before the right one) and each body lists its newest first.
  Sim sim;
  Rng rng(3);
  sim.reset(rng, false);
  const std::vector<float> idle(4, 0.0f);
  sim.set_motors(idle);
  sim.step();
  for (int leg = 1; leg < 4; leg += 2) {
    std::vector<float> edge_x;
    for (const b2ContactEdge* e = sim.leg(leg).GetContactList(); e != nullptr; e = e->next) {
      const b2Fixture* terrain = e->other == &sim.leg(leg) ? nullptr : e->other->GetFixtureList();
      ASSERT_NE(terrain, nullptr);
      ASSERT_EQ(terrain->GetType(), b2Shape::e_edge);
      edge_x.push_back(static_cast<const b2EdgeShape*>(terrain->GetShape())->m_vertex1.x);
    }
    ASSERT_GE(edge_x.size(), 2u) << "leg " << leg;
    EXPECT_TRUE(std::is_sorted(edge_x.rbegin(), edge_x.rend())) << "leg " << leg;
  }
}

TEST(BipedalWalkerSimTest, ResetRebuildsTheWorldWithoutLeftovers) {
  Sim sim;
  Rng first(7);
  sim.reset(first, true);
  const int bodies = sim.world().GetBodyCount();
  const auto terrain = sim.terrain();
  for (int t = 0; t < 50; ++t) sim.step();
  Rng other(8);
  sim.reset(other, false);
  Rng again(7);
  sim.reset(again, true);
  EXPECT_EQ(sim.world().GetBodyCount(), bodies);
  EXPECT_EQ(sim.world().GetJointCount(), 4);
  ASSERT_EQ(sim.terrain().size(), terrain.size());
  for (std::size_t i = 0; i < terrain.size(); ++i) {
    EXPECT_EQ(sim.terrain()[i].x, terrain[i].x);
    EXPECT_EQ(sim.terrain()[i].y, terrain[i].y);
  }
}

}  // namespace
}  // namespace aerl::box2d

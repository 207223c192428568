// perception.collision in lock-step with a rig that plays the state estimator (door_estimate
// every 1 ms at a set angle and velocity) and the obstacle detection (obstacle_set every 20 ms,
// as the hal's ultrasonic array). Proves the ports, that the component passes the library's
// answer through, and that missing or stale obstacle data never reads as free space.
#include "activedoor/collision/collision_component.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "activedoor/collision/register.h"
#include "activedoor/collision/swing_door_collision.h"
#include "test_components.h"

namespace activedoor::collision {
namespace {

using namespace std::chrono_literals;

constexpr double kOpenAngle = 1.2;  // [rad] the component's default open_angle

class Rig final : public runtime::Component {
 public:
  explicit Rig(runtime::ComponentContext c) : Component(std::move(c)) {}

  double angle = 0.3;
  double velocity = 0.0;
  bool estimate_valid = true;
  bool publish_obstacles = true;
  std::vector<msg::Obstacle> obstacles;
  std::vector<msg::CollisionState> states;
  std::vector<msg::ClampingWarning> warnings;

  const msg::CollisionState& last() const { return states.back(); }

 private:
  void Tick() {
    if (publish_obstacles && ticks_ % 20 == 0) {
      msg::ObstacleSet set;
      set.obstacles(obstacles);
      (void)obstacles_out_.Publish(set);
    }
    ++ticks_;
    msg::DoorEstimate e;
    e.position({angle});
    e.velocity({velocity});
    e.acceleration({0.0});
    e.valid(estimate_valid);
    (void)estimate_out_.Publish(e);
  }

  runtime::Output<msg::ObstacleSet> obstacles_out_{*this, "obstacle_set", "control"};
  runtime::Output<msg::DoorEstimate> estimate_out_{*this, "door_estimate", "control"};
  runtime::Input<msg::CollisionState> states_in_{
      *this, "collision_state", "control",
      [this](const msg::CollisionState& s) { states.push_back(s); }};
  runtime::Input<msg::ClampingWarning> warnings_in_{
      *this, "clamping_warning", "control",
      [this](const msg::ClampingWarning& w) { warnings.push_back(w); }};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
  int ticks_ = 0;
};

struct World {
  activedoor::testing::LockstepWorld w;
  Rig& rig;
  CollisionComponent& collision;
  World() : rig(w.Add<Rig>("rig")), collision(w.Add<CollisionComponent>("collision")) {
    EXPECT_TRUE(w.executor.ActivateAll());
  }
};

msg::Obstacle Sphere(std::uint32_t id, Eigen::Vector3d center, double radius,
                     msg::ObstacleSource source = msg::SOURCE_ULTRASONIC) {
  msg::Obstacle o;
  o.id(id);
  o.shape(msg::SHAPE_SPHERE);
  o.pose().position().x(center.x());
  o.pose().position().y(center.y());
  o.pose().position().z(center.z());
  o.pose().orientation().w(1.0);
  o.size().x(radius);
  o.confidence(1.0F);
  o.source(source);
  return o;
}

// The hand of App. D.2.5 on the B-pillar, where the closing edge meets the body.
msg::Obstacle HandOnTheBPillar() {
  msg::Obstacle o;
  o.id(1001);
  o.shape(msg::SHAPE_BOX);
  o.pose().position().x(2.045);
  o.pose().position().y(-0.84);
  o.pose().position().z(0.60);
  o.pose().orientation().w(1.0);
  o.size().x(0.05);
  o.size().y(0.12);
  o.size().z(0.09);
  o.confidence(1.0F);
  o.source(msg::SOURCE_SIMULATION);
  return o;
}

TEST(CollisionComponent, IsRegisteredWithItsPorts) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("perception.collision"), nullptr);
  World world;
  std::vector<std::string> ports;
  for (const auto* p : world.collision.ports()) {
    ports.push_back(p->declared_topic() + (p->is_input() ? " in " : " out ") + p->qos_class());
  }
  EXPECT_EQ(ports, (std::vector<std::string>{"obstacle_set in control", "door_estimate in control",
                                             "collision_state out control",
                                             "clamping_warning out control"}));
}

TEST(CollisionComponent, BadHingeAxisIsAConfigureErrorNamingIt) {
  activedoor::testing::LockstepWorld w;
  auto c = std::make_unique<CollisionComponent>(w.executor.MakeContext("c", "front_left", {}, 1));
  const runtime::Status s = w.executor.Add(std::move(c), {{"hinge_axis", "0 0 0 0 0"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("hinge_axis"), std::string::npos) << s.message();
}

TEST(CollisionComponent, WithoutObstacleDataTheDoorMayNotOpenFurther) {
  World world;
  world.rig.publish_obstacles = false;
  world.w.loop.RunFor(50ms);
  ASSERT_FALSE(world.rig.states.empty());
  const msg::CollisionState& s = world.rig.last();
  EXPECT_FALSE(s.obstacles_known());
  EXPECT_EQ(s.danger_level(), msg::DANGER_STOP);
  EXPECT_EQ(s.zone(), msg::ZONE_UNKNOWN);
  EXPECT_DOUBLE_EQ(s.max_collision_free_position()[0], world.rig.angle);
}

TEST(CollisionComponent, AFreshEmptySetIsFreeSpaceUpToExactlyTheOpenAngleAtEveryAngle) {
  // Exactly: motion control takes any change of phi_obs for a moving obstacle, so the sweep's
  // rounding (angle + (open - angle)) must not leak into it as the door moves.
  World world;
  for (double angle = 0.0; angle < 1.15; angle += 0.0123) {
    world.rig.angle = angle;
    world.w.loop.RunFor(10ms);
    const msg::CollisionState& s = world.rig.last();
    if (!s.obstacles_known()) continue;  // before the first set
    EXPECT_EQ(s.danger_level(), msg::DANGER_NONE);
    EXPECT_EQ(s.max_collision_free_position()[0], kOpenAngle) << "at " << angle << " rad";
  }
}

TEST(CollisionComponent, ObstacleDataThatStopsComingFallsBackToUnknownWithinItsTimeout) {
  World world;
  world.w.loop.RunFor(50ms);
  ASSERT_TRUE(world.rig.last().obstacles_known());
  world.rig.publish_obstacles = false;  // the last set went out at 40 ms
  world.w.loop.RunFor(60ms);            // 110 ms: 70 ms after it, inside obstacle_timeout 0.1 s
  EXPECT_TRUE(world.rig.last().obstacles_known());
  // Unknown by 40 ms + timeout 100 ms + one check period 10 ms + one estimate 1 ms.
  world.w.loop.RunFor(45ms);
  EXPECT_FALSE(world.rig.last().obstacles_known());
  EXPECT_EQ(world.rig.last().danger_level(), msg::DANGER_STOP);
}

TEST(CollisionComponent, AnInvalidEstimateIsUnknownToo) {
  World world;
  world.rig.estimate_valid = false;
  world.w.loop.RunFor(50ms);
  EXPECT_FALSE(world.rig.last().obstacles_known());
  EXPECT_EQ(world.rig.last().danger_level(), msg::DANGER_STOP);
}

TEST(CollisionComponent, PublishesTheLibrarysPhiObsAndTheNearestObstaclesSource) {
  // An echo 0.5 m outboard of the door's middle: in the swept area, so phi_obs < open angle.
  World world;
  const Eigen::Vector3d echo(1.3, -1.45, -0.2);
  world.rig.obstacles = {Sphere(2, echo, 0.12)};
  world.w.loop.RunFor(50ms);
  const msg::CollisionState& s = world.rig.last();

  auto geometry = LoadDoorCollisionGeometry(ACTIVEDOOR_DEFAULT_DOOR_GEOMETRY);
  ASSERT_TRUE(geometry) << geometry.message();
  SwingDoorCollisionParams p;
  p.hinge_lower = {0.6931, -0.8578, 0.1375};
  p.hinge_upper = {0.6959, -0.8495, 0.4574};
  p.open_angle = kOpenAngle;
  p.free_clearance = 0.03;
  p.extra_inflation = 0.015;  // the component's default
  auto library = SwingDoorCollision::Create(std::move(*geometry), p);
  ASSERT_TRUE(library) << library.message();
  Obstacle o;
  o.id = 2;
  o.shape = ObstacleShape::kSphere;
  o.position = echo;
  o.size = {0.12, 0.0, 0.0};
  o.source = ObstacleSource::kUltrasonic;
  library->SetObstacles({o});
  const SwingDoorCollisionReport r =
      library->Check({.angle = 0.3, .velocity = 0.0, .direction = 1});

  ASSERT_LT(r.phi_obs, kOpenAngle) << "the echo must lie in the swept area for this test";
  // Floored to the 2 mrad of phi_obs_resolution, never above the library's (conservative).
  EXPECT_LE(s.max_collision_free_position()[0], r.phi_obs);
  EXPECT_GT(s.max_collision_free_position()[0], r.phi_obs - 0.002 - 1e-12);
  EXPECT_DOUBLE_EQ(s.minimum_distance(), r.nearest.distance);
  EXPECT_EQ(s.nearest_obstacle_id(), 2U);
  EXPECT_EQ(s.nearest_obstacle_source(), msg::SOURCE_ULTRASONIC);
  EXPECT_TRUE(s.obstacles_known());
}

TEST(CollisionComponent, AClosingDoorNearAHandOnTheBodyRaisesAClampingWarning) {
  // At 0.1 rad the closing edge (~1.35 m from the hinge) stands ~0.135 m from where it closes,
  // where the hand is: the gap is below the warning gap 0.2 m, so the level is at least WARNING.
  World world;
  world.rig.angle = 0.1;
  world.rig.velocity = -0.3;
  world.rig.obstacles = {HandOnTheBPillar()};
  world.w.loop.RunFor(50ms);
  ASSERT_FALSE(world.rig.warnings.empty());
  const msg::ClampingWarning& w = world.rig.warnings.back();
  EXPECT_NE(w.level(), msg::CLAMP_LEVEL_NONE);
  EXPECT_EQ(w.body_part(), "b_pillar");
  // The hand sits behind the closing edge (rearward), so the edge moves nearly across the line
  // to it; whatever its sign, no door point moves faster than its lever (< 1.5 m) times 0.3 rad/s.
  EXPECT_TRUE(std::isfinite(w.closing_speed()));
  EXPECT_LE(std::abs(w.closing_speed()), 1.5 * 0.3);
  EXPECT_LT(w.gap(), 0.2);
  // The same door opening: no clamping.
  world.rig.velocity = 0.3;
  world.w.loop.RunFor(20ms);
  EXPECT_EQ(world.rig.warnings.back().level(), msg::CLAMP_LEVEL_NONE);
}

TEST(CollisionComponent, AClosingDoorWithoutObstacleDataGetsAClampingWarning) {
  World world;
  world.rig.publish_obstacles = false;
  world.rig.velocity = -0.3;
  world.w.loop.RunFor(50ms);
  ASSERT_FALSE(world.rig.warnings.empty());
  EXPECT_EQ(world.rig.warnings.back().level(), msg::CLAMP_LEVEL_WARNING);
  EXPECT_EQ(world.rig.warnings.back().body_part(), "unknown");
}

}  // namespace
}  // namespace activedoor::collision

namespace activedoor::collision {
namespace {

// The stamps of the estimates the component checked, in a lock-step run of `run` with the rig
// publishing an estimate every 1 ms from t = 1 ms.
std::vector<std::int64_t> CheckedStamps(const runtime::ParameterMap& params,
                                        runtime::Duration run) {
  activedoor::testing::LockstepWorld w;
  Rig& rig = w.Add<Rig>("rig");
  w.Add<CollisionComponent>("collision", params);
  EXPECT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(run);
  std::vector<std::int64_t> stamps;
  for (const auto& s : rig.states) {
    stamps.push_back(static_cast<std::int64_t>(s.door_estimate_stamp_ns()));
  }
  return stamps;
}

TEST(CollisionComponent, ChecksOnAGridOfThePeriodFromTimeZeroNotFromTheFirstEstimate) {
  // The first estimate (1 ms) is checked; after it the first one of each 10 ms period: 10, 20
  // ... 50 ms, whenever the first estimate came.
  const std::vector<std::int64_t> stamps = CheckedStamps({}, 55ms);
  ASSERT_EQ(stamps.size(), 6u);
  EXPECT_EQ(stamps[0], 1'000'000);
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    EXPECT_EQ(stamps[i], static_cast<std::int64_t>(i) * 10'000'000) << "check " << i;
  }
}

TEST(CollisionComponent, PeriodZeroChecksEveryEstimate) {
  const std::vector<std::int64_t> stamps = CheckedStamps({{"period", "0"}}, 20ms);
  ASSERT_GE(stamps.size(), 19u);  // 20 estimates; the last may still be on its way
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    EXPECT_EQ(stamps[i], static_cast<std::int64_t>(i + 1) * 1'000'000);
  }
}

}  // namespace
}  // namespace activedoor::collision

// sim.scenario's ultrasonic array with hal.door_hal in lock-step: the pillar scene of
// tests/scenarios/auto_open_pillar.yaml with the door standing just short of the lamppost.
// The world measures the distances from ground truth, the hal publishes them and obstacle
// detection turns them into obstacle_set spheres; the nearest one must lie on the lamppost's
// surface within a few cm.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/obstacle_detection/obstacle_detection.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/runner/door_clearance.h"
#include "activedoor/sim/runner/scenario_world.h"
#include "shipped_door.h"
#include "test_components.h"

namespace activedoor::sim {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::ObstacleSet> obstacles;

 private:
  runtime::Input<msg::ObstacleSet> obstacles_{*this, "obstacle_set", "control",
                                              [this](const msg::ObstacleSet& o) { obstacles = o; }};
};

Obstacle Lamppost() {  // as in auto_open_pillar.yaml
  Obstacle post;
  post.shape = ObstacleShape::kCylinder;
  post.center = {1.55, -1.55, -0.35};
  post.radius = 0.08;
  post.height = 4.0;
  return post;
}

// auto_open_pillar.yaml with the door starting at `angle` [rad].
std::string PillarScenarioAt(double angle) {
  return test::EditedCopy(ACTIVEDOOR_SCENARIOS_DIR "/auto_open_pillar.yaml",
                          "initial: {angle: 0.05", "initial: {angle: " + std::to_string(angle),
                          "ultrasonic_pillar_" + std::to_string(::getpid()) + ".yaml");
}

TEST(UltrasonicWorld, NearestSphereLiesOnTheLamppostWhenTheDoorStandsNextToIt) {
  auto door = LoadSwingDoorParams(ACTIVEDOOR_PARAMS_DIR "/swing_door_bmw3_like.yaml");
  auto geometry = DoorGeometry::Load(ACTIVEDOOR_PARAMS_DIR "/door_geometry_bmw6.yaml");
  ASSERT_TRUE(door && geometry);
  const Obstacle post = Lamppost();
  SwingDoorClearance clearance(*geometry, *door, {post});
  const double angle = clearance.FirstContact(0.0, 1.2, 0.05);  // 5 cm short of the post
  const std::string scenario = PillarScenarioAt(angle);

  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"ultrasonic_world", bus};
  LockstepWorld w;
  w.Add<ScenarioWorld>("world", {{"scenario", scenario},
                                 {"params_dir", ACTIVEDOOR_PARAMS_DIR},
                                 {"can_interface", "inproc:ultrasonic_world"}});
  w.Add<hal::DoorHal>("hal", {{"can_interface", "inproc:ultrasonic_world"}});
  w.Add<obstacle_detection::ObstacleDetection>("obstacle_detection");
  Probe& probe = w.Add<Probe>("probe");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(300ms);
  std::filesystem::remove(scenario);

  ASSERT_TRUE(probe.obstacles);
  ASSERT_FALSE(probe.obstacles->obstacles().empty()) << "the post is within 4 m of every sensor";
  const msg::Obstacle* nearest = nullptr;
  for (const auto& o : probe.obstacles->obstacles()) {
    if (nearest == nullptr || o.size().x() < nearest->size().x() ||
        (o.size().x() == nearest->size().x() && o.id() < nearest->id())) {
      nearest = &o;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : probe.obstacles->obstacles()) {
    const auto& p = o.pose().position();
    const double sd = SignedDistance(post, {p.x(), p.y(), p.z()});
    std::printf("channel %u: sphere r %.3f m, %.3f m from the lamppost surface\n", o.id(),
                o.size().x(), sd);
    best = std::min(best, std::abs(sd));
  }
  EXPECT_LT(best, 0.04) << "a sphere centre within 4 cm of the lamppost's surface";
  const auto& p = nearest->pose().position();
  const double sd = SignedDistance(post, {p.x(), p.y(), p.z()});
  EXPECT_LT(std::abs(sd), nearest->size().x() + 0.02)
      << "the nearest echo's sphere reaches the lamppost";
}

}  // namespace
}  // namespace activedoor::sim

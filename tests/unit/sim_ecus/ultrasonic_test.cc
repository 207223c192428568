// The ultrasonic array end to end in lock-step: the simulated array (DoorEcuSimulator) sends
// known distances on the in-process CAN bus, hal.door_hal publishes them as ultrasonic_ranges
// and perception.obstacle_detection turns them into obstacle_set spheres in the car frame at
// the door angle the hal measures. Checks the spheres against the sim's own door
// pose (SwingDoorPose) at two door angles, and that a lost or blind array faults without
// blocking the drives.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/health.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/obstacle_detection/obstacle_detection.h"
#include "activedoor/sim/door_pose.h"
#include "activedoor/sim/ecus/door_ecus.h"
#include "test_components.h"

namespace activedoor::sim::ecus {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::HalDriver;
using activedoor::testing::LockstepWorld;

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::ObstacleSet> obstacles;
  int obstacle_sets = 0;
  std::optional<msg::ActuatorStatus> status;
  std::optional<msg::ComponentHealth> health;

  bool HasFault(std::uint32_t code) const {
    if (!health) return false;
    for (const auto& f : health->faults()) {
      if (f.code() == code) return true;
    }
    return false;
  }

 private:
  runtime::Input<msg::ObstacleSet> obstacles_{*this, "obstacle_set", "control",
                                              [this](const msg::ObstacleSet& o) {
                                                obstacles = o;
                                                ++obstacle_sets;
                                              }};
  runtime::Input<msg::ActuatorStatus> status_{*this, "actuator_status", "control",
                                              [this](const msg::ActuatorStatus& s) { status = s; }};
  runtime::Input<msg::ComponentHealth> health_{*this, "component_health", "diagnostics",
                                               [this](const msg::ComponentHealth& h) {
                                                 if (h.component_name() == "hal") health = h;
                                               }};
};

struct World {
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"ultrasonic_test", bus};
  LockstepWorld w;
  DoorEcus& ecus;
  hal::DoorHal& hal;
  obstacle_detection::ObstacleDetection& detection;
  HalDriver& controller;
  Probe& probe;

  explicit World(double initial_angle)
      : ecus(w.Add<DoorEcus>("ecus", {{"can_interface", "inproc:ultrasonic_test"},
                                      {"initial_angle", std::to_string(initial_angle)},
                                      {"seed", "3"}})),
        hal(w.Add<hal::DoorHal>("hal", {{"can_interface", "inproc:ultrasonic_test"}})),
        detection(w.Add<obstacle_detection::ObstacleDetection>("obstacle_detection")),
        controller(w.Add<HalDriver>("controller")),
        probe(w.Add<Probe>("probe")) {}

  DoorEcuSimulator& sim() { return *ecus.mutable_simulator(); }
};

const msg::Obstacle* Find(const msg::ObstacleSet& set, std::uint32_t id) {
  for (const auto& o : set.obstacles()) {
    if (o.id() == id) return &o;
  }
  return nullptr;
}

TEST(Ultrasonic, EchoIsASphereOnTheSensorAxisInTheCarFrameAtTwoDoorAngles) {
  for (const double angle : {0.2, 0.9}) {
    SCOPED_TRACE("door at " + std::to_string(angle) + " rad");
    World world(angle);
    ASSERT_TRUE(world.w.executor.ActivateAll());
    const devices::UltrasonicDistances d{.distance = {0.5, std::nullopt, 1.2, 0.3}};
    world.sim().SetUltrasonicDistances(d);
    world.w.loop.RunFor(200ms);
    ASSERT_TRUE(world.probe.obstacles);
    const msg::ObstacleSet& set = *world.probe.obstacles;
    ASSERT_EQ(set.obstacles().size(), 3u) << "channel 2 has no echo";
    EXPECT_EQ(Find(set, 2), nullptr);

    // Ground truth: the simulator's door at its true angle, the shared default mounts.
    const SwingDoorPlant& plant = world.ecus.simulator()->plant();
    const DoorPose pose = SwingDoorPose(plant.model().params(), plant.state().angle);
    const auto defaults = obstacle_detection::UltrasonicArrayGeometry::Defaults();
    for (std::uint32_t id : {1u, 3u, 4u}) {
      SCOPED_TRACE("channel " + std::to_string(id));
      const msg::Obstacle* o = Find(set, id);
      ASSERT_NE(o, nullptr);
      EXPECT_EQ(o->shape(), msg::SHAPE_SPHERE);
      EXPECT_EQ(o->source(), msg::SOURCE_ULTRASONIC);
      const auto& m = obstacle_detection::kDefaultUltrasonicMounts[id - 1];
      const double dist = *d.distance[id - 1];
      const Eigen::Vector3d door_point(m.position[0] + dist * m.axis[0],
                                       m.position[1] + dist * m.axis[1],
                                       m.position[2] + dist * m.axis[2]);
      const Eigen::Vector3d expected = pose.ToCar(door_point);
      const auto& p = o->pose().position();
      // Potentiometer noise (~2e-4 rad) and 1 mm quantisation: well inside 1 cm.
      EXPECT_NEAR(p.x(), expected.x(), 0.01);
      EXPECT_NEAR(p.y(), expected.y(), 0.01);
      EXPECT_NEAR(p.z(), expected.z(), 0.01);
      EXPECT_NEAR(o->size().x(), defaults.Radius(dist), 1e-3);
    }
  }
}

// A lost array publishes no obstacle set (an empty one would read as free space), so the
// collision check's freshness limit makes the surroundings unknown.
TEST(Ultrasonic, LostArrayFaultsAndStopsTheSetButKeepsTheDrivesEnergised) {
  World world(0.35);
  world.controller.torque = 5.0;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.sim().SetUltrasonicDistances({.distance = {0.5, 0.5, 0.5, 0.5}});
  world.w.loop.RunFor(200ms);
  ASSERT_TRUE(world.probe.obstacles);
  EXPECT_EQ(world.probe.obstacles->obstacles().size(), 4u);
  EXPECT_FALSE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonic));

  world.sim().PowerOffUltrasonic();
  world.w.loop.RunFor(100ms);  // 3 cycles of 20 ms: stale
  EXPECT_TRUE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonic));
  const int sets = world.probe.obstacle_sets;
  world.w.loop.RunFor(100ms);
  EXPECT_EQ(world.probe.obstacle_sets, sets) << "no set while the array is lost";
  ASSERT_TRUE(world.probe.status);
  EXPECT_EQ(world.probe.status->gate_decision(), msg::GATE_PASSED);
  EXPECT_TRUE(world.ecus.simulator()->drive().enabled);
  EXPECT_NEAR(world.ecus.simulator()->drive().torque, 5.0, 1e-3);

  world.sim().SetUltrasonicDistances({.distance = {0.5, 0.5, 0.5, 0.5}});
  world.w.loop.RunFor(200ms);
  EXPECT_FALSE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonic)) << "cleared when back";
  EXPECT_EQ(world.probe.obstacles->obstacles().size(), 4u);
}

TEST(Ultrasonic, BlindArrayGivesNoSetAndItsOwnFaultNotTheGate) {
  World world(0.35);
  world.controller.torque = 5.0;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.sim().SetUltrasonicDistances(
      {.distance = {0.5, 0.5, 0.5, 0.5}, .status = devices::UltrasonicStatus::kBlind});
  world.w.loop.RunFor(200ms);
  EXPECT_EQ(world.probe.obstacle_sets, 0) << "a blind array vouches for nothing";
  EXPECT_TRUE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonicStatus));
  EXPECT_FALSE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonic));
  EXPECT_EQ(world.probe.status->gate_decision(), msg::GATE_PASSED);

  world.sim().SetUltrasonicDistances(
      {.distance = {0.5, 0.5, 0.5, 0.5}, .status = devices::UltrasonicStatus::kDegraded});
  world.w.loop.RunFor(100ms);
  ASSERT_TRUE(world.probe.obstacles);
  EXPECT_EQ(world.probe.obstacles->obstacles().size(), 4u) << "degraded still measures";
  EXPECT_EQ(world.probe.obstacles->obstacles()[0].confidence(), 0.5F);
  EXPECT_FALSE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonicStatus));
}

TEST(Ultrasonic, DoorWithoutAnArrayPublishesNoObstaclesAndHasNoFault) {
  World world(0.35);
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.w.loop.RunFor(500ms);
  EXPECT_EQ(world.probe.obstacle_sets, 0);
  EXPECT_FALSE(world.probe.HasFault(hal::DoorHal::kFaultUltrasonic));
}

}  // namespace
}  // namespace activedoor::sim::ecus

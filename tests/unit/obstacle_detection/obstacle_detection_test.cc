// perception.obstacle_detection in lock-step: a feeder publishes sensor_frame and
// ultrasonic_ranges, a probe records obstacle_set. Ports and registration first, then the
// configure errors of its geometry parameters, then what a ranges sample becomes.
#include "activedoor/obstacle_detection/obstacle_detection.h"

#include <gtest/gtest.h>

#include <optional>

#include "activedoor/obstacle_detection/register.h"
#include "test_components.h"

namespace activedoor::obstacle_detection {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

// The hal's side: a sensor_frame every ms (while `angle` is set), ultrasonic_ranges on demand.
class Feeder final : public runtime::Component {
 public:
  explicit Feeder(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<double> angle = 0.4;  // [rad] with SENSOR_POTENTIOMETER valid; nullopt: silent
  bool angle_valid = true;

  void SendRanges(bool valid, msg::UltrasonicArrayStatus status) {
    msg::UltrasonicRanges r;
    r.valid(valid);
    r.status(status);
    std::vector<msg::UltrasonicEcho> echoes(4);
    for (std::size_t i = 0; i < echoes.size(); ++i) {
      echoes[i].in_range(i != 1);  // channel 2: no echo
      echoes[i].distance(0.5);
    }
    r.echoes(echoes);
    (void)ranges_.Publish(r);
  }

 private:
  void Tick() {
    if (!angle) return;
    msg::SensorFrame f;
    f.joint_angle({*angle});
    f.valid_mask(angle_valid ? 1u << static_cast<unsigned>(msg::SENSOR_POTENTIOMETER) : 0u);
    (void)frame_.Publish(f);
  }
  runtime::Output<msg::SensorFrame> frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::UltrasonicRanges> ranges_{*this, "ultrasonic_ranges", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::ObstacleSet> set;
  int sets = 0;

 private:
  runtime::Input<msg::ObstacleSet> in_{*this, "obstacle_set", "control",
                                       [this](const msg::ObstacleSet& s) {
                                         set = s;
                                         ++sets;
                                       }};
};

struct World {
  LockstepWorld w;
  ObstacleDetection& detection;
  Feeder& feeder;
  Probe& probe;
  explicit World(runtime::ParameterMap params = {})
      : detection(w.Add<ObstacleDetection>("obstacle_detection", params)),
        feeder(w.Add<Feeder>("feeder")),
        probe(w.Add<Probe>("probe")) {}
  // How many sets ranges after 10 ms of sensor frames gave (0 or 1).
  int SetsAfter(bool valid, msg::UltrasonicArrayStatus status) {
    const int before = probe.sets;
    w.loop.RunFor(10ms);
    feeder.SendRanges(valid, status);
    w.loop.RunFor(1ms);
    return probe.sets - before;
  }
  // Ranges after 10 ms of sensor frames; returns the set they gave.
  const msg::ObstacleSet& RangesGive(bool valid, msg::UltrasonicArrayStatus status) {
    w.loop.RunFor(10ms);
    feeder.SendRanges(valid, status);
    w.loop.RunFor(1ms);
    EXPECT_TRUE(probe.set);
    return *probe.set;
  }
};

TEST(ObstacleDetection, DeclaresItsPortsAndIsRegistered) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("perception.obstacle_detection"), nullptr);
  World world;
  std::vector<std::string> topics;
  for (const auto* p : world.detection.ports()) topics.push_back(p->declared_topic());
  EXPECT_EQ(topics,
            (std::vector<std::string>{"ultrasonic_ranges", "sensor_frame", "obstacle_set"}));
}

TEST(ObstacleDetection, MalformedMountsAreAConfigureErrorNamingTheParameter) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"ultrasonic_mounts", "0 0 0"},
           {"ultrasonic_axes", "0 -1 0 0 -1 0 0 -1 0 0 -1 q"},
           {"hinge_axis", "1 1 1 1 1 1"}}) {
    LockstepWorld w;
    auto c = std::make_unique<ObstacleDetection>(
        w.executor.MakeContext("obstacle_detection", "front_left", {}, 1));
    runtime::Status s = w.executor.Add(std::move(c), {{key, value}});
    ASSERT_FALSE(s) << key;
    EXPECT_NE(s.message().find(key == "hinge_axis" ? "hinge" : key), std::string::npos)
        << s.message();
  }
}

TEST(ObstacleDetection, ValidRangesAreOneSpherePerEchoAtTheSensorFramesAngle) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  const msg::ObstacleSet& set = world.RangesGive(true, msg::ULTRASONIC_OK);
  ASSERT_EQ(set.obstacles().size(), 3u) << "channel 2 has no echo";
  const auto g = UltrasonicArrayGeometry::Defaults();
  const msg::Obstacle& o = set.obstacles()[1];
  EXPECT_EQ(o.id(), 3u);
  EXPECT_EQ(o.shape(), msg::SHAPE_SPHERE);
  EXPECT_EQ(o.source(), msg::SOURCE_ULTRASONIC);
  const Vec3 c = g.EchoPoint(2, 0.5, 0.4);
  EXPECT_EQ(o.pose().position().x(), c[0]);
  EXPECT_EQ(o.pose().position().y(), c[1]);
  EXPECT_EQ(o.pose().position().z(), c[2]);
  EXPECT_EQ(o.size().x(), g.Radius(0.5));
  EXPECT_EQ(o.confidence(), 1.0F);
}

// An empty obstacle set reads as free space, so what the array cannot vouch for gives none.
TEST(ObstacleDetection, InvalidRangesOrABlindOrFaultyArrayPublishNoSet) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  EXPECT_EQ(world.SetsAfter(false, msg::ULTRASONIC_OK), 0);
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_BLIND), 0);
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_FAULT), 0);
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_DEGRADED), 1);
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_OK), 1);
}

TEST(ObstacleDetection, WithoutAValidFreshDoorAngleNoSetIsPublished) {
  World world;
  ASSERT_TRUE(world.w.executor.ActivateAll());
  world.feeder.angle_valid = false;
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_OK), 0);
  world.feeder.angle_valid = true;
  EXPECT_EQ(world.RangesGive(true, msg::ULTRASONIC_OK).obstacles().size(), 3u);
  // The sensor frames stop: 30 ms later the newest is older than angle_timeout (20 ms).
  world.feeder.angle.reset();
  world.w.loop.RunFor(20ms);
  EXPECT_EQ(world.SetsAfter(true, msg::ULTRASONIC_OK), 0);
}

}  // namespace
}  // namespace activedoor::obstacle_detection

// Deployment files: what a good one yields, and that each kind of bad input is one clear error
// naming file:line, key and value.
#include "deployment.h"

#include <gtest/gtest.h>

#include <fstream>

#include "activedoor/demo/register.h"

namespace activedoor::tools {
namespace {

class DeploymentTest : public ::testing::Test {
 protected:
  DeploymentTest()
      : path_(::testing::TempDir() + "deployment_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml") {
    demo::RegisterComponents(registry_);
  }
  std::string Write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_;
  }
  std::string Error(const std::string& text) {
    auto d = LoadDeployment(Write(text), registry_);
    return d ? "" : d.message();
  }
  const std::string path_;
  runtime::ComponentRegistry registry_;
};

constexpr const char* kGood = R"(ecu: control_ecu
door: rear_right
binding: lockstep
domain: 7
duration_s: 2.5
seed: 3
topics:
  door_mode: diagnostics
components:
  - name: swing
    type: demo.door_swing
    parameters: {rate_hz: 200, amplitude: 1.0}
  - name: estimator
    type: demo.estimator
    door: front_left
    remap: {door_estimate: door_estimate_demo}
)";

TEST_F(DeploymentTest, GoodFileYieldsEverySetting) {
  auto d = LoadDeployment(Write(kGood), registry_);
  ASSERT_TRUE(d) << d.message();
  EXPECT_EQ(d->ecu, "control_ecu");
  EXPECT_EQ(d->binding, Binding::kLockstep);
  EXPECT_EQ(d->domain, 7);
  EXPECT_EQ(d->duration_s, 2.5);
  EXPECT_EQ(d->seed, 3u);
  EXPECT_EQ(d->qos.Resolve("door_mode", "state")->name, "diagnostics");
  ASSERT_EQ(d->components.size(), 2u);
  EXPECT_EQ(d->components[0].door, "rear_right");  // inherited from the deployment
  EXPECT_EQ(d->components[0].parameters.at("rate_hz"), "200");
  EXPECT_EQ(d->components[1].door, "front_left");
  EXPECT_EQ(d->components[1].remap.at("door_estimate"), "door_estimate_demo");
}

TEST_F(DeploymentTest, InvalidYamlNamesTheLine) {
  EXPECT_EQ(Error("ecu: a\ncomponents: [\n  {name: x\n"),
            path_ + ":4: invalid YAML: end of map flow not found");
}

TEST_F(DeploymentTest, UnknownComponentTypeIsNamedWithTheKnownOnes) {
  EXPECT_EQ(Error("ecu: a\ncomponents:\n  - name: x\n    type: demo.nothing\n"),
            path_ +
                ":4: components.x.type: demo.nothing: unknown component type (known: "
                "demo.door_swing, demo.estimator, demo.mode_monitor)");
}

TEST_F(DeploymentTest, UnknownKeyIsNamedWithTheKnownOnes) {
  EXPECT_EQ(Error("ecu: a\ncolour: red\ncomponents:\n  - {name: x, type: demo.estimator}\n"),
            path_ +
                ":2: colour: red: unknown key (known: binding, clock, components, domain, "
                "door, duration_s, ecu, qos_profiles, same_host_transport, seed, topics)");
  EXPECT_EQ(Error("ecu: a\ncomponents:\n  - {name: x, type: demo.estimator, colour: red}\n"),
            path_ +
                ":3: components.x.colour: red: unknown key (known: door, name, parameters, "
                "remap, type)");
}

// yaml-cpp keeps one of two equal keys and drops the other; the deployment names both lines.
TEST_F(DeploymentTest, DuplicateKeyIsRefusedNamingBothLines) {
  EXPECT_EQ(Error("ecu: a\ndomain: 7\ncomponents:\n  - {name: x, type: demo.estimator}\n"
                  "domain: 9\n"),
            path_ + ":5: domain: 9: duplicate key (first at line 2)");
  EXPECT_EQ(Error("ecu: a\ncomponents:\n  - name: swing\n    type: demo.door_swing\n"
                  "    parameters:\n      amplitude: 1.0\n      rate_hz: 200\n"
                  "      amplitude: 0.5\n"),
            path_ +
                ":8: components.swing.parameters.amplitude: 0.5: duplicate key (first at "
                "line 6)");
}

TEST_F(DeploymentTest, AbsurdValuesAreRefusedWithTheirRange) {
  const std::string components = "components:\n  - {name: x, type: demo.estimator}\n";
  EXPECT_EQ(Error("ecu: a\nduration_s: 1e308\n" + components),
            path_ + ":2: duration_s: 1e308: must be in (0, 86400] s");
  EXPECT_EQ(Error("ecu: a\nduration_s: -2\n" + components),
            path_ + ":2: duration_s: -2: must be in (0, 86400] s");
  EXPECT_EQ(Error("ecu: a\nduration_s: .nan\n" + components),
            path_ + ":2: duration_s: .nan: must be a finite number in (0, 86400] s");
  EXPECT_EQ(Error("ecu: a\ndomain: 1e308\n" + components),
            path_ + ":2: domain: 1e308: expected an integer in [0, 232]");
}

TEST_F(DeploymentTest, EmptyFileIsRefusedAtLineOne) {
  EXPECT_EQ(Error(""), path_ + ":1: empty file: expected a mapping");
  EXPECT_EQ(Error("# nothing but a comment\n\n"), path_ + ":1: empty file: expected a mapping");
}

TEST_F(DeploymentTest, HugeValueIsShortenedInTheMessage) {
  EXPECT_EQ(Error("ecu: " + std::string(5000, 'a') +
                  " b\ncomponents:\n"
                  "  - {name: x, type: demo.estimator}\n"),
            path_ + ":1: ecu: " + std::string(37, 'a') +
                "...: expected a name of letters, digits, '_' and '.'");
}

TEST_F(DeploymentTest, ClockIsRealtimeUnlessSimulatedIsAsked) {
  const std::string components = "components:\n  - {name: x, type: demo.estimator}\n";
  auto realtime = LoadDeployment(Write("ecu: a\n" + components), registry_);
  ASSERT_TRUE(realtime) << realtime.message();
  EXPECT_EQ(realtime->clock, ClockMode::kRealtime);
  auto simulated = LoadDeployment(Write("ecu: a\nclock: simulated\n" + components), registry_);
  ASSERT_TRUE(simulated) << simulated.message();
  EXPECT_EQ(simulated->clock, ClockMode::kSimulated);
  EXPECT_EQ(Error("ecu: a\nclock: wall\n" + components),
            path_ + ":2: clock: wall: expected realtime or simulated");
}

TEST_F(DeploymentTest, SameHostTransportIsSharedMemoryUnlessUdpIsAsked) {
  const std::string components = "components:\n  - {name: x, type: demo.estimator}\n";
  auto shared = LoadDeployment(Write("ecu: a\n" + components), registry_);
  ASSERT_TRUE(shared) << shared.message();
  EXPECT_TRUE(shared->shared_memory);
  auto udp = LoadDeployment(Write("ecu: a\nsame_host_transport: udp\n" + components), registry_);
  ASSERT_TRUE(udp) << udp.message();
  EXPECT_FALSE(udp->shared_memory);
  EXPECT_EQ(Error("ecu: a\nsame_host_transport: shm\n" + components),
            path_ + ":2: same_host_transport: shm: expected shared_memory or udp");
}

TEST_F(DeploymentTest, BadValuesAreNamed) {
  EXPECT_EQ(Error("ecu: a\ndomain: 999\ncomponents:\n  - {name: x, type: demo.estimator}\n"),
            path_ + ":2: domain: 999: expected an integer in [0, 232]");
  EXPECT_EQ(Error("ecu: a\nbinding: zenoh\ncomponents:\n  - {name: x, type: demo.estimator}\n"),
            path_ + ":2: binding: zenoh: expected fastdds or lockstep");
  EXPECT_EQ(Error("ecu: a\ncomponents:\n  - {name: x, type: demo.estimator}\n"
                  "  - {name: x, type: demo.estimator}\n"),
            path_ + ":4: components.x.name: x: name used twice in this deployment");
  EXPECT_EQ(Error("ecu: a\ntopics: {door_mode: fastest}\ncomponents:\n"
                  "  - {name: x, type: demo.estimator}\n"),
            path_ + ":2: topics.door_mode: fastest: unknown QoS profile");
  EXPECT_EQ(Error("ecu: a b\ncomponents:\n  - {name: x, type: demo.estimator}\n"),
            path_ + ":1: ecu: a b: expected a name of letters, digits, '_' and '.'");
  EXPECT_EQ(Error("ecu: a\n"),
            path_ + ":1: components: <missing>: expected a non-empty list of components");
}

TEST_F(DeploymentTest, OutOfRangeParameterNamesFileLineKeyValueAndRange) {
  auto d = LoadDeployment(Write("ecu: a\ncomponents:\n  - name: swing\n    type: demo.door_swing\n"
                                "    parameters:\n      amplitude: 3.0\n      rate_hz: 1e308\n"),
                          registry_);
  ASSERT_TRUE(d) << d.message();
  runtime::ComponentContext context;
  context.name = "swing";
  auto component = registry_.Find("demo.door_swing")->create(context);
  runtime::Status s = CheckParameters(d->components[0], *component);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(),
            path_ + ":6: components.swing.parameters.amplitude: 3.0: out of range [0, 1.4] rad\n" +
                path_ +
                ":7: components.swing.parameters.rate_hz: 1e308: out of range [1, 2000] Hz");
}

}  // namespace
}  // namespace activedoor::tools

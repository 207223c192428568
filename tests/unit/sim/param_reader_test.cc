#include "activedoor/sim/param_reader.h"

#include <gtest/gtest.h>

#include "activedoor/sim/swing_door_params.h"
#include "sim_test_support.h"

namespace activedoor::sim {
namespace {

constexpr config::Quantity kMass = config::Quantity::Positive("kg", 150.0);

TEST(ParamReaderTest, WrongUnitNamesFileLineKeyValueAndRule) {
  auto r = ParamReader::Parse("a: 1\nmass: {value: 26, unit: g, source: x}\n", "door.yaml");
  ASSERT_TRUE(r);
  r->Text("a", "");
  EXPECT_EQ(r->Scalar("mass", kMass), 0.0);
  const runtime::Status s = r->Finish();
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "door.yaml:2: mass: 26: unit must be 'kg', got 'g'");
}

TEST(ParamReaderTest, MissingSourceIsAnError) {
  auto r = ParamReader::Parse("mass: {value: 26, unit: kg}\n", "door.yaml");
  ASSERT_TRUE(r);
  r->Scalar("mass", kMass);
  EXPECT_EQ(r->Finish().message(),
            "door.yaml:1: mass: 26: every parameter needs a non-empty 'source'");
}

TEST(ParamReaderTest, OutOfRangeAndMissingKeysAreAllReported) {
  auto r = ParamReader::Parse("group:\n  mass: {value: -1, unit: kg, source: x}\n", "door.yaml");
  ASSERT_TRUE(r);
  r->Scalar("group.mass", kMass);
  r->Scalar("group.inertia", config::Quantity::Positive("kg*m^2", 300.0));
  EXPECT_EQ(r->Finish().message(),
            "door.yaml:2: group.mass: -1: must be in (0, 150] kg\n"
            "door.yaml:2: group.inertia: <missing>: required parameter (expected {value, unit: "
            "kg*m^2, source})");
}

TEST(ParamReaderTest, ListEntryErrorsPointAtTheEntry) {
  auto r = ParamReader::Parse("t:\n  unit: rad\n  source: x\n  value: [0.0,\n    zero]\n", "f");
  ASSERT_TRUE(r);
  r->Vector("t", config::Quantity::In("rad", -1.0, 1.0));
  EXPECT_EQ(r->Finish().message(), "f:5: t[1]: zero: expected a number");
}

TEST(SwingDoorParamsTest, ShippedDoorLoadsAndItsLeverMatchesTableB2) {
  const SwingDoorParams p = test::DefaultDoor();
  const Eigen::Vector3d a = (p.hinge_upper - p.hinge_lower).normalized();
  const Eigen::Vector3d rel = p.cog - p.hinge_lower;
  // Tab. B.2 rounds the lever to 0.65 m; Tab. B.1's coordinates give 0.647 m.
  EXPECT_NEAR((rel - rel.dot(a) * a).norm(), 0.65, 0.005);
  EXPECT_EQ(p.detent.angle.size(), p.detent.torque_opening.size());
}

TEST(SwingDoorParamsTest, StaticBelowDynamicFrictionIsRejectedWithItsLine) {
  const std::string yaml = R"(schema: activedoor.sim.swing_door/1
mass: {value: 26.0, unit: kg, source: s}
inertia: {value: 14.38, unit: kg*m^2, source: s}
hinge:
  lower: {value: [0, 0, 0], unit: m, source: s}
  upper: {value: [0, 0, 0.3], unit: m, source: s}
cog: {value: [0.65, 0, 0.2], unit: m, source: s}
handles:
  outer_lever: {value: 1.1, unit: m, source: s}
  inner_lever: {value: 0.7, unit: m, source: s}
friction:
  dynamic: {value: 4.0, unit: N*m, source: s}
  static: {value: 3.0, unit: N*m, source: s}
detent:
  angle: {value: [0, 1], unit: rad, source: s}
  torque_opening: {value: [0, 0], unit: N*m, source: s}
  torque_closing: {value: [0, 0], unit: N*m, source: s}
ventilation: {enabled: false}
packing:
  contact_angle: {value: 0.015, unit: rad, source: s}
  full_torque: {value: 300, unit: N*m, source: s}
  exponent: {value: 2, unit: "1", source: s}
  speed_factor: {value: 0, unit: s/rad, source: s}
end_stop:
  max_angle: {value: 1.2, unit: rad, source: s}
  stiffness: {value: 5000, unit: N*m/rad, source: s}
  damping: {value: 0, unit: N*m*s/rad, source: s}
)";
  auto p = ParseSwingDoorParams(yaml, "door.yaml");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.message(), "door.yaml:13: friction.static: 3: must be >= friction.dynamic");
}

}  // namespace
}  // namespace activedoor::sim

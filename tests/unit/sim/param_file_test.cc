// The plant parameter files as files: every loader (swing door, two-DOF door, spindle, damper,
// geometry) refuses a duplicate key, a key it does not read, a number outside the physical
// range of its field, and an empty file, each as "file:line: key: value: why".
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/semi_active_damper.h"
#include "activedoor/sim/spindle_params.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/two_dof_params.h"
#include "sim_test_support.h"

namespace activedoor::sim {
namespace {

// A complete swing door; line numbers matter to the tests below.
constexpr const char* kDoor = R"(schema: activedoor.sim.swing_door/1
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
  static: {value: 4.5, unit: N*m, source: s}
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

// `text` with the first `from` replaced by `to`.
std::string Edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string Shipped(const std::string& file) {
  std::ifstream in(test::ParamsPath(file));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string DoorError(const std::string& yaml) {
  auto p = ParseSwingDoorParams(yaml, "door.yaml");
  return p ? "" : p.message();
}

TEST(ParamFileTest, TheCompleteDoorLoads) { EXPECT_EQ(DoorError(kDoor), ""); }

// yaml-cpp keeps one of two equal keys and drops the other; a door file giving its mass twice
// would silently simulate one of them.
TEST(ParamFileTest, DuplicateKeyIsRefusedNamingBothLines) {
  EXPECT_EQ(DoorError(std::string(kDoor) + "mass: {value: 27.0, unit: kg, source: s}\n"),
            "door.yaml:28: mass: {...}: duplicate key (first at line 2)");
  EXPECT_EQ(DoorError(Edited(kDoor, "static: {value: 4.5,", "static: {value: 4.5, value: 5.0,")),
            "door.yaml:13: friction.static.value: 5.0: duplicate key (first at line 13)");
}

TEST(ParamFileTest, KeyTheLoaderDoesNotReadIsRefusedWithTheKnownOnes) {
  EXPECT_EQ(DoorError(std::string(kDoor) + "colour: red\n"),
            "door.yaml:28: colour: red: unknown key (known: cog, detent, end_stop, friction, "
            "handles, hinge, inertia, integration, internal_torque_scale, latch, mass, name, "
            "packing, schema, ventilation)");
  EXPECT_EQ(DoorError(std::string(kDoor) + "latch:\n  enabled: true\n  colour: red\n"),
            "door.yaml:30: latch.colour: red: unknown key (known: angle, enabled)");
  EXPECT_EQ(DoorError(Edited(kDoor, "source: s}\ninertia", "source: s, note: heavy}\ninertia")),
            "door.yaml:2: mass.note: heavy: unknown key (known: source, unit, value)");
}

// Mass and inertia have physical bounds (param_bounds.h): (0, 150] kg and (0, 300] kg m^2.
TEST(ParamFileTest, AbsurdNumbersAreRefusedWithTheirRangeAndUnit) {
  EXPECT_EQ(DoorError(Edited(kDoor, "value: 14.38", "value: 1e308")),
            "door.yaml:3: inertia: 1e308: must be in (0, 300] kg*m^2");
  EXPECT_EQ(DoorError(Edited(kDoor, "value: 26.0", "value: -26.0")),
            "door.yaml:2: mass: -26.0: must be in (0, 150] kg");
  EXPECT_EQ(DoorError(Edited(kDoor, "value: 14.38", "value: .nan")),
            "door.yaml:3: inertia: .nan: must be a finite number in (0, 300] kg*m^2");
  EXPECT_EQ(DoorError(Edited(kDoor, "value: [0, 0, 0.3]", "value: [0, .inf, 0.3]")),
            "door.yaml:6: hinge.upper[1]: .inf: must be a finite number in [-10, 10] m");
}

TEST(ParamFileTest, EveryLoaderRefusesAbsurdNumbers) {
  const std::string tld = Edited(Shipped("tld_reference.yaml"), "{value: 14.38", "{value: 1e308");
  auto two_dof = ParseTwoDofDoorParams(tld, "tld.yaml");
  ASSERT_FALSE(two_dof);
  EXPECT_EQ(two_dof.message(), "tld.yaml:" + std::to_string(LineOf(tld, "1e308")) +
                                   ": door.inertia: 1e308: must be in (0, 300] kg*m^2");
  const std::string spindle = Edited(Shipped("spindle_actuator.yaml"), "3.0e-4", "-3.0e-4");
  auto drive = ParseSpindleParams(spindle, "spindle.yaml");
  ASSERT_FALSE(drive);
  EXPECT_EQ(drive.message(), "spindle.yaml:" + std::to_string(LineOf(spindle, "-3.0e-4")) +
                                 ": drive.rotor_inertia: -3.0e-4: must be in [0, 0.01] kg*m^2");
  const std::string damper = Edited(Shipped("semi_active_damper.yaml"), "60.0", "1e308");
  const std::string damper_path = WriteTemp("damper_huge.yaml", damper);
  auto brake = LoadSemiActiveDamperParams(damper_path);
  ASSERT_FALSE(brake);
  EXPECT_EQ(brake.message(), damper_path + ":" + std::to_string(LineOf(damper, "1e308")) +
                                 ": max_torque: 1e308: must be in (0, 500] N*m");
  const std::string hull =
      Edited(Shipped("door_geometry_bmw6.yaml"), "[1.50, 0.34, 0.80]", "[1.50, .nan, 0.80]");
  const std::string hull_path = WriteTemp("geometry_nan.yaml", hull);
  auto geometry = DoorGeometry::Load(hull_path);
  ASSERT_FALSE(geometry);
  EXPECT_EQ(geometry.message(), hull_path + ":" + std::to_string(LineOf(hull, ".nan")) +
                                    ": body.box0.size[1]: .nan: must be a finite number in "
                                    "(0, 10] m");
}

TEST(ParamFileTest, EmptyFileIsRefusedAtLineOne) {
  EXPECT_EQ(DoorError(""), "door.yaml:1: empty file: expected a mapping");
  auto two_dof = ParseTwoDofDoorParams("# to be measured\n", "tld.yaml");
  ASSERT_FALSE(two_dof);
  EXPECT_EQ(two_dof.message(), "tld.yaml:1: empty file: expected a mapping");
  const std::string path = WriteTemp("spindle_empty.yaml", "");
  auto spindle = LoadSpindleParams(path);
  ASSERT_FALSE(spindle);
  EXPECT_EQ(spindle.message(), path + ":1: empty file: expected a mapping");
  auto geometry = DoorGeometry::Load(path);
  ASSERT_FALSE(geometry);
  EXPECT_EQ(geometry.message(), path + ":1: empty file: expected a mapping");
}

}  // namespace
}  // namespace activedoor::sim

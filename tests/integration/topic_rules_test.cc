// The rules of `activedoor topic` that need no DDS: when discovery has settled, which
// partitions match, and how the field words of `topic pub` become typed values.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "activedoor/msg/field_text.h"
#include "activedoor/msg/introspection.h"
#include "activedoor/msg/ultrasonic_ranges.h"
#include "topic_discovery_rules.h"
#include "topic_fields.h"

namespace activedoor::tools {
namespace {

using std::chrono::milliseconds;
using State = DiscoverySettling::State;

// --- DiscoverySettling -----------------------------------------------------------------------

DiscoverySettling Rules(long minimum, long quiet, long maximum) {
  return {milliseconds(minimum), milliseconds(quiet), milliseconds(maximum)};
}

TEST(DiscoverySettling, SettlesOnceQuietAfterTheMinimum) {
  const auto rules = Rules(3500, 1000, 5000);
  EXPECT_EQ(rules.At(milliseconds(3499), milliseconds(100)), State::kWatching);
  EXPECT_EQ(rules.At(milliseconds(3500), milliseconds(100)), State::kSettled);
}

TEST(DiscoverySettling, AChangeLateInTheMinimumExtendsTheWatchByTheQuietTime) {
  const auto rules = Rules(3500, 1000, 5000);
  EXPECT_EQ(rules.At(milliseconds(3500), milliseconds(3000)), State::kWatching);
  EXPECT_EQ(rules.At(milliseconds(3999), milliseconds(3000)), State::kWatching);
  EXPECT_EQ(rules.At(milliseconds(4000), milliseconds(3000)), State::kSettled);
}

TEST(DiscoverySettling, NothingDiscoveredWatchesUntilTheMaximum) {
  const auto rules = Rules(3500, 1000, 5000);
  EXPECT_EQ(rules.At(milliseconds(4999), std::nullopt), State::kWatching);
  EXPECT_EQ(rules.At(milliseconds(5000), std::nullopt), State::kTimedOut);
}

TEST(DiscoverySettling, StillChangingAtTheMaximumIsTimedOut) {
  const auto rules = Rules(3500, 1000, 5000);
  EXPECT_EQ(rules.At(milliseconds(5000), milliseconds(4900)), State::kTimedOut);
}

TEST(DiscoverySettling, AMaximumShorterThanTheMinimumNeverSettles) {
  const auto rules = Rules(3500, 1000, 300);
  EXPECT_EQ(rules.At(milliseconds(300), milliseconds(10)), State::kTimedOut);
}

TEST(DiscoverySettling, NextCheckIsWhenTheStateCanChange) {
  const auto rules = Rules(3500, 1000, 5000);
  EXPECT_EQ(rules.NextCheck(milliseconds(0), std::nullopt), milliseconds(5000));
  EXPECT_EQ(rules.NextCheck(milliseconds(100), milliseconds(50)), milliseconds(3400));
  EXPECT_EQ(rules.NextCheck(milliseconds(3600), milliseconds(3000)), milliseconds(400));
  EXPECT_EQ(rules.NextCheck(milliseconds(4000), milliseconds(3000)), milliseconds(0));
}

// --- PartitionsMatch (Fast DDS 2.9 EDP::valid_matching) --------------------------------------

TEST(PartitionsMatch, DefaultPartitionsMatchEachOther) { EXPECT_TRUE(PartitionsMatch({}, {})); }

TEST(PartitionsMatch, DefaultMatchesOnlyAListHoldingTheEmptyName) {
  EXPECT_FALSE(PartitionsMatch({}, {"left_door"}));
  EXPECT_FALSE(PartitionsMatch({"left_door"}, {}));
  EXPECT_TRUE(PartitionsMatch({}, {"", "left_door"}));
  EXPECT_TRUE(PartitionsMatch({"left_door", ""}, {}));
  EXPECT_FALSE(PartitionsMatch({}, {"*"}));  // Fast DDS compares the default literally
}

TEST(PartitionsMatch, NamesMatchExactlyOrByAPatternOnEitherSide) {
  EXPECT_FALSE(PartitionsMatch({"left_door"}, {"right_door"}));
  EXPECT_TRUE(PartitionsMatch({"left_door", "x"}, {"y", "left_door"}));
  EXPECT_TRUE(PartitionsMatch({"left_door"}, {"*_door"}));
  EXPECT_TRUE(PartitionsMatch({"door_?"}, {"door_1"}));
  EXPECT_FALSE(PartitionsMatch({"door_?"}, {"door_12"}));
}

TEST(PartitionsText, NamesEveryPartitionOrTheDefault) {
  EXPECT_EQ(PartitionsText({}), "(default)");
  EXPECT_EQ(PartitionsText({"a", "b"}), "'a', 'b'");
}

// --- ApplyFields / msg::SetField ---------------------------------------------------------------

template <class T>
struct Typed {
  T sample;
  std::set<std::string> set;
  runtime::Status Apply(const std::vector<std::string>& words) {
    return ApplyFields(runtime::TopicTypeOf<T>(), &sample, words, &set);
  }
};

TEST(ApplyFields, YamlMappingSetsTypedFieldsAndDoorIsTheHeadersKey) {
  Typed<msg::ActuatorCommand> t;
  const auto s =
      t.Apply({"{door: front_left, mode: ACTUATOR_MODE_TORQUE, torque: [1.5, -2.25], "
               "header: {sequence_number: 7}}"});
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(t.sample.header().door(), "front_left");
  EXPECT_EQ(t.sample.header().sequence_number(), 7u);
  EXPECT_EQ(t.sample.mode(), msg::ACTUATOR_MODE_TORQUE);
  EXPECT_EQ(t.sample.torque(), (std::vector<double>{1.5, -2.25}));
  EXPECT_EQ(t.set, (std::set<std::string>{"header.door", "header.sequence_number", "mode",
                                          "torque.length", "torque[0]", "torque[1]"}));
}

TEST(ApplyFields, PairsSetPathsAndAnElementBeyondTheEndGrowsTheSequence) {
  Typed<msg::ActuatorCommand> t;
  const auto s = t.Apply({"header.door=rear_right", "torque[2]=3", "source=COMMAND_SOURCE_SAFETY",
                          "torque_limit=[10, 20]"});
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(t.sample.header().door(), "rear_right");
  EXPECT_EQ(t.sample.torque(), (std::vector<double>{0, 0, 3}));
  EXPECT_EQ(t.sample.source(), msg::COMMAND_SOURCE_SAFETY);
  EXPECT_EQ(t.sample.torque_limit(), (std::vector<double>{10, 20}));
}

TEST(ApplyFields, ListsOfStructsAndNestedSequencesFollowTheirBounds) {
  Typed<msg::ObstacleSet> obstacles;
  ASSERT_TRUE(obstacles.Apply(
      {"{obstacles: [{id: 4, pose: {position: {x: 1.25}}}]}", "obstacles[0].confidence=0.5"}));
  ASSERT_EQ(obstacles.sample.obstacles().size(), 1u);
  EXPECT_EQ(obstacles.sample.obstacles()[0].id(), 4u);
  EXPECT_EQ(obstacles.sample.obstacles()[0].pose().position().x(), 1.25);
  EXPECT_EQ(obstacles.sample.obstacles()[0].confidence(), 0.5f);

  Typed<msg::Path> path;  // sequence<JointVector = sequence<double, 8>, 256>
  ASSERT_TRUE(path.Apply({"{waypoints: [[0.1, 0.2], [0.3]]}"}));
  ASSERT_EQ(path.sample.waypoints().size(), 2u);
  EXPECT_EQ(path.sample.waypoints()[1], (std::vector<double>{0.3}));
  EXPECT_EQ(path.Apply({"waypoints[0][8]=1"}).message(),
            "field 'waypoints[0][8]' = '1': index 8 is beyond the IDL bound 8 (0..7)");
}

TEST(ApplyFields, UltrasonicRangesTakeTheStatusEnumAndTheirEchoesAsAListOfStructs) {
  Typed<msg::UltrasonicRanges> r;
  const auto s =
      r.Apply({"{valid: true, status: ULTRASONIC_DEGRADED, "
               "echoes: [{in_range: true, distance: 0.5}, {in_range: false}]}"});
  ASSERT_TRUE(s) << s.message();
  EXPECT_TRUE(r.sample.valid());
  EXPECT_EQ(r.sample.status(), msg::ULTRASONIC_DEGRADED);
  ASSERT_EQ(r.sample.echoes().size(), 2u);
  EXPECT_TRUE(r.sample.echoes()[0].in_range());
  EXPECT_EQ(r.sample.echoes()[0].distance(), 0.5);
  EXPECT_FALSE(r.sample.echoes()[1].in_range());
}

// Every bad word is one line naming the field, the value and why; the sample keeps the value
// it had (here: the defaults).
TEST(ApplyFields, BadInputNamesFieldValueAndWhy) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{door: front_left, mood: calm}",
       "field 'mood' = 'calm': no field 'mood' in ActuatorCommand (fields: header, mode, source, "
       "torque, torque_limit, input_stamp_ns)"},
      {"mode=TORQUE",
       "field 'mode' = 'TORQUE': not an enumerator of ActuatorControlMode "
       "(ACTUATOR_MODE_DISABLED, ACTUATOR_MODE_TORQUE, ACTUATOR_MODE_BRAKE)"},
      {"torque[8]=1", "field 'torque[8]' = '1': index 8 is beyond the IDL bound 8 (0..7)"},
      {"torque=[1, 2, 3, 4, 5, 6, 7, 8, 9]",
       "field 'torque' = '[1, 2, 3, 4, 5, 6, 7, 8, 9]': length 9 is beyond the IDL bound 8"},
      {"input_stamp_ns=-1",
       "field 'input_stamp_ns' = '-1': out of range for unsigned long long "
       "(0..18446744073709551615)"},
      {"header.sequence_number=4294967296",
       "field 'header.sequence_number' = '4294967296': out of range for unsigned long "
       "(0..4294967295)"},
      {"header.sequence_number=1.5", "field 'header.sequence_number' = '1.5': not an integer"},
      {"door=" + std::string(32, 'x'), "field 'header.door' = '" + std::string(32, 'x') +
                                           "': 32 characters, beyond the IDL bound 31"},
      {"torque[0]=abc", "field 'torque[0]' = 'abc': not a number"},
      {"torque[0]=1e999", "field 'torque[0]' = '1e999': out of range for double"},
      {"torque[0]=nan", "field 'torque[0]' = 'nan': not a finite number"},
      {"torque=1.5",
       "field 'torque' = '1.5': a sequence of at most 8 elements: give a list [a, b, ...] or one "
       "element [i]"},
      {"header=1",
       "field 'header' = '1': a SampleHeader struct: set its fields (door, stamp_ns, "
       "sequence_number)"},
      {"header.door.x=1", "field 'header.door.x' = '1': a string, it has no fields"},
      {"door=", "field 'header.door' = '': no value (an empty string is \"\")"},
      {"{door: [1", "fields '{door: [1': not YAML: end of sequence flow not found"},
      {"[1, 2]", "fields '[1, 2]': neither a YAML mapping '{field: value, ...}' nor field=value"},
  };
  for (const auto& [word, expected] : cases) {
    Typed<msg::ActuatorCommand> t;
    const auto s = t.Apply({word});
    EXPECT_FALSE(s) << word;
    EXPECT_EQ(s.message(), expected) << word;
    EXPECT_EQ(t.sample, msg::ActuatorCommand()) << word;
  }
  Typed<msg::DoorEstimate> estimate;
  EXPECT_EQ(estimate.Apply({"valid=yes"}).message(),
            "field 'valid' = 'yes': not a boolean (true or false)");
  Typed<msg::ObstacleSet> obstacles;
  EXPECT_EQ(obstacles.Apply({"obstacles[0].confidence=1e39"}).message(),
            "field 'obstacles[0].confidence' = '1e39': out of range for float");
  EXPECT_TRUE(obstacles.sample.obstacles().empty());  // not grown by the failed element
}

TEST(SetField, UnknownTypeIsNamed) {
  std::string why;
  int dummy = 0;
  EXPECT_FALSE(msg::SetField("activedoor::msg::Nothing", &dummy, "x", "1", &why));
  EXPECT_EQ(why, "unknown type activedoor::msg::Nothing");
}

}  // namespace
}  // namespace activedoor::tools

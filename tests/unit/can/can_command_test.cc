// `activedoor can check` and `can dump`'s frame lines, without a CAN interface.
#include "can_command.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "activedoor/can/dbc_parser.h"

namespace activedoor::tools {
namespace {

struct CommandRun {
  int code = 0;
  std::string out;
  std::string err;
};

CommandRun Can(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  CommandRun run;
  run.code = CanCommand(args, out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CanCommandTest, CheckPrintsEveryWarningThenTheCounts) {
  const std::string path = WriteTemp("check.dbc",
                                     "BU_: Ecu\n"
                                     "BO_ 256 Status: 8 Ghost\n"
                                     " SG_ Mode M : 0|2@1+ (1,0) [0|3] \"\" Ecu\n"
                                     " SG_ A m0 : 8|8@1+ (1,0) [0|255] \"\" Ecu\n"
                                     " SG_ B m1 : 8|4@1+ (1,0) [0|99] \"\" Ecu\n"
                                     "CM_ SG_ 256 Gone \"x\";\n");
  const CommandRun run = Can({"check", path});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, path + ":2: message Status: transmitter 'Ghost' is not listed in BU_\n" +
                         path +
                         ":5: signal Status.B: range [0|99] cannot be represented in 4 unsigned "
                         "bits with factor 1, offset 0 (representable [0|15])\n" +
                         path +
                         ":6: CM_ SG_ Status.Gone: message Status has no signal 'Gone' "
                         "(statement ignored)\n" +
                         path + ": 1 messages, 3 signals (2 multiplexed), 1 nodes; 3 warnings\n");
}

TEST(CanCommandTest, CheckStrictStopsAtTheFirstWarning) {
  const std::string path = WriteTemp("strict.dbc", "BU_: Ecu\nBO_ 256 Status: 8 Ghost\n");
  const CommandRun run = Can({"check", path, "--strict"});
  EXPECT_EQ(run.code, 1);
  EXPECT_EQ(run.err, "activedoor can: " + path +
                         ":2: message Status: transmitter 'Ghost' is not listed in BU_\n");
}

TEST(CanCommandTest, CheckOfTheDoorDatabaseIsClean) {
  const CommandRun run = Can({"check", ACTIVEDOOR_DOOR_DBC, "--strict"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find(": 12 messages, 101 signals (20 multiplexed), 7 nodes; 0 warnings\n"),
            std::string::npos)
      << run.out;
}

TEST(CanCommandTest, CheckUsageErrors) {
  EXPECT_EQ(Can({"check"}).code, 2);
  EXPECT_EQ(Can({"check", "a.dbc", "b.dbc"}).code, 2);
  EXPECT_EQ(Can({"check", "a.dbc", "--count", "1"}).code, 2);
  const CommandRun missing = Can({"check", "/nonexistent/car.dbc"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(missing.err, "activedoor can: /nonexistent/car.dbc: cannot open the signal database\n");
}

// A car database as production files are: the codec refuses frames whose values lie outside
// the declared range, or whose multiplexor selects no page; dump still shows every signal.
constexpr const char* kCar =
    "BU_: Ecu\n"
    "BO_ 512 Steering: 4 Ecu\n"
    " SG_ STEER_ANGLE : 0|16@1- (0.1,0) [-500|500] \"deg\" Ecu\n"
    " SG_ STEER_RATE : 16|8@1+ (1,0) [0|100] \"deg/s\" Ecu\n"
    "BO_ 513 Gears: 2 Ecu\n"
    " SG_ Page M : 0|4@1+ (1,0) [0|15] \"\" Ecu\n"
    " SG_ Gear m1 : 8|4@1+ (1,0) [0|15] \"\" Ecu\n"
    "VAL_ 513 Gear 1 \"First\" 2 \"Second\" ;\n";

can::Database Car() {
  auto db = can::ParseDbc(kCar, "car.dbc");
  EXPECT_TRUE(db) << db.message();
  return std::move(*db);
}

can::Frame MakeFrame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  can::Frame frame;
  frame.id = id;
  frame.size = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (std::uint8_t b : bytes) frame.data[i++] = b;
  return frame;
}

TEST(CanCommandTest, DumpLineShowsFullSignalNamesOfAForeignDatabase) {
  const can::Database db = Car();
  std::map<std::uint64_t, std::uint8_t> last;
  // Angle raw 0x00C8 = 200 -> 20.0 deg; rate 50.
  EXPECT_EQ(DumpLine(db, MakeFrame(512, {0xC8, 0x00, 50, 0}), last),
            "0x200 Steering  STEER_ANGLE=20 deg STEER_RATE=50 deg/s");
}

TEST(CanCommandTest, DumpLineShowsAFrameTheCodecRefusesWithTheReason) {
  const can::Database db = Car();
  std::map<std::uint64_t, std::uint8_t> last;
  // Rate raw 200 lies outside the declared [0|100].
  const std::string line = DumpLine(db, MakeFrame(512, {0xC8, 0x00, 200, 0}), last);
  EXPECT_EQ(
      line.rfind("0x200 Steering  STEER_ANGLE=20 deg STEER_RATE=200 deg/s (outside [0|100])  [", 0),
      0u)
      << line;
  // Gear raw 3 has no VAL_ label; page 1 selects it.
  const std::string gear = DumpLine(db, MakeFrame(513, {0x01, 0x03}), last);
  EXPECT_EQ(gear.rfind("0x201 Gears  Page=1 Gear=3  [", 0), 0u) << gear;
  EXPECT_EQ(DumpLine(db, MakeFrame(513, {0x01, 0x02}), last),
            "0x201 Gears  Page=1 Gear=2 (Second)");
}

TEST(CanCommandTest, DumpLineOfAWrongLengthFrameShowsTheBytes) {
  const can::Database db = Car();
  std::map<std::uint64_t, std::uint8_t> last;
  EXPECT_EQ(DumpLine(db, MakeFrame(512, {0x01, 0x02}), last),
            "0x200 Steering  [2] 01 02  (the DBC says 4 bytes)");
}

TEST(CanCommandTest, DumpLineKeepsTheDoorDatabasesShortNames) {
  auto db = can::LoadDbc(ACTIVEDOOR_DOOR_DBC, {.strict = true});
  ASSERT_TRUE(db) << db.message();
  const can::Message* m = db->FindMessage("RemoteControl_Buttons");
  ASSERT_NE(m, nullptr);
  can::Frame frame = MakeFrame(m->id, {0, 0, 0, 0x10, 0, 0, 0, 0});  // AutoOpen: bit 28
  frame.fd = m->fd;
  std::map<std::uint64_t, std::uint8_t> last;
  const std::string line = DumpLine(*db, frame, last);
  EXPECT_NE(line.find(" AutoOpen=1"), std::string::npos) << line;
  EXPECT_EQ(line.find("Buttons_AutoOpen"), std::string::npos) << line;
}

}  // namespace
}  // namespace activedoor::tools

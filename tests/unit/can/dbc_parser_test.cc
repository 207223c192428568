#include "activedoor/can/dbc_parser.h"

#include <gtest/gtest.h>

#include <string>

namespace activedoor::can {
namespace {

// A small database touching every statement the parser understands.
constexpr const char* kSmall = R"(VERSION "test 1"

NS_ :
	NS_DESC_
	CM_
	BA_DEF_

BS_:

BU_: Ecu Drive

BO_ 256 Command: 8 Ecu
 SG_ Mode M : 0|2@1+ (1,0) [0|2] "" Drive
 SG_ Current m1 : 8|16@1- (0.001,0) [-20|20] "A" Drive
 SG_ Force m2 : 8|16@1- (0.1,0) [-2000|2000] "N" Drive,Ecu
 SG_ Big : 39|16@0+ (1,0) [0|0] "" Drive

BO_ 2164392705 Extended: 12 Drive
 SG_ Temp : 0|32@1- (1,0) [-50|150] "degC" Ecu

VAL_TABLE_ Modes 0 "Off" 1 "Current" ;
CM_ "network";
CM_ BU_ Drive "the drive";
CM_ BO_ 256 "command frame";
CM_ SG_ 256 Current "motor current
over two lines";
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;
BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN","StandardCAN_FD","ExtendedCAN_FD";
BA_DEF_ "Baudrate" INT 0 1000000;
BA_DEF_ SG_ "GenSigStartValue" FLOAT -1e9 1e9;
BA_DEF_DEF_ "GenMsgCycleTime" 0;
BA_DEF_DEF_ "VFrameFormat" "StandardCAN";
BA_ "Baudrate" 500000;
BA_ "GenMsgCycleTime" BO_ 256 10;
BA_ "VFrameFormat" BO_ 2164392705 3;
BA_ "GenSigStartValue" SG_ 256 Current 0.5;
VAL_ 256 Mode 0 "Off" 1 "Current" 2 "Force" ;
SIG_VALTYPE_ 2164392705 Temp : 1;
)";

Database ParseOk(const std::string& text) {
  Expected<Database> db = ParseDbc(text, "test.dbc");
  EXPECT_TRUE(db) << db.message();
  return db ? std::move(db.value()) : Database();
}

// Parses `text` strictly expecting an error; returns its message.
std::string ParseError(const std::string& text) {
  Expected<Database> db = ParseDbc(text, "test.dbc", {.strict = true});
  EXPECT_FALSE(db) << "parsed although malformed:\n" << text;
  return db ? std::string() : db.message();
}

std::string WithSignal(const std::string& signal_line) {
  return "BU_: Ecu\nBO_ 256 M: 8 Ecu\n" + signal_line + "\n";
}

TEST(DbcParserTest, SmallDatabaseParsesCompletely) {
  const Database db = ParseOk(kSmall);
  EXPECT_EQ(db.version(), "test 1");
  ASSERT_EQ(db.nodes().size(), 2u);
  EXPECT_EQ(db.nodes()[1].comment, "the drive");
  ASSERT_EQ(db.messages().size(), 2u);
  const Message& command = db.messages()[0];
  EXPECT_EQ(command.id, 256u);
  EXPECT_FALSE(command.extended);
  EXPECT_EQ(command.size, 8);
  EXPECT_EQ(command.transmitter, "Ecu");
  EXPECT_EQ(command.comment, "command frame");
  EXPECT_EQ(command.line, 12);
  EXPECT_EQ(command.cycle_time_ms, 10);
  EXPECT_FALSE(command.fd);
  ASSERT_EQ(command.signals.size(), 4u);
  ASSERT_TRUE(command.multiplexor.has_value());
  EXPECT_EQ(*command.multiplexor, 0u);
  EXPECT_EQ(command.signals[0].value_labels.size(), 3u);
  const Signal& current = command.signals[1];
  EXPECT_EQ(current.mux_role, MuxRole::kMultiplexed);
  EXPECT_EQ(current.mux_value, 1u);
  EXPECT_TRUE(current.is_signed);
  EXPECT_DOUBLE_EQ(current.factor, 0.001);
  EXPECT_EQ(current.unit, "A");
  EXPECT_EQ(current.comment, "motor current\nover two lines");
  EXPECT_EQ(current.line, 14);
  ASSERT_EQ(current.attributes.size(), 1u);
  EXPECT_EQ(std::get<double>(current.attributes[0].value), 0.5);
  EXPECT_EQ(command.signals[2].receivers, (std::vector<std::string>{"Drive", "Ecu"}));
  const Signal& big = command.signals[3];
  EXPECT_EQ(big.byte_order, ByteOrder::kBigEndian);
  EXPECT_DOUBLE_EQ(big.maximum, 65535.0);  // [0|0] replaced by the raw range
}

TEST(DbcParserTest, ExtendedFlagIsStrippedAndFdComesFromVFrameFormat) {
  const Database db = ParseOk(kSmall);
  const Message* extended = db.FindMessage(0x01020301, true);
  ASSERT_NE(extended, nullptr);
  EXPECT_EQ(extended->name, "Extended");
  EXPECT_TRUE(extended->fd);
  EXPECT_EQ(extended->size, 12);
  EXPECT_EQ(extended->signals[0].value_type, ValueType::kFloat32);
  EXPECT_EQ(db.FindMessage(0x01020301, false), nullptr);
}

TEST(DbcParserTest, NetworkAttributesAndDefaultsAreApplied) {
  const Database db = ParseOk(kSmall);
  EXPECT_EQ(AttributeInt(db.FindAttribute("Baudrate")), 500000);
  const Message* extended = db.FindMessage("Extended");
  ASSERT_NE(extended, nullptr);
  EXPECT_EQ(AttributeInt(extended->FindAttribute("GenMsgCycleTime")), 0);  // default
  EXPECT_FALSE(extended->cycle_time_ms.has_value());
}

TEST(DbcParserTest, LegalSectionsItDoesNotUseLoadStrictlyWithoutWarnings) {
  Expected<Database> db = ParseDbc(kSmall, "test.dbc", {.strict = true});
  ASSERT_TRUE(db) << db.message();
  EXPECT_TRUE(db->warnings().empty()) << db->warnings().front();
}

TEST(DbcParserTest, LineCommentsAreIgnored) {
  const Database db = ParseOk("// header\nBU_: Ecu // nodes\nBO_ 1 A: 1 Ecu // frame\n");
  EXPECT_EQ(db.messages().size(), 1u);
}

TEST(DbcParserTest, BadByteOrderNamesFileLineAndWhatWasExpected) {
  EXPECT_EQ(ParseError(WithSignal(" SG_ S : 0|8@2+ (1,0) [0|255] \"\" Ecu")),
            "test.dbc:3: SG_ M.S: expected '@1+', '@1-', '@0+' or '@0-' (byte order, sign) after "
            "signal length, got '@2+'");
}

TEST(DbcParserTest, MissingSignIsAByteOrderError) {
  const std::string error = ParseError(WithSignal(" SG_ S : 0|8@1 (1,0) [0|255] \"\" Ecu"));
  EXPECT_EQ(error.rfind("test.dbc:3: SG_ M.S: expected '@1+'", 0), 0u) << error;
  EXPECT_NE(error.find("got '@1('"), std::string::npos) << error;
}

TEST(DbcParserTest, EachMalformedSignalFieldIsNamed) {
  struct Case {
    std::string line;
    std::string expected;
  };
  const Case cases[] = {
      {" SG_ S 0|8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: expected ':' or a multiplexer indicator ('M' or 'm<value>') after "
       "the signal name, got '0'"},
      {" SG_ S : 0,8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: expected '|' between start bit"},
      {" SG_ S : 0|0@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: signal length in bits must be in 1..64, got '0'"},
      {" SG_ S : 0|8@1+ 1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: expected '(' before factor,offset"},
      {" SG_ S : 0|8@1+ (x,0) [0|255] \"\" Ecu", "test.dbc:3: SG_ M.S: expected a factor, got 'x'"},
      {" SG_ S : 0|8@1+ (1,0) [0 255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: expected '|' between minimum"},
      {" SG_ S : 0|8@1+ (1,0) [0|255 \"\" Ecu", "test.dbc:3: SG_ M.S: expected ']' after minimum"},
      {" SG_ S X : 0|8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: expected ':' or a multiplexer indicator"},
      {" SG_ S : 0|8@1+ (1,0) [0|255] Ecu",
       "test.dbc:3: SG_ M.S: expected a quoted unit, got 'Ecu'"},
      {" SG_ S : 0|8@1+ (1,0) [0|255] \"\" Ecu ;",
       "test.dbc:3: SG_ M.S: expected a receiving node (or Vector__XXX) after the unit, got ';'"},
      {" SG_ S : 0|8@1+ (1,0) [0|255] \"\"",
       "test.dbc:3: SG_ M.S: no receiving node after the unit (Vector__XXX assumed)"},
      {" SG_ S m1M : 0|8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: SG_ M.S: extended multiplexing ('m1M') is not decoded"},
      {" SG_ S : 0|8@1+ (1,0) [0|256] \"\" Ecu", "test.dbc:3: signal M.S: range [0|256] cannot"},
      {" SG_ S : 60|8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: signal M.S: start bit 60, 8 bits, Intel, does not fit"},
      {" SG_ S : 0|8@1+ (0,0) [0|0] \"\" Ecu", "test.dbc:3: signal M.S: factor must not be 0"},
      {" SG_ S : 0|8@1+ (1,0) [0|255] \"\" Nobody", "test.dbc:3: signal M.S: receiver 'Nobody'"},
      {" SG_ S m3 : 0|8@1+ (1,0) [0|255] \"\" Ecu",
       "test.dbc:3: signal M.S: multiplexed (m3) but the message has no multiplexor (M)"},
  };
  for (const Case& c : cases) {
    const std::string error = ParseError(WithSignal(c.line));
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << "line: " << c.line << "\n error: " << error;
  }
}

TEST(DbcParserTest, MotorolaSignalPastTheEndDoesNotFit) {
  // MSB at bit 7 of byte 7 is linear position 56; 16 bits need 72 > 64.
  const std::string error = ParseError(WithSignal(" SG_ S : 63|16@0+ (1,0) [0|0] \"\" Ecu"));
  EXPECT_NE(error.find("Motorola, does not fit the 8-byte message"), std::string::npos) << error;
}

TEST(DbcParserTest, OverlappingSignalsAreRefused) {
  const std::string error = ParseError(
      "BU_: Ecu\nBO_ 256 M: 8 Ecu\n SG_ A : 0|8@1+ (1,0) [0|0] \"\" Ecu\n"
      " SG_ B : 7|8@1+ (1,0) [0|0] \"\" Ecu\n");
  EXPECT_EQ(error, "test.dbc:4: signal M.B: overlaps another signal of the message");
}

TEST(DbcParserTest, MultiplexedSignalsMayShareBitsOnlyAcrossMuxValues) {
  const std::string base =
      "BU_: Ecu\nBO_ 256 M: 8 Ecu\n SG_ Sel M : 0|4@1+ (1,0) [0|0] \"\" Ecu\n"
      " SG_ A m0 : 8|8@1+ (1,0) [0|0] \"\" Ecu\n";
  ParseOk(base + " SG_ B m1 : 8|8@1+ (1,0) [0|0] \"\" Ecu\n");
  EXPECT_EQ(ParseError(base + " SG_ B m0 : 12|8@1+ (1,0) [0|0] \"\" Ecu\n"),
            "test.dbc:5: signal M.B (m0): overlaps another signal present with it");
  EXPECT_EQ(ParseError(base + " SG_ B m1 : 2|8@1+ (1,0) [0|0] \"\" Ecu\n"),
            "test.dbc:5: signal M.B (m1): overlaps another signal present with it");
}

TEST(DbcParserTest, SecondMultiplexorIsRefused) {
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 M: 8 Ecu\n SG_ A M : 0|4@1+ (1,0) [0|0] \"\" Ecu\n"
                       " SG_ B M : 8|4@1+ (1,0) [0|0] \"\" Ecu\n"),
            "test.dbc:4: signal M.B: a second multiplexor in the message (the first one, 'A', "
            "selects)");
}

TEST(DbcParserTest, MessageErrorsPointAtTheBoLine) {
  EXPECT_EQ(ParseError("BU_: Ecu\n\nBO_ 256 M: 9 Ecu\n").rfind("test.dbc:3: message M: 9 bytes", 0),
            0u);
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 2048 M: 8 Ecu\n"),
            "test.dbc:2: message M: id 0x800 does not fit 11 bits");
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 M: 8 Ghost\n"),
            "test.dbc:2: message M: transmitter 'Ghost' is not listed in BU_");
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 A: 8 Ecu\nBO_ 256 B: 8 Ecu\n"),
            "test.dbc:3: message B: reuses id 0x100 of A (line 2; frames decode as the first)");
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 A: 8 Ecu\nBO_ 257 A: 8 Ecu\n"),
            "test.dbc:3: message A: name used twice (first at line 2)");
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 A 8 Ecu\n"),
            "test.dbc:2: BO_ A: expected ':' after the message name, got '8'");
  EXPECT_EQ(ParseError("BU_: Ecu\nBO_ 256 A: 65 Ecu\n"),
            "test.dbc:2: BO_ A: message size in bytes must be in 0..64, got '65'");
}

TEST(DbcParserTest, StatementErrorsNameTheirLine) {
  const std::string head = "BU_: Ecu\nBO_ 256 M: 8 Ecu\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" Ecu\n";
  EXPECT_EQ(ParseError(head + "CM_ SG_ 256 T \"x\";\n"),
            "test.dbc:4: CM_ SG_ M.T: message M has no signal 'T' (statement ignored)");
  EXPECT_EQ(ParseError(head + "CM_ BO_ 999 \"x\";\n"),
            "test.dbc:4: CM_ BO_ 999: no BO_ defines message id 999 (statement ignored)");
  EXPECT_EQ(ParseError(head + "CM_ BO_ 256 \"x\"\n"),
            "test.dbc:4: CM_ BO_: missing ';' at the end of the statement");
  EXPECT_EQ(ParseError(head + "CM_ BO_ 256 \"x\" 7;\n"),
            "test.dbc:4: CM_ BO_: expected ';' at the end of the statement, got '7'");
  EXPECT_EQ(ParseError(head + "BA_ \"Nope\" BO_ 256 1;\n"),
            "test.dbc:4: BA_ \"Nope\": no BA_DEF_ defines the attribute (ignored)");
  EXPECT_EQ(ParseError(head + "BA_DEF_ BO_ \"C\" INT 0 100;\nBA_ \"C\" BO_ 256 101;\n"),
            "test.dbc:5: BA_ \"C\": value 101 is outside the BA_DEF_ range [0, 100]");
  EXPECT_EQ(ParseError(head + "BA_DEF_ BO_ \"C\" INT 0 100;\nBA_ \"C\" SG_ 256 S 1;\n"),
            "test.dbc:5: BA_ \"C\": defined for BO_ but set on SG_ (ignored)");
  EXPECT_EQ(ParseError(head + "BA_DEF_ BO_ \"E\" ENUM \"a\",\"b\";\nBA_ \"E\" BO_ 256 2;\n"),
            "test.dbc:5: BA_ \"E\": a value for attribute 'E' (enumeration index) must be in 0..1, "
            "got '2'");
  EXPECT_EQ(ParseError(head + "VAL_ 256 S 0 \"a\" 1 ;\n"),
            "test.dbc:4: VAL_ M.S: expected a quoted label after the raw value, got ';'");
  EXPECT_EQ(ParseError(head + "SIG_VALTYPE_ 256 S : 1;\n"),
            "test.dbc:4: signal M.S: 8 bits cannot hold a float (needs 32); read as an integer");
  EXPECT_EQ(ParseError(head + "VAL_TABLE_ T 0 \"x\"\n"),
            "test.dbc:4: VAL_TABLE_: missing ';' before the end of the file");
}

TEST(DbcParserTest, UnknownKeywordIsAnErrorNotASkip) {
  EXPECT_EQ(ParseError("BU_: Ecu\nFOO_ 1 2 3;\n"),
            "test.dbc:2: expected a DBC keyword (VERSION, BU_, BO_, SG_, CM_, BA_DEF_, BA_, VAL_, "
            "...), got 'FOO_'");
}

TEST(DbcParserTest, SignalOutsideAMessageIsRefused) {
  EXPECT_EQ(ParseError("BU_: Ecu\nCM_ \"x\";\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" Ecu\n"),
            "test.dbc:3: SG_: must follow its BO_ (signal outside a message)");
}

TEST(DbcParserTest, TokenizerErrorsNameTheLine) {
  EXPECT_EQ(ParseError("BU_: Ecu\nCM_ \"never closed;\n\n"),
            "test.dbc:2: string: unterminated (expected a closing '\"')");
  EXPECT_EQ(ParseError("BU_: Ecu\n\n $\n"), "test.dbc:3: character '$': not DBC outside a string");
}

TEST(DbcParserTest, EmptyTextIsAnEmptyDatabase) {
  const Database db = ParseOk("");
  EXPECT_TRUE(db.messages().empty());
}

TEST(DbcParserTest, LoadDbcNamesAMissingFile) {
  Expected<Database> db = LoadDbc("/nonexistent/door.dbc");
  ASSERT_FALSE(db);
  EXPECT_EQ(db.message(), "/nonexistent/door.dbc: cannot open the signal database");
}

}  // namespace
}  // namespace activedoor::can

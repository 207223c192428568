// The tolerant loader on the constructs production DBC files contain: each snippet loads with
// the warnings it should have, the rest of the file intact, and the same snippet loaded
// strictly fails with its first warning as the error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"

namespace activedoor::can {
namespace {

Database Tolerant(const std::string& text) {
  Expected<Database> db = ParseDbc(text, "car.dbc");
  EXPECT_TRUE(db) << db.message();
  return db ? std::move(db.value()) : Database();
}

std::string Strict(const std::string& text) {
  Expected<Database> db = ParseDbc(text, "car.dbc", {.strict = true});
  EXPECT_FALSE(db) << "loaded strictly:\n" << text;
  return db ? std::string() : db.message();
}

std::size_t SignalCount(const Database& db) {
  std::size_t n = 0;
  for (const Message& m : db.messages()) n += m.signals.size();
  return n;
}

constexpr const char* kSignal = " SG_ S : 0|8@1+ (1,0) [0|255] \"\" Ecu\n";

TEST(DbcTolerantTest, NodeListOverSeveralLinesIsOneList) {
  const Database db = Tolerant(
      "BU_: Engine Brake\n"
      "     Gateway\n"
      "\tEcu\n"
      "BO_ 1 A: 8 Gateway\n" +
      std::string(kSignal));
  ASSERT_EQ(db.nodes().size(), 4u);
  EXPECT_EQ(db.nodes()[3].name, "Ecu");
  EXPECT_EQ(db.messages().size(), 1u);
  EXPECT_TRUE(db.warnings().empty()) << db.warnings().front();
}

TEST(DbcTolerantTest, AnUnknownStatementAfterBuIsNotANodeName) {
  const Database db = Tolerant("BU_: Ecu\nFOO_ 1 2;\nBO_ 1 A: 8 Ecu\n" + std::string(kSignal));
  EXPECT_EQ(db.nodes().size(), 1u);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:2: expected a DBC keyword (VERSION, BU_, BO_, SG_, CM_, BA_DEF_, BA_, VAL_, "
            "...), got 'FOO_'; skipped up to the next statement");
  EXPECT_EQ(db.messages().size(), 1u);
}

TEST(DbcTolerantTest, TabIndentedFileLoadsWhole) {
  // Every line indented with tabs, the NS_ list included: the list must end at BS_.
  const Database db = Tolerant(
      "\tVERSION \"\"\n"
      "\tNS_ :\n"
      "\t\tCM_\n"
      "\t\tBA_DEF_\n"
      "\tBS_:\n"
      "\tBU_: Ecu Drive\n"
      "\tBO_ 256 Command: 8 Ecu\n"
      "\t\tSG_ Mode : 0|2@1+ (1,0) [0|2] \"\"\tDrive\n"
      "\t\tSG_ Torque : 8|16@1-\t(0.01,0) [-150|150] \"Nm\" Drive\n"
      "\tCM_ SG_ 256 Mode \"drive mode\";\n");
  ASSERT_EQ(db.messages().size(), 1u);
  ASSERT_EQ(db.messages()[0].signals.size(), 2u);
  EXPECT_EQ(db.messages()[0].signals[0].comment, "drive mode");
  EXPECT_TRUE(db.warnings().empty()) << db.warnings().front();
}

TEST(DbcTolerantTest, TransmitterMissingFromBuIsAWarningAndTheMessageStays) {
  const std::string text = "BU_: Ecu\nBO_ 256 Status: 8 Ghost\n" + std::string(kSignal);
  const Database db = Tolerant(text);
  ASSERT_EQ(db.messages().size(), 1u);
  EXPECT_EQ(db.messages()[0].transmitter, "Ghost");
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:2: message Status: transmitter 'Ghost' is not listed in BU_");
  EXPECT_EQ(Strict(text), db.warnings()[0]);
}

TEST(DbcTolerantTest, CommentAndValuesForAMissingSignalAreIgnoredAndTheFileGoesOn) {
  const std::string text = "BU_: Ecu\nBO_ 256 Status: 8 Ecu\n" + std::string(kSignal) +
                           "CM_ SG_ 256 Missing \"gone\";\n"
                           "VAL_ 256 Missing 0 \"Off\" 1 \"On\" ;\n"
                           "VAL_ 999 S 0 \"Off\" ;\n"
                           "CM_ SG_ 256 S \"kept\";\n"
                           "VAL_ 256 S 0 \"Off\" 1 \"On\" ;\n";
  const Database db = Tolerant(text);
  const Signal& s = db.messages()[0].signals[0];
  EXPECT_EQ(s.comment, "kept");
  EXPECT_EQ(s.value_labels.size(), 2u);
  ASSERT_EQ(db.warnings().size(), 3u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:4: CM_ SG_ Status.Missing: message Status has no signal 'Missing' "
            "(statement ignored)");
  EXPECT_EQ(db.warnings()[1],
            "car.dbc:5: VAL_ Status.Missing: message Status has no signal 'Missing' "
            "(statement ignored)");
  EXPECT_EQ(db.warnings()[2],
            "car.dbc:6: VAL_ 999: no BO_ defines message id 999 (statement ignored)");
  EXPECT_EQ(Strict(text), db.warnings()[0]);
}

TEST(DbcTolerantTest, RangeTheBitsCannotRepresentIsKeptAsWritten) {
  const std::string text =
      "BU_: Ecu\nBO_ 256 Status: 8 Ecu\n SG_ Counter : 0|4@1+ (1,0) [0|65535] \"\" Ecu\n";
  const Database db = Tolerant(text);
  EXPECT_DOUBLE_EQ(db.messages()[0].signals[0].maximum, 65535.0);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:3: signal Status.Counter: range [0|65535] cannot be represented in 4 "
            "unsigned bits with factor 1, offset 0 (representable [0|15])");
  EXPECT_EQ(Strict(text), db.warnings()[0]);
}

TEST(DbcTolerantTest, NodeListedTwiceIsKeptOnce) {
  const std::string text = "BU_: Ecu Drive Ecu\nBO_ 1 A: 8 Ecu\n" + std::string(kSignal);
  const Database db = Tolerant(text);
  EXPECT_EQ(db.nodes().size(), 2u);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0], "car.dbc:1: BU_: node 'Ecu' listed twice (kept once)");
  EXPECT_EQ(Strict(text), db.warnings()[0]);
}

TEST(DbcTolerantTest, MalformedSignalIsSkippedAndItsNeighboursStay) {
  const Database db = Tolerant(
      "BU_: Ecu\nBO_ 256 Status: 8 Ecu\n"
      " SG_ A : 0|8@1+ (1,0) [0|255] \"\" Ecu\n"
      " SG_ B : 8|8@2+ (1,0) [0|255] \"\" Ecu\n"
      " SG_ C : 16|8@1+ (1,0) [0|255] \"\" Ecu\n"
      "BO_ 257 Next: 8 Ecu\n"
      " SG_ D : 0|8@1+ (1,0) [0|255] \"\" Ecu\n");
  ASSERT_EQ(db.messages().size(), 2u);
  ASSERT_EQ(db.messages()[0].signals.size(), 2u);
  EXPECT_EQ(db.messages()[0].signals[1].name, "C");
  EXPECT_EQ(db.messages()[1].signals.size(), 1u);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:4: SG_ Status.B: expected '@1+', '@1-', '@0+' or '@0-' (byte order, sign) "
            "after signal length, got '@2+'; statement skipped");
}

TEST(DbcTolerantTest, SignalsAfterAMalformedMessageBelongToNoMessage) {
  const Database db = Tolerant("BU_: Ecu\nBO_ 256 Status 8 Ecu\n" + std::string(kSignal) +
                               "BO_ 257 Next: 8 Ecu\n" + std::string(kSignal));
  ASSERT_EQ(db.messages().size(), 1u);
  EXPECT_EQ(db.messages()[0].name, "Next");
  ASSERT_EQ(db.warnings().size(), 2u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:2: BO_ Status: expected ':' after the message name, got '8'; statement "
            "skipped");
  EXPECT_EQ(db.warnings()[1],
            "car.dbc:3: SG_: must follow its BO_ (signal outside a message); statement skipped");
}

TEST(DbcTolerantTest, MissingSemicolonBeforeTheNextStatementKeepsBoth) {
  const Database db = Tolerant("BU_: Ecu\nBO_ 256 Status: 8 Ecu\n" + std::string(kSignal) +
                               "CM_ BO_ 256 \"first\"\nCM_ SG_ 256 S \"second\";\n");
  EXPECT_EQ(db.messages()[0].comment, "first");
  EXPECT_EQ(db.messages()[0].signals[0].comment, "second");
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0], "car.dbc:4: CM_ BO_: missing ';' at the end of the statement");
}

TEST(DbcTolerantTest, SignalNameStartingWithADigitIsRead) {
  const Database db = Tolerant(
      "BO_ 245 FD: 8 Vector__XXX\n"
      " SG_ 2ndRowHeat : 0|64@1+ (1,0) [0|1] \"\" Vector__XXX\n");
  ASSERT_EQ(db.messages()[0].signals.size(), 1u);
  EXPECT_EQ(db.messages()[0].signals[0].name, "2ndRowHeat");
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:2: SG_ 2ndRowHeat: the name starts with a digit (not a C identifier)");
}

TEST(DbcTolerantTest, IndependentSignalsPseudoMessageIsListedButNeverFoundById) {
  const Database db = Tolerant(
      "BU_: Ecu\n"
      "BO_ 3221225472 VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX\n"
      " SG_ Orphan : 0|8@1+ (1,0) [0|255] \"\" Vector__XXX\n"
      "BO_ 256 Status: 8 Ecu\n" +
      std::string(kSignal) + "CM_ SG_ 3221225472 Orphan \"placed in no frame\";\n");
  ASSERT_EQ(db.messages().size(), 2u);
  EXPECT_EQ(SignalCount(db), 2u);
  EXPECT_TRUE(db.messages()[0].independent_signals);
  EXPECT_EQ(db.messages()[0].signals[0].comment, "placed in no frame");
  EXPECT_EQ(db.FindMessage(0x40000000, true), nullptr);
  EXPECT_TRUE(db.warnings().empty()) << db.warnings().front();
}

TEST(DbcTolerantTest, SignalOutsideItsFrameStaysAndTheCodecRefusesIt) {
  const Database db = Tolerant(
      "BU_: Ecu\nBO_ 256 Short: 2 Ecu\n"
      " SG_ A : 0|8@1+ (1,0) [0|255] \"\" Ecu\n"
      " SG_ Far : 40|8@1+ (1,0) [0|255] \"\" Ecu\n");
  const Message& m = db.messages()[0];
  ASSERT_EQ(m.signals.size(), 2u);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:4: signal Short.Far: start bit 40, 8 bits, Intel, does not fit the 2-byte "
            "message");
  Frame frame;
  frame.id = 256;
  frame.size = 2;
  DecodedMessage decoded;
  const Status s = Decode(m, frame, decoded);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("Far"), std::string::npos) << s.message();
}

TEST(DbcTolerantTest, MultiplexorOutsideItsFrameSelectsNothing) {
  // Reading the multiplexor would run past the payload: the message gets none.
  const Database db = Tolerant(
      "BU_: Ecu\nBO_ 256 Short: 1 Ecu\n"
      " SG_ Sel M : 8|4@1+ (1,0) [0|15] \"\" Ecu\n"
      " SG_ A m1 : 0|8@1+ (1,0) [0|255] \"\" Ecu\n");
  const Message& m = db.messages()[0];
  EXPECT_FALSE(m.multiplexor.has_value());
  ASSERT_EQ(db.warnings().size(), 2u);
  EXPECT_NE(db.warnings()[0].find("signal Short.Sel: start bit 8"), std::string::npos);
  EXPECT_NE(db.warnings()[1].find("signal Short.A: multiplexed (m1) but"), std::string::npos);
  Frame frame;
  frame.id = 256;
  frame.size = 1;
  DecodedMessage decoded;
  (void)Decode(m, frame, decoded);  // must not read past the payload
}

TEST(DbcTolerantTest, StrayCharacterIsSkippedWithAWarning) {
  const std::string text = "BU_: Ecu $\nBO_ 1 A: 8 Ecu\n" + std::string(kSignal);
  const Database db = Tolerant(text);
  EXPECT_EQ(db.messages().size(), 1u);
  ASSERT_EQ(db.warnings().size(), 1u);
  EXPECT_EQ(db.warnings()[0], "car.dbc:1: character '$': not DBC outside a string; skipped");
  EXPECT_EQ(Strict(text), "car.dbc:1: character '$': not DBC outside a string");
}

TEST(DbcTolerantTest, AttributesWithoutDefinitionAreIgnored) {
  const Database db = Tolerant("BU_: Ecu\nBO_ 256 A: 8 Ecu\n" + std::string(kSignal) +
                               "BA_ \"GenMsgCycleTime\" BO_ 256 10;\n"
                               "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 100;\n"
                               "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 5;\n"
                               "BA_ \"GenMsgCycleTime\" BO_ 256 20;\n");
  EXPECT_EQ(db.messages()[0].cycle_time_ms, 20);
  ASSERT_EQ(db.warnings().size(), 2u);
  EXPECT_EQ(db.warnings()[0],
            "car.dbc:4: BA_ \"GenMsgCycleTime\": no BA_DEF_ defines the attribute (ignored)");
  EXPECT_EQ(db.warnings()[1],
            "car.dbc:6: BA_DEF_ \"GenMsgCycleTime\": attribute defined twice (the first one is "
            "kept)");
}

TEST(DbcTolerantTest, EveryWarningNamesFileLineWhatAndWhy) {
  const Database db = Tolerant(
      "BU_: Ecu Ecu\nBO_ 256 A: 8 Ghost\n SG_ S : 0|4@1+ (1,0) [0|99] \"\" Nobody\n"
      " SG_ T : 2|4@1+ (0,0) [0|1] \"\" Ecu\nBO_ 256 B: 9 Ecu\nCM_ BU_ Nobody \"x\";\n");
  ASSERT_GE(db.warnings().size(), 6u);
  for (const std::string& w : db.warnings()) {
    // "car.dbc:<line>: <what>: <why>"
    ASSERT_EQ(w.rfind("car.dbc:", 0), 0u) << w;
    const std::size_t colon = w.find(": ", 8);
    ASSERT_NE(colon, std::string::npos) << w;
    EXPECT_GT(std::stoi(w.substr(8, colon - 8)), 0) << w;
    EXPECT_NE(w.find(": ", colon + 2), std::string::npos) << "no 'what: why' in " << w;
  }
}

TEST(DbcTolerantTest, WarningsAreInFileOrder) {
  const Database db = Tolerant(
      "BU_: Ecu\nBO_ 256 A: 8 Ghost\nBO_ 257 B: 8 Ecu\n"
      " SG_ 1x : 0|8@1+ (1,0) [0|255] \"\" Ecu\n");
  ASSERT_EQ(db.warnings().size(), 2u);
  EXPECT_EQ(db.warnings()[0].rfind("car.dbc:2:", 0), 0u) << db.warnings()[0];
  EXPECT_EQ(db.warnings()[1].rfind("car.dbc:4:", 0), 0u) << db.warnings()[1];
}

}  // namespace
}  // namespace activedoor::can

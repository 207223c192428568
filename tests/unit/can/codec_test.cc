#include "activedoor/can/codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "activedoor/can/dbc_parser.h"
#include "test_support.h"

namespace activedoor::can {
namespace {

constexpr const char* kCodecDbc = R"(BU_: Ecu
BO_ 256 Layout: 8 Ecu
 SG_ IntelByte : 4|8@1+ (1,0) [0|0] "" Ecu
 SG_ IntelSigned : 12|12@1- (1,0) [0|0] "" Ecu
 SG_ MotoWord : 31|16@0+ (1,0) [0|0] "" Ecu
 SG_ MotoOdd : 51|12@0- (1,0) [0|0] "" Ecu
BO_ 257 Scaled: 8 Ecu
 SG_ Temp : 0|8@1+ (1,-40) [-40|200] "degC" Ecu
 SG_ Force : 8|16@1- (0.1,0) [-2000|2000] "N" Ecu
 SG_ State : 24|3@1+ (1,0) [0|7] "" Ecu
 SG_ Wide : 32|32@1+ (1,0) [0|0] "" Ecu
BO_ 258 Floats: 12 Ecu
 SG_ Single : 0|32@1- (1,0) [-1000|1000] "deg" Ecu
 SG_ Double : 32|64@1- (1,0) [0|0] "" Ecu
BO_ 259 Muxed: 8 Ecu
 SG_ Sel M : 0|4@1+ (1,0) [0|0] "" Ecu
 SG_ Always : 4|4@1+ (1,0) [0|0] "" Ecu
 SG_ A m1 : 8|16@1+ (1,0) [0|0] "" Ecu
 SG_ B m2 : 8|16@1- (0.5,0) [-100|100] "" Ecu
BO_ 260 MuxLabeled: 8 Ecu
 SG_ Mode M : 0|2@1+ (1,0) [0|3] "" Ecu
 SG_ X m1 : 8|8@1+ (1,0) [0|0] "" Ecu
BO_ 261 Full: 8 Ecu
 SG_ U64 : 0|64@1+ (1,0) [0|0] "" Ecu
BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN","StandardCAN_FD","ExtendedCAN_FD";
BA_ "VFrameFormat" BO_ 258 2;
VAL_ 257 State 0 "Idle" 1 "Run" 2 "Fault" ;
VAL_ 260 Mode 0 "Off" 1 "On" ;
SIG_VALTYPE_ 258 Single : 1;
SIG_VALTYPE_ 258 Double : 2;
)";

class CodecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Expected<Database> parsed = ParseDbc(kCodecDbc, "codec.dbc");
    ASSERT_TRUE(parsed) << parsed.message();
    db_ = std::move(parsed.value());
  }
  const Message& M(const char* name) { return *db_.FindMessage(name); }
  const Signal& S(const char* message, const char* signal) {
    return *M(message).FindSignal(signal);
  }
  Frame Empty(const char* message) {
    Frame frame;
    frame.id = M(message).id;
    frame.fd = M(message).fd;
    frame.size = M(message).size;
    return frame;
  }
  Database db_;
};

TEST_F(CodecTest, IntelFieldSpansBytesLsbFirst) {
  Frame frame = Empty("Layout");
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "IntelByte"), 0xA5, frame));
  EXPECT_EQ(frame.data[0], 0x50);
  EXPECT_EQ(frame.data[1], 0x0A);
}

TEST_F(CodecTest, MotorolaFieldFollowsSawtoothNumbering) {
  Frame frame = Empty("Layout");
  // Start bit 31 = MSB of byte 3: the word is bytes 3..4, big-endian.
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "MotoWord"), 0x1234, frame));
  EXPECT_EQ(frame.data[3], 0x12);
  EXPECT_EQ(frame.data[4], 0x34);
  // Start bit 51 = bit 3 of byte 6: the 12 bits run bits 3..0 of byte 6 (the value's top
  // nibble), then all of byte 7.
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "MotoOdd"), -1, frame));
  EXPECT_EQ(frame.data[6], 0x0F);
  EXPECT_EQ(frame.data[7], 0xFF);
  EXPECT_EQ(ExtractRaw(S("Layout", "MotoWord"), frame.data), 0x1234u);
}

TEST_F(CodecTest, SignedValuesAreSignExtendedInBothByteOrders) {
  Frame frame = Empty("Layout");
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "IntelSigned"), -2048, frame));
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "MotoOdd"), -5, frame));
  EXPECT_EQ(*UnpackSignal(M("Layout"), S("Layout", "IntelSigned"), frame), -2048);
  EXPECT_EQ(*UnpackSignal(M("Layout"), S("Layout", "MotoOdd"), frame), -5);
}

TEST_F(CodecTest, PackingOneSignalLeavesTheOthersIntact) {
  Frame frame = Empty("Layout");
  frame.data.fill(0xFF);
  ASSERT_TRUE(PackSignal(M("Layout"), S("Layout", "IntelByte"), 0, frame));
  EXPECT_EQ(frame.data[0], 0x0F);
  EXPECT_EQ(frame.data[1], 0xF0);
  EXPECT_EQ(frame.data[2], 0xFF);
}

TEST_F(CodecTest, FactorAndOffsetRoundToTheNearestRawStep) {
  Frame frame = Empty("Scaled");
  ASSERT_TRUE(PackSignal(M("Scaled"), S("Scaled", "Temp"), 21.4, frame));
  EXPECT_EQ(frame.data[0], 61);  // 21.4 + 40 -> 61
  ASSERT_TRUE(PackSignal(M("Scaled"), S("Scaled", "Force"), -123.46, frame));
  EXPECT_DOUBLE_EQ(*UnpackSignal(M("Scaled"), S("Scaled", "Force"), frame), -123.5);
}

TEST_F(CodecTest, PackOutsideRangeNamesMessageSignalValueAndRange) {
  Frame frame = Empty("Scaled");
  Status s = PackSignal(M("Scaled"), S("Scaled", "Force"), 2500, frame);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "Scaled.Force (codec.dbc:9): value 2500 outside [-2000|2000] N");
  EXPECT_FALSE(PackSignal(M("Scaled"), S("Scaled", "Force"), std::nan(""), frame));
}

TEST_F(CodecTest, UnpackRefusesRawValuesOutsideTheRange) {
  Frame frame = Empty("Scaled");
  frame.data[0] = 255;  // 215 degC > 200
  Expected<double> v = UnpackSignal(M("Scaled"), S("Scaled", "Temp"), frame);
  ASSERT_FALSE(v);
  EXPECT_EQ(v.message(), "Scaled.Temp (codec.dbc:8): raw 255 -> 215 outside [-40|200] degC");
}

TEST_F(CodecTest, UnpackRefusesEnumerationValuesValDoesNotName) {
  Frame frame = Empty("Scaled");
  frame.data[3] = 5;  // State = 5, VAL_ names 0..2
  Expected<double> v = UnpackSignal(M("Scaled"), S("Scaled", "State"), frame);
  ASSERT_FALSE(v);
  EXPECT_NE(v.message().find("none of the values VAL_ defines"), std::string::npos) << v.message();
  frame.data[3] = 2;
  EXPECT_EQ(*UnpackSignal(M("Scaled"), S("Scaled", "State"), frame), 2);
}

TEST_F(CodecTest, FloatsRoundTripAndNanIsRefused) {
  Frame frame = Empty("Floats");
  ASSERT_TRUE(PackSignal(M("Floats"), S("Floats", "Single"), -12.25, frame));
  ASSERT_TRUE(PackSignal(M("Floats"), S("Floats", "Double"), 1.0 / 3.0, frame));
  EXPECT_EQ(*UnpackSignal(M("Floats"), S("Floats", "Single"), frame), -12.25);
  EXPECT_EQ(*UnpackSignal(M("Floats"), S("Floats", "Double"), frame), 1.0 / 3.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(frame.data.data(), &nan, sizeof nan);
  Expected<double> v = UnpackSignal(M("Floats"), S("Floats", "Single"), frame);
  ASSERT_FALSE(v);
  EXPECT_NE(v.message().find("not a finite number"), std::string::npos) << v.message();
}

TEST_F(CodecTest, FullWidthSixtyFourBitSignalRoundTrips) {
  Frame frame = Empty("Full");
  // 2^53 is exact in a double.
  ASSERT_TRUE(PackSignal(M("Full"), S("Full", "U64"), 9007199254740992.0, frame));
  EXPECT_EQ(ExtractRaw(S("Full", "U64"), frame.data), 9007199254740992ull);
  EXPECT_EQ(*UnpackSignal(M("Full"), S("Full", "U64"), frame), 9007199254740992.0);
}

TEST_F(CodecTest, EncodeSetsFrameFormatFromTheDatabase) {
  const Message& m = M("Floats");
  Expected<Frame> frame = Encode(m, std::vector<double>{1.0, 2.0});
  ASSERT_TRUE(frame) << frame.message();
  EXPECT_EQ(frame->id, 258u);
  EXPECT_TRUE(frame->fd);
  EXPECT_EQ(frame->size, 12);
}

TEST_F(CodecTest, EncodeChecksTheNumberOfValues) {
  Expected<Frame> frame = Encode(M("Floats"), std::vector<double>{1.0});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.message(), "Floats (codec.dbc:12): 1 values for 2 signals");
}

TEST_F(CodecTest, MultiplexorSelectsWhichSignalsAreEncodedAndDecoded) {
  const Message& m = M("Muxed");
  // Sel, Always, A, B: with Sel = 2 only B is encoded; A's out-of-range value is ignored.
  Expected<Frame> frame = Encode(m, std::vector<double>{2, 3, 1e12, -50});
  ASSERT_TRUE(frame) << frame.message();
  DecodedMessage decoded;
  ASSERT_TRUE(Decode(m, *frame, decoded));
  EXPECT_EQ(decoded.present, (std::vector<std::uint8_t>{1, 1, 0, 1}));
  EXPECT_EQ(decoded.values[1], 3);
  EXPECT_EQ(decoded.values[3], -50);
}

TEST_F(CodecTest, MultiplexorValueWithoutSignalsIsAnError) {
  const Message& m = M("Muxed");
  Frame frame = Empty("Muxed");
  frame.data[0] = 7;
  DecodedMessage decoded;
  Status s = Decode(m, frame, decoded);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "Muxed.Sel (codec.dbc:16): multiplexor value 7 selects no signal");
}

TEST_F(CodecTest, MultiplexorValueNamedByValIsValidWithoutSignals) {
  const Message& m = M("MuxLabeled");
  Frame frame = Empty("MuxLabeled");
  DecodedMessage decoded;
  ASSERT_TRUE(Decode(m, frame, decoded));  // Mode 0 "Off"
  EXPECT_EQ(decoded.present, (std::vector<std::uint8_t>{1, 0}));
  frame.data[0] = 3;  // neither a signal nor a label
  EXPECT_FALSE(Decode(m, frame, decoded));
}

TEST_F(CodecTest, DecodeRefusesAFrameOfTheWrongSizeOrId) {
  const Message& m = M("Scaled");
  Frame frame = Empty("Scaled");
  frame.size = 7;
  DecodedMessage decoded;
  Status s = Decode(m, frame, decoded);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "Scaled (codec.dbc:7): frame 0x101 has 7 bytes, the database says 8");
  frame = Empty("Layout");
  s = Decode(m, frame, decoded);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message(), "Scaled (codec.dbc:7): frame 0x100 is not 0x101");
}

TEST(CodecDoorTest, DecodeRefusesAClassicFrameOfAnFdMessage) {
  const Message& m = testing::DoorMessage("DoorSensor_Fast");
  ASSERT_TRUE(m.fd);
  std::vector<double> values(m.signals.size(), 0.0);
  Expected<Frame> frame = Encode(m, values);
  ASSERT_TRUE(frame) << frame.message();
  frame->fd = false;
  frame->bitrate_switch = false;
  DecodedMessage decoded;
  Status s = Decode(m, *frame, decoded);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("is classic CAN, the database says CAN FD"), std::string::npos)
      << s.message();
}

TEST_F(CodecTest, DecodeReusesItsStorage) {
  const Message& m = M("Scaled");
  Frame frame = Empty("Scaled");
  frame.data[0] = 40;
  DecodedMessage decoded;
  ASSERT_TRUE(Decode(m, frame, decoded));
  const double* storage = decoded.values.data();
  ASSERT_TRUE(Decode(m, frame, decoded));
  EXPECT_EQ(decoded.values.data(), storage);
}

// Every door message: random in-range values survive Encode + Decode within half a step.
TEST(DoorCodecTest, RandomValuesRoundTripThroughEveryDoorMessage) {
  std::mt19937_64 random(20240601);
  DecodedMessage decoded;
  for (const Message& m : testing::DoorDatabase().messages()) {
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> values(m.signals.size());
      for (std::size_t i = 0; i < m.signals.size(); ++i) {
        const Signal& s = m.signals[i];
        const double u = std::uniform_real_distribution<double>(0, 1)(random);
        double v = s.minimum + u * (s.maximum - s.minimum);
        if (s.value_type == ValueType::kInteger) {
          v = std::round((v - s.offset) / s.factor) * s.factor + s.offset;
          v = std::clamp(v, s.minimum, s.maximum);
        }
        if (!s.value_labels.empty()) {
          v = static_cast<double>(s.value_labels[random() % s.value_labels.size()].raw);
        }
        values[i] = v;
      }
      if (m.multiplexor) {  // pick a mux value that selects signals or is labelled
        const Signal& mux = m.signals[*m.multiplexor];
        values[*m.multiplexor] =
            static_cast<double>(mux.value_labels[random() % mux.value_labels.size()].raw);
      }
      Expected<Frame> frame = Encode(m, values);
      ASSERT_TRUE(frame) << frame.message();
      Status s = Decode(m, *frame, decoded);
      ASSERT_TRUE(s) << s.message();
      for (std::size_t i = 0; i < m.signals.size(); ++i) {
        if (!decoded.present[i]) continue;
        const Signal& sig = m.signals[i];
        const double tolerance = sig.value_type == ValueType::kInteger
                                     ? std::abs(sig.factor) * 0.5 + 1e-9
                                     : std::abs(values[i]) * 1e-6;
        EXPECT_NEAR(decoded.values[i], values[i], tolerance) << m.name << "." << sig.name;
      }
    }
  }
}

TEST(PackSignal, Float32BeyondTheFloatRangeIsAnErrorNotAnInfinity) {
  // A DBC range is a double range: a float32 signal may allow values (or, with a factor
  // below 1, scaled values) no float can hold. Converting those to float is undefined
  // behaviour (x86 gives +inf); the codec must refuse them like any raw overflow.
  Message message;
  message.name = "Wide";
  message.size = 4;
  Signal signal;
  signal.name = "Single";
  signal.length = 32;
  signal.is_signed = true;
  signal.value_type = ValueType::kFloat32;
  signal.factor = 0.5;
  signal.minimum = -1e300;
  signal.maximum = 1e300;
  message.signals.push_back(signal);
  Frame frame;
  frame.size = 4;
  EXPECT_TRUE(PackSignal(message, signal, 1e38, frame));      // scaled 2e38: a float
  const Status s = PackSignal(message, signal, 3e38, frame);  // scaled 6e38: no float
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("outside the float32 range"), std::string::npos) << s.message();
  EXPECT_FALSE(PackSignal(message, signal, -1e200, frame));
}

}  // namespace
}  // namespace activedoor::can

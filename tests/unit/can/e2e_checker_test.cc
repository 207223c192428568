#include "activedoor/can/e2e_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/e2e_protector.h"
#include "test_support.h"

namespace activedoor::can {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::uint16_t kDataId = 0x0D21;

// Bit-by-bit CRC-8 with polynomial 0x1D, independent of the table in the library.
std::uint8_t ReferenceCrc(const std::vector<std::uint8_t>& bytes) {
  std::uint8_t crc = 0x00;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0x1D)
                         : static_cast<std::uint8_t>(crc << 1);
    }
  }
  return crc;
}

Frame Payload(std::uint8_t size = 8) {
  Frame frame;
  frame.id = 0x120;
  frame.fd = true;
  frame.size = size;
  for (std::uint8_t i = 1; i < size; ++i) frame.data[i] = static_cast<std::uint8_t>(0x10 * i);
  return frame;
}

std::span<const std::uint8_t> Bytes(const Frame& frame) { return {frame.data.data(), frame.size}; }

TEST(E2eProtectorTest, CrcCoversDataIdLowHighThenBytesAfterTheCrc) {
  Frame frame = Payload();
  E2eProtector protector(kDataId);
  ASSERT_TRUE(protector.Protect(frame));
  std::vector<std::uint8_t> covered = {0x21, 0x0D};
  covered.insert(covered.end(), frame.data.begin() + 1, frame.data.begin() + frame.size);
  EXPECT_EQ(frame.data[0], ReferenceCrc(covered));
}

TEST(E2eProtectorTest, CounterCountsZeroToFourteenAndKeepsTheHighNibble) {
  Frame frame = Payload();
  frame.data[1] = 0xA0;
  E2eProtector protector(kDataId);
  for (int i = 0; i < 31; ++i) {
    ASSERT_TRUE(protector.Protect(frame));
    EXPECT_EQ(E2eCounter(Bytes(frame)), i % 15);
    EXPECT_EQ(frame.data[1] & 0xF0, 0xA0);
  }
}

TEST(E2eProtectorTest, FrameTooShortForTheHeaderIsRefused) {
  Frame frame = Payload(1);
  E2eProtector protector(kDataId);
  EXPECT_FALSE(protector.Protect(frame));
}

class E2eCheckerTest : public ::testing::Test {
 protected:
  E2eCheckerTest() : checker_(Config()) {}
  static E2eCheckerConfig Config() {
    E2eCheckerConfig config;
    config.data_id = kDataId;
    config.timeout_ns = 3 * kMs;
    return config;
  }
  E2eResult SendNext() {
    Frame frame = Payload();
    EXPECT_TRUE(protector_.Protect(frame));
    last_ = frame;
    now_ += kMs;
    return checker_.Check(Bytes(frame), now_);
  }
  E2eProtector protector_{kDataId};
  E2eChecker checker_;
  Frame last_;
  std::int64_t now_ = 0;
};

TEST_F(E2eCheckerTest, DefaultConfigIsValid) { EXPECT_TRUE(Config().Validate()); }

TEST_F(E2eCheckerTest, InvalidConfigNamesTheField) {
  E2eCheckerConfig config = Config();
  config.window_size = 0;
  Status s = config.Validate();
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("window_size"), std::string::npos) << s.message();
  config = Config();
  config.max_delta_counter = 15;
  EXPECT_FALSE(E2eChecker::Create(config));
  config = Config();
  config.min_ok_valid = 9;
  EXPECT_FALSE(config.Validate());
  config = Config();
  config.min_ok_init = 2;  // below min_ok_valid: VALID could not hold
  EXPECT_FALSE(config.Validate());
}

TEST_F(E2eCheckerTest, FirstFramesInitialiseThenDataIsReleasedOnlyWhenValid) {
  EXPECT_EQ(checker_.state(), E2eState::kNoData);
  E2eResult r = SendNext();
  EXPECT_EQ(r.status, E2eStatus::kOk);
  EXPECT_EQ(r.state, E2eState::kInit);
  EXPECT_FALSE(r.released);
  r = SendNext();
  EXPECT_EQ(r.state, E2eState::kInit);
  EXPECT_FALSE(r.released);
  r = SendNext();
  EXPECT_EQ(r.state, E2eState::kInit);
  r = SendNext();  // min_ok_init = 4
  EXPECT_EQ(r.state, E2eState::kValid);
  EXPECT_TRUE(r.released);
}

TEST_F(E2eCheckerTest, CorruptFirstFrameKeepsNoData) {
  Frame frame = Payload();
  ASSERT_TRUE(protector_.Protect(frame));
  frame.data[3] ^= 0x04;
  const E2eResult r = checker_.Check(Bytes(frame), kMs);
  EXPECT_EQ(r.status, E2eStatus::kError);
  EXPECT_EQ(r.state, E2eState::kNoData);
}

TEST_F(E2eCheckerTest, CounterFifteenIsAnErrorEvenWithAMatchingCrc) {
  Frame frame = Payload();
  frame.data[1] = 0x0F;
  frame.data[0] = E2eCrc(kDataId, Bytes(frame));
  EXPECT_EQ(checker_.Check(Bytes(frame), kMs).status, E2eStatus::kError);
}

TEST_F(E2eCheckerTest, ShortPayloadIsAnError) {
  const std::uint8_t one[1] = {0};
  EXPECT_EQ(checker_.Check(one, kMs).status, E2eStatus::kError);
}

TEST_F(E2eCheckerTest, CounterWrapFromFourteenToZeroIsOk) {
  for (int i = 0; i < 40; ++i) {
    const E2eResult r = SendNext();
    ASSERT_EQ(r.status, E2eStatus::kOk) << i;
  }
}

TEST_F(E2eCheckerTest, PollBeforeAnyFrameReportsNothing) {
  EXPECT_FALSE(checker_.Poll(100 * kMs).has_value());
  EXPECT_EQ(checker_.state(), E2eState::kNoData);
}

TEST_F(E2eCheckerTest, TimeoutIsReportedOncePerTimeoutPeriod) {
  for (int i = 0; i < 4; ++i) SendNext();
  ASSERT_EQ(checker_.state(), E2eState::kValid);
  const std::int64_t last = now_;
  EXPECT_FALSE(checker_.Poll(last + 3 * kMs).has_value());  // exactly at the limit: fine
  std::optional<E2eResult> r = checker_.Poll(last + 3 * kMs + 1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->status, E2eStatus::kNoNewData);
  EXPECT_FALSE(r->released);
  EXPECT_FALSE(checker_.Poll(last + 5 * kMs).has_value());
  EXPECT_TRUE(checker_.Poll(last + 6 * kMs + 1).has_value());
  EXPECT_EQ(checker_.counters().no_new_data, 2u);
  EXPECT_EQ(checker_.state(), E2eState::kInvalid);  // 2 errors > max_error_valid
}

TEST_F(E2eCheckerTest, RepeatedFrameDoesNotRefreshTheDeadline) {
  for (int i = 0; i < 3; ++i) SendNext();
  const std::int64_t fresh = now_;
  for (int i = 1; i <= 5; ++i) {
    EXPECT_EQ(checker_.Check(Bytes(last_), fresh + i * kMs).status, E2eStatus::kRepeated);
  }
  EXPECT_TRUE(checker_.Poll(fresh + 5 * kMs).has_value());
}

TEST_F(E2eCheckerTest, InvalidRecoversAfterAFullWindowOfCleanFrames) {
  for (int i = 0; i < 4; ++i) SendNext();
  Frame bad = Payload();
  for (int i = 0; i < 2; ++i) checker_.Check(Bytes(bad), now_);
  ASSERT_EQ(checker_.state(), E2eState::kInvalid);
  int frames_to_valid = 0;
  while (checker_.state() != E2eState::kValid && frames_to_valid < 20) {
    const E2eResult r = SendNext();
    EXPECT_EQ(r.released, r.state == E2eState::kValid);
    ++frames_to_valid;
  }
  // No error may remain in the 8-entry window: 8 clean frames after the last error.
  EXPECT_EQ(frames_to_valid, 8);
}

TEST_F(E2eCheckerTest, ResetReturnsToNoData) {
  for (int i = 0; i < 3; ++i) SendNext();
  checker_.Reset();
  EXPECT_EQ(checker_.state(), E2eState::kNoData);
  EXPECT_EQ(SendNext().state, E2eState::kInit);
}

TEST(E2eConfigForTest, DoorMessageGivesItsDataIdAndThreeCycleTimeout) {
  const Message& fast = testing::DoorMessage("DoorSensor_Fast");
  Expected<E2eCheckerConfig> config = E2eConfigFor(fast);
  ASSERT_TRUE(config) << config.message();
  EXPECT_EQ(config->data_id, *fast.e2e_data_id);
  EXPECT_EQ(config->timeout_ns, 3 * kMs);
  EXPECT_TRUE(config->Validate());
}

// A one-message database whose state machine numbers come from its own attributes.
Database StateMachineDb(const std::string& attributes) {
  const std::string text = R"(VERSION ""
BU_: A B
BO_ 288 Fast: 8 A
 SG_ Fast_Crc : 0|8@1+ (1,0) [0|255] "" B
 SG_ Fast_Counter : 8|4@1+ (1,0) [0|14] "" B
 SG_ Fast_Value : 16|8@1+ (1,0) [0|255] "" B
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;
BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN","reserved","J1939PG","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","StandardCAN_FD","ExtendedCAN_FD";
BA_DEF_ BO_ "E2EDataId" INT 0 65535;
BA_DEF_ BO_ "E2EWindowSize" INT 1 32;
BA_DEF_ BO_ "E2EMinOkStateValid" INT 1 32;
BA_DEF_ BO_ "E2EMinOkStateInvalid" INT 1 32;
BA_DEF_ BO_ "E2EMaxErrorStateInvalid" INT 0 31;
BA_ "GenMsgCycleTime" BO_ 288 1;
BA_ "VFrameFormat" BO_ 288 14;
BA_ "E2EDataId" BO_ 288 3361;
)" + attributes;
  Expected<Database> db = ParseDbc(text, "sm.dbc");
  EXPECT_TRUE(db) << db.message();
  return db ? std::move(*db) : Database();
}

TEST(E2eConfigForTest, StateMachineNumbersComeFromTheDbcAttributes) {
  // The door database declares them for every message (BA_DEF_DEF_).
  const Message& fast = testing::DoorMessage("DoorSensor_Fast");
  Expected<E2eCheckerConfig> door = E2eConfigFor(fast);
  ASSERT_TRUE(door) << door.message();
  EXPECT_EQ(door->window_size, *AttributeInt(fast.FindAttribute("E2EWindowSize")));
  EXPECT_EQ(door->min_ok_invalid, *AttributeInt(fast.FindAttribute("E2EMinOkStateInvalid")));
  EXPECT_EQ(door->max_error_valid, *AttributeInt(fast.FindAttribute("E2EMaxErrorStateValid")));
  // A message of its own: window 5, 4 OKs to stay VALID, 5 to recover, 1 error tolerated.
  const Database db = StateMachineDb(R"(BA_ "E2EWindowSize" BO_ 288 5;
BA_ "E2EMinOkStateValid" BO_ 288 4;
BA_ "E2EMinOkStateInvalid" BO_ 288 5;
BA_ "E2EMaxErrorStateInvalid" BO_ 288 1;
)");
  ASSERT_NE(db.FindMessage("Fast"), nullptr);
  Expected<E2eCheckerConfig> config = E2eConfigFor(*db.FindMessage("Fast"));
  ASSERT_TRUE(config) << config.message();
  EXPECT_EQ(config->window_size, 5);
  EXPECT_EQ(config->min_ok_valid, 4);
  EXPECT_EQ(config->min_ok_invalid, 5);
  EXPECT_EQ(config->max_error_invalid, 1);
  EXPECT_EQ(config->min_ok_init, 4) << "no attribute: the default";
}

TEST(E2eConfigForTest, StateMachineNumbersThatDoNotFitAreAnErrorNamingTheMessage) {
  const Database db = StateMachineDb(R"(BA_ "E2EWindowSize" BO_ 288 4;
BA_ "E2EMinOkStateInvalid" BO_ 288 6;
)");
  ASSERT_NE(db.FindMessage("Fast"), nullptr);
  Expected<E2eCheckerConfig> config = E2eConfigFor(*db.FindMessage("Fast"));
  ASSERT_FALSE(config);
  EXPECT_NE(config.message().find("Fast (sm.dbc:3)"), std::string::npos) << config.message();
  EXPECT_NE(config.message().find("min_ok_invalid must be 1..window_size"), std::string::npos)
      << config.message();
}

// Drives `checker` to INVALID with a full window of errors, then counts the good frames of
// `protector` until it is VALID again.
int FramesToRecover(E2eChecker& checker, E2eProtector& protector, std::int64_t& now) {
  auto good = [&] {
    Frame frame = Payload();
    EXPECT_TRUE(protector.Protect(frame));
    now += kMs;
    return checker.Check(Bytes(frame), now);
  };
  for (int i = 0; i < 10; ++i) good();
  EXPECT_EQ(checker.state(), E2eState::kValid);
  const Frame bad = Payload();  // CRC 0: wrong
  for (int i = 0; i < checker.config().window_size; ++i) checker.Check(Bytes(bad), now += kMs);
  EXPECT_EQ(checker.state(), E2eState::kInvalid);
  int frames = 0;
  while (checker.state() != E2eState::kValid && frames < 40) {
    const E2eResult r = good();
    EXPECT_EQ(r.released, r.state == E2eState::kValid);
    ++frames;
  }
  return frames;
}

TEST(E2eStateMachineTest, InvalidRecoversAfterTheConfiguredNumberOfValidFrames) {
  // After a window full of errors, k good frames leave k OKs and W - k errors in the window.
  // INVALID -> VALID needs errors <= MaxErrorStateInvalid and OKs >= MinOkStateInvalid, so
  // k = max(W - MaxErrorStateInvalid, MinOkStateInvalid), and not one frame earlier.
  for (const char* attributes : {"", R"(BA_ "E2EWindowSize" BO_ 288 5;
BA_ "E2EMinOkStateValid" BO_ 288 3;
BA_ "E2EMinOkStateInvalid" BO_ 288 3;
BA_ "E2EMaxErrorStateInvalid" BO_ 288 1;
)",
                                 R"(BA_ "E2EWindowSize" BO_ 288 12;
BA_ "E2EMinOkStateInvalid" BO_ 288 10;
BA_ "E2EMaxErrorStateInvalid" BO_ 288 0;
)"}) {
    const Database db = StateMachineDb(attributes);
    ASSERT_NE(db.FindMessage("Fast"), nullptr);
    Expected<E2eCheckerConfig> config = E2eConfigFor(*db.FindMessage("Fast"));
    ASSERT_TRUE(config) << config.message();
    config->data_id = kDataId;
    E2eChecker checker(*config);
    E2eProtector protector(kDataId);
    std::int64_t now = 0;
    const int expected = std::max(config->window_size - config->max_error_invalid,
                                  static_cast<int>(config->min_ok_invalid));
    EXPECT_EQ(FramesToRecover(checker, protector, now), expected) << attributes;
  }
}

TEST(E2eStateMachineTest, DuplicatedStreamReleasesEachFrameOnceAndStaysValid) {
  // Every frame arrives twice (a gateway that forwards twice, a stuck retransmission). The
  // profile calls the copy REPEATED: not OK, not an error, and its data is not used. With the
  // door's window of 8 the window holds 4 OKs and 4 REPEATED, which is MinOkStateValid = 4:
  // VALID holds. From NODATA the 4th OK comes with the 7th frame (OK R OK R OK R OK).
  E2eCheckerConfig config = *E2eConfigFor(testing::DoorMessage("DoorSensor_Fast"));
  config.data_id = kDataId;
  ASSERT_EQ(config.window_size, 8);
  ASSERT_EQ(config.min_ok_valid, 4);
  ASSERT_EQ(config.min_ok_init, 4);
  E2eChecker checker(config);
  E2eProtector protector(config.profile, kDataId);
  std::int64_t now = 0;
  int frames = 0, released = 0;
  for (int i = 0; i < 100; ++i) {
    Frame frame = Payload();
    ASSERT_TRUE(protector.Protect(frame));
    for (int copy = 0; copy < 2; ++copy) {
      now += kMs / 2;
      const E2eResult r = checker.Check(Bytes(frame), now);
      ++frames;
      EXPECT_EQ(r.status, copy == 0 ? E2eStatus::kOk : E2eStatus::kRepeated) << frames;
      if (copy == 1) {
        EXPECT_FALSE(r.released) << "a repeated frame's data is never used";
      }
      if (frames >= 7) {
        EXPECT_EQ(r.state, E2eState::kValid) << frames;
      } else {
        EXPECT_EQ(r.state, E2eState::kInit) << frames;
      }
      released += r.released ? 1 : 0;
    }
  }
  EXPECT_EQ(released, 100 - 3) << "every original from the 4th on, no copy";
  EXPECT_EQ(checker.counters().repeated, 100u);
}

TEST(E2eConfigForTest, UnprotectedMessageIsRefused) {
  Message plain;
  plain.name = "Plain";
  plain.file = "x.dbc";
  plain.line = 7;
  Expected<E2eCheckerConfig> config = E2eConfigFor(plain);
  ASSERT_FALSE(config);
  EXPECT_EQ(config.message(), "Plain (x.dbc:7): not E2E-protected (no E2EDataId attribute)");
}

}  // namespace
}  // namespace activedoor::can

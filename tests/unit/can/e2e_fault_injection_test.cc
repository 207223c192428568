// E2E protection against the communication faults of ISO 26262-6 Annex D (D.2.4):
// corruption, repetition, loss, delay / timeout, insertion, masquerade, wrong sequence.
// A simulated sensor node sends DoorSensor_Fast every 1 ms over the in-process bus; the
// receiver runs the codec and the E2E checker as the hal does. Each test injects one fault
// class and shows it is detected and its data withheld; the last shows clean traffic,
// jittered within the deadline, raises nothing over 10,000 frames.
#include <gtest/gtest.h>

#include <deque>
#include <optional>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/e2e_checker.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/in_process_bus.h"
#include "test_support.h"

namespace activedoor::can {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Sender (sensor node) -> in-process bus -> receiver (hal: decode + E2E), 1 ms cycle.
class Link {
 public:
  Link()
      : message_(testing::DoorMessage("DoorSensor_Fast")),
        sender_(bus_.Connect()),
        receiver_(bus_.Connect()),
        protector_(E2eProtectorFor(message_, *message_.e2e_data_id)),
        checker_(*E2eConfigFor(message_)) {}

  // The frame the sensor node sends in cycle `cycle` (angle rises with the cycle).
  Frame MakeFrame(std::uint16_t data_id) {
    std::vector<double> values(message_.signals.size(), 0.0);
    values[*message_.SignalIndex("DoorSensorFast_HingeAngle")] = 0.0001 * (cycle_ % 20000);
    values[*message_.SignalIndex("DoorSensorFast_Accel")] = -0.25;
    values[*message_.SignalIndex("DoorSensorFast_AngleValid")] = 1;
    Frame frame = *Encode(message_, values);
    if (data_id == *message_.e2e_data_id) {
      EXPECT_TRUE(protector_.Protect(frame));
    } else {
      E2eProtector other(protector_.profile(), data_id, protector_.next_counter());
      EXPECT_TRUE(other.Protect(frame));
    }
    return frame;
  }
  Frame MakeFrame() { return MakeFrame(*message_.e2e_data_id); }

  void Send(const Frame& frame) {
    bus_.set_now(now_);
    ASSERT_TRUE(sender_->Send(frame));
  }

  // Receives what is waiting, checks it, then polls for the deadline; advances 1 ms.
  void Receive() {
    for (;;) {
      Expected<std::optional<ReceivedFrame>> received = receiver_->Receive();
      ASSERT_TRUE(received);
      if (!received->has_value()) break;
      const Frame& frame = (*received)->frame;
      const E2eResult result =
          checker_.Check({frame.data.data(), frame.size}, (*received)->kernel_stamp_ns);
      results_.push_back(result);
      if (result.released) {
        ASSERT_TRUE(Decode(message_, frame, decoded_));
        ++released_;
      }
    }
    if (std::optional<E2eResult> timeout = checker_.Poll(now_)) results_.push_back(*timeout);
    now_ += kMs;
    ++cycle_;
  }

  // One normal cycle: send a fresh frame, receive it.
  void Cycle() {
    Send(MakeFrame());
    Receive();
  }
  void Cycles(int n) {
    for (int i = 0; i < n; ++i) Cycle();
  }

  // Runs clean until VALID and forgets the results so far.
  void Settle() {
    Cycles(10);
    ASSERT_EQ(checker_.state(), E2eState::kValid);
    results_.clear();
  }

  std::vector<E2eStatus> Statuses() const {
    std::vector<E2eStatus> out;
    for (const E2eResult& r : results_) out.push_back(r.status);
    return out;
  }
  bool AnyReleasedWith(E2eStatus status) const {
    for (const E2eResult& r : results_) {
      if (r.status == status && r.released) return true;
    }
    return false;
  }

  const Message& message_;
  InProcessBus bus_;
  std::unique_ptr<InProcessEndpoint> sender_;
  std::unique_ptr<InProcessEndpoint> receiver_;
  E2eProtector protector_;
  E2eChecker checker_;
  DecodedMessage decoded_;
  std::vector<E2eResult> results_;
  std::int64_t now_ = 0;
  int cycle_ = 0;
  int released_ = 0;
};

using S = E2eStatus;

TEST(E2eFaultInjectionTest, CorruptionOnTheWireIsAnErrorAndItsDataIsWithheld) {
  Link link;
  link.Settle();
  link.bus_.set_tap([](Frame& f) {
    f.data[4] ^= 0x10;
    return true;
  });
  link.Cycle();
  link.bus_.set_tap(nullptr);
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kError}));
  EXPECT_FALSE(link.results_[0].released);
}

TEST(E2eFaultInjectionTest, SustainedCorruptionTurnsTheStateInvalid) {
  Link link;
  link.Settle();
  link.bus_.set_tap([](Frame& f) {
    f.data[2] ^= 0x01;
    return true;
  });
  link.Cycles(2);
  EXPECT_EQ(link.checker_.state(), E2eState::kInvalid);
  link.bus_.set_tap(nullptr);
  const int released = link.released_;
  // The first clean frame skips the two lost counters (wrong sequence); then the errors must
  // leave the 8-entry window before anything is released again.
  link.Cycles(8);
  EXPECT_EQ(link.released_, released);
  EXPECT_EQ(link.Statuses()[2], S::kWrongSequence);
  link.Cycles(1);
  EXPECT_EQ(link.checker_.state(), E2eState::kValid);
}

// Profile 5's CRC-16/CCITT (0x1021, Hamming distance 4 up to 32751 bits): every 1- and 2-bit
// error in the 16-byte Drive1_Feedback is detected, and every 8-bit burst of the codeword.
TEST(E2eFaultInjectionTest, EverySingleDoubleAndShortBurstCorruptionIsDetected) {
  const Message& feedback = testing::DoorMessage("Drive1_Feedback");
  ASSERT_EQ(*E2eProfileOf(feedback), E2eProfile::kP05);
  E2eProtector protector(E2eProfile::kP05, *feedback.e2e_data_id);
  Frame clean;
  clean.size = feedback.size;
  for (std::uint8_t i = 3; i < clean.size; ++i) clean.data[i] = static_cast<std::uint8_t>(i * 37);
  ASSERT_TRUE(protector.Protect(clean));
  const int bits = 8 * clean.size;
  // Bits in transmission order: byte by byte, most significant bit first.
  auto flip = [](Frame& frame, int p) {
    frame.data[p / 8] ^= static_cast<std::uint8_t>(0x80 >> (p % 8));
  };
  auto detected = [&](const Frame& frame) {
    const std::span<const std::uint8_t> bytes(frame.data.data(), frame.size);
    return E2eReadCrc(E2eProfile::kP05, bytes) !=
           E2eComputeCrc(E2eProfile::kP05, *feedback.e2e_data_id, bytes);
  };
  int cases = 0;
  for (int a = 0; a < bits; ++a) {
    Frame one = clean;
    flip(one, a);
    ASSERT_TRUE(detected(one)) << "bit " << a;
    ++cases;
    for (int b = a + 1; b < bits; ++b) {
      Frame two = one;
      flip(two, b);
      ASSERT_TRUE(detected(two)) << "bits " << a << "," << b;
      ++cases;
    }
  }
  // Bursts of exactly 8 bits. The CRC sits in bytes 0..1 but is computed last (over bytes
  // 2..n-1, then the data ID): a burst inside the CRC field alone leaves the data intact and
  // is always detected, one inside bytes 2..n-1 is a burst of the codeword and always
  // detected; one straddling bytes 1 and 2 is two short error runs at opposite ends of the
  // codeword, detected with CRC-16's 65535/65536 probability (the CAN frame's own CRC-17
  // catches such wire bursts first).
  int straddling = 0, straddling_missed = 0;
  for (int start = 0; start + 8 <= bits; ++start) {
    const bool across_crc = start > 8 && start < 16;
    for (int pattern = 0x81; pattern < 0x100; pattern += 2) {
      Frame burst = clean;
      for (int k = 0; k < 8; ++k) {
        if (pattern & (1 << k)) flip(burst, start + k);
      }
      if (across_crc) {
        ++straddling;
        straddling_missed += detected(burst) ? 0 : 1;
        continue;
      }
      ASSERT_TRUE(detected(burst)) << "burst at " << start;
      ++cases;
    }
  }
  EXPECT_LT(straddling_missed * 100, straddling) << straddling_missed << " of " << straddling;
  EXPECT_GT(cases, 8000);
}

// Every CAN FD frame of the door's database is protected strongly enough that no 3-bit error
// passes its CRC (Profile 1's CRC-8 let about 0.4 % of them through over 8..16 bytes; see
// e2e_residual_bench). Exhaustive over all bit triples of the largest frames of each size.
TEST(E2eFaultInjectionTest, NoThreeBitErrorPassesTheCrcOfAnFdFrame) {
  for (const char* name : {"DoorSensor_Fast", "Drive1_Feedback"}) {
    const Message& m = testing::DoorMessage(name);
    ASSERT_TRUE(m.fd) << name;
    Expected<E2eProfile> profile = E2eProfileOf(m);
    ASSERT_TRUE(profile) << profile.message();
    E2eProtector protector = E2eProtectorFor(m, *m.e2e_data_id);
    Frame clean;
    clean.fd = true;
    clean.size = m.size;
    for (std::uint8_t i = 3; i < clean.size; ++i) clean.data[i] = static_cast<std::uint8_t>(i * 53);
    ASSERT_TRUE(protector.Protect(clean));
    const int bits = 8 * clean.size;
    auto flip = [](Frame& f, int p) {
      f.data[p / 8] ^= static_cast<std::uint8_t>(0x80 >> (p % 8));
    };
    int missed = 0;
    for (int a = 0; a < bits; ++a) {
      for (int b = a + 1; b < bits; ++b) {
        for (int c = b + 1; c < bits; ++c) {
          Frame f = clean;
          flip(f, a);
          flip(f, b);
          flip(f, c);
          const std::span<const std::uint8_t> bytes(f.data.data(), f.size);
          missed += E2eReadCrc(*profile, bytes) == E2eComputeCrc(*profile, *m.e2e_data_id, bytes);
        }
      }
    }
    EXPECT_EQ(missed, 0) << name << " (" << ToString(*profile) << ")";
  }
}

TEST(E2eFaultInjectionTest, RepeatedFrameIsReportedAndNotReleased) {
  Link link;
  link.Settle();
  const Frame frame = link.MakeFrame();
  link.Send(frame);
  link.Send(frame);
  link.Receive();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kOk, S::kRepeated}));
  EXPECT_FALSE(link.AnyReleasedWith(S::kRepeated));
}

TEST(E2eFaultInjectionTest, StuckSenderRepeatingOneFrameTimesOutAndInvalidates) {
  Link link;
  link.Settle();
  const Frame stuck = link.MakeFrame();
  for (int i = 0; i < 10; ++i) {
    link.Send(stuck);
    link.Receive();
  }
  const auto statuses = link.Statuses();
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), S::kRepeated), 9);
  EXPECT_GE(std::count(statuses.begin(), statuses.end(), S::kNoNewData), 2);
  EXPECT_EQ(link.checker_.state(), E2eState::kInvalid);
}

TEST(E2eFaultInjectionTest, SingleLostFrameIsCountedAndToleratedAsOkSomeLost) {
  Link link;
  link.Settle();
  link.MakeFrame();  // sent into the void
  link.Receive();
  link.Cycle();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kOkSomeLost}));
  EXPECT_EQ(link.results_[0].lost_frames, 1);
  EXPECT_TRUE(link.results_[0].released);
  EXPECT_EQ(link.checker_.counters().lost_frames, 1u);
}

TEST(E2eFaultInjectionTest, LossBeyondToleranceIsAWrongSequence) {
  Link link;
  link.Settle();
  link.bus_.set_tap([](Frame&) { return false; });
  link.Cycles(2);
  link.bus_.set_tap(nullptr);
  link.Cycle();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kWrongSequence}));
  EXPECT_EQ(link.results_[0].lost_frames, 2);
  EXPECT_FALSE(link.results_[0].released);
}

TEST(E2eFaultInjectionTest, LongLossTimesOutAndInvalidates) {
  Link link;
  link.Settle();
  link.bus_.set_tap([](Frame&) { return false; });
  link.Cycles(8);
  const auto statuses = link.Statuses();
  EXPECT_EQ(statuses, (std::vector<S>{S::kNoNewData, S::kNoNewData}));
  EXPECT_EQ(link.checker_.state(), E2eState::kInvalid);
}

TEST(E2eFaultInjectionTest, DelayedFrameIsCaughtByTheDeadline) {
  Link link;
  link.Settle();
  const Frame late = link.MakeFrame();
  for (int i = 0; i < 4; ++i) link.Receive();  // 4 ms without a frame: > 3 ms deadline
  link.Send(late);
  link.Receive();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kNoNewData, S::kOk}));
}

TEST(E2eFaultInjectionTest, DelayedFramesOvertakenByNewerOnesAreWrongSequence) {
  Link link;
  link.Settle();
  std::deque<Frame> held;
  for (int i = 0; i < 3; ++i) held.push_back(link.MakeFrame());  // held back in a gateway
  link.Cycle();                                                  // a newer frame gets through
  for (const Frame& f : held) link.Send(f);
  link.Receive();
  // The newer frame skips 3 counters, the oldest held one goes backwards: both wrong
  // sequences. The checker resynchronises on them, so the two after count as in order, but
  // with two errors in the window the state is INVALID and none of it is released.
  EXPECT_EQ(link.Statuses(),
            (std::vector<S>{S::kWrongSequence, S::kWrongSequence, S::kOk, S::kOk}));
  for (const E2eResult& r : link.results_) EXPECT_FALSE(r.released);
  EXPECT_EQ(link.checker_.state(), E2eState::kInvalid);
}

TEST(E2eFaultInjectionTest, InsertedFrameWithoutValidProtectionIsAnError) {
  Link link;
  link.Settle();
  Frame forged;
  forged.id = link.message_.id;
  forged.fd = true;
  forged.bitrate_switch = true;
  forged.size = link.message_.size;
  forged.data = {0x00, 0x05, 0x20, 0x4E};
  link.Send(forged);
  link.Cycle();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kError, S::kOk}));
}

TEST(E2eFaultInjectionTest, InsertedReplayOfAnOldFrameIsDetected) {
  Link link;
  link.Settle();
  const Frame recorded = link.MakeFrame();
  link.Send(recorded);
  link.Receive();
  link.Cycles(5);
  link.Send(recorded);  // replayed 5 cycles later
  link.Receive();
  link.Cycle();
  const auto statuses = link.Statuses();
  ASSERT_EQ(statuses.size(), 8u);
  EXPECT_EQ(statuses[6], S::kWrongSequence);
  EXPECT_FALSE(link.results_[6].released);
}

TEST(E2eFaultInjectionTest, InsertedFrameThatLooksGenuineMakesTheGenuineOneRepeat) {
  Link link;
  link.Settle();
  // A faulty node with the right data ID sends the next counter before the real sender.
  E2eProtector impostor(link.protector_.profile(), *link.message_.e2e_data_id,
                        link.protector_.next_counter());
  Frame inserted = link.MakeFrame();  // advances the real counter too: rebuild from impostor
  link.protector_ =
      E2eProtector(link.protector_.profile(), *link.message_.e2e_data_id, impostor.next_counter());
  ASSERT_TRUE(impostor.Protect(inserted));
  link.Send(inserted);
  link.Cycle();  // genuine frame with the same counter
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kOk, S::kRepeated}));
}

TEST(E2eFaultInjectionTest, MasqueradeWithAnotherMessagesDataIdIsAnError) {
  Link link;
  link.Settle();
  // Same CAN id, size and counter, but protected as Drive1_Command: the CRC cannot match.
  const std::uint16_t other = *testing::DoorMessage("Drive1_Command").e2e_data_id;
  link.Send(link.MakeFrame(other));
  link.Receive();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kError}));
  EXPECT_FALSE(link.results_[0].released);
}

TEST(E2eFaultInjectionTest, EveryOtherDoorDataIdIsRejected) {
  Link link;
  link.Settle();
  for (const Message& m : testing::DoorDatabase().messages()) {
    if (m.e2e_data_id == link.message_.e2e_data_id) continue;
    link.Send(link.MakeFrame(*m.e2e_data_id));
  }
  link.Receive();
  for (const E2eResult& r : link.results_) EXPECT_EQ(r.status, S::kError);
  EXPECT_EQ(link.results_.size(), testing::DoorDatabase().messages().size() - 1);
}

TEST(E2eFaultInjectionTest, SwappedFramesAreAWrongSequence) {
  Link link;
  link.Settle();
  const Frame first = link.MakeFrame();
  const Frame second = link.MakeFrame();
  link.Send(second);
  link.Send(first);
  link.Receive();
  EXPECT_EQ(link.Statuses(), (std::vector<S>{S::kOkSomeLost, S::kWrongSequence}));
  EXPECT_FALSE(link.results_[1].released);
}

TEST(E2eFaultInjectionTest, CleanTrafficOf10000FramesRaisesNoAlarm) {
  Link link;
  // Deterministic arrival jitter of up to 0.9 ms, inside the 3 ms deadline.
  std::uint32_t lcg = 12345;
  for (int i = 0; i < 10'000; ++i) {
    lcg = lcg * 1664525u + 1013904223u;
    const std::int64_t jitter = static_cast<std::int64_t>(lcg >> 8) % 900'000;
    link.bus_.set_now(link.now_ + jitter);
    ASSERT_TRUE(link.sender_->Send(link.MakeFrame()));
    link.Receive();
  }
  for (const E2eResult& r : link.results_) ASSERT_EQ(r.status, S::kOk);
  EXPECT_EQ(link.results_.size(), 10'000u);
  EXPECT_EQ(link.checker_.state(), E2eState::kValid);
  const E2eCounters& c = link.checker_.counters();
  EXPECT_EQ(c.ok, 10'000u);
  EXPECT_EQ(c.error + c.repeated + c.wrong_sequence + c.no_new_data + c.ok_some_lost, 0u);
  EXPECT_EQ(link.released_, 10'000 - 3);  // all but the INIT frames
  EXPECT_NEAR(link.decoded_.values[*link.message_.SignalIndex("DoorSensorFast_Accel")], -0.25,
              1e-9);
}

}  // namespace
}  // namespace activedoor::can

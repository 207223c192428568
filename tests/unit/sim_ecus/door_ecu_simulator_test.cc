// DoorEcuSimulator on its own: the door at rest without commands, the 5 ms command timeout,
// and that every frame it sends passes the hal's E2E check and decodes.
#include "activedoor/sim/ecus/door_ecu_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/sensor_node.h"

namespace activedoor::sim::ecus {
namespace {

constexpr std::int64_t kMs = 1'000'000;

can::Database LoadDb() {
  auto db = can::LoadDbc(ACTIVEDOOR_DEFAULT_DBC);
  EXPECT_TRUE(db) << db.message();
  return std::move(*db);
}

DoorEcuConfig DefaultConfig() {
  auto door =
      LoadSwingDoorParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) + "/swing_door_bmw3_like.yaml");
  EXPECT_TRUE(door) << door.message();
  DoorEcuConfig c;
  c.door = std::move(*door);
  c.seed = 7;
  return c;
}

DoorEcuSimulator Make(const DoorEcuConfig& c) {
  auto sim = DoorEcuSimulator::Create(LoadDb(), c);
  EXPECT_TRUE(sim) << sim.message();
  return std::move(*sim);
}

// Plays the hal's side: encodes Drive1_Command frames.
class CommandSender {
 public:
  CommandSender()
      : db_(LoadDb()), encoder_(std::move(*devices::DriveCommandEncoder::Create(db_, 1))) {}
  can::Frame Encode(double torque, bool enable = true) {
    auto f = encoder_.Encode({.enable = enable, .brake_release = enable, .torque = torque});
    EXPECT_TRUE(f) << f.message();
    return *f;
  }

 private:
  can::Database db_;
  devices::DriveCommandEncoder encoder_;
};

TEST(DoorEcuSimulator, DoorWithoutCommandsStaysAtItsDetentRestPosition) {
  DoorEcuConfig c = DefaultConfig();
  DoorEcuSimulator probe = Make(c);
  const auto& rest = probe.plant().model().detent().rest_positions();
  ASSERT_FALSE(rest.empty());
  c.initial_angle = rest.front();
  DoorEcuSimulator sim = Make(c);
  for (std::int64_t t = 0; t < 2000; ++t) {
    auto frames = sim.Step(t * kMs, {});
    ASSERT_TRUE(frames) << frames.message();
  }
  EXPECT_FALSE(sim.drive().enabled);
  EXPECT_FALSE(sim.drive().brake_released);
  EXPECT_EQ(sim.drive().torque, 0.0);
  EXPECT_NEAR(sim.plant().state().angle, rest.front(), 1e-6) << "held by brake and detent";
}

TEST(DoorEcuSimulator, CommandThatStopsComingGivesZeroTorqueAfterFiveMs) {
  DoorEcuSimulator sim = Make(DefaultConfig());
  CommandSender hal;
  std::int64_t t = 0;
  for (; t < 10; ++t) {
    const can::Frame cmd = hal.Encode(12.0);
    ASSERT_TRUE(sim.Step(t * kMs, {&cmd, 1}));
  }
  ASSERT_TRUE(sim.drive().enabled) << "E2E VALID after a few frames";
  EXPECT_DOUBLE_EQ(sim.drive().torque, 12.0);
  const std::int64_t last = (t - 1) * kMs;
  int held = 0;
  for (; t * kMs - last < 5 * kMs; ++t) {
    ASSERT_TRUE(sim.Step(t * kMs, {}));
    EXPECT_DOUBLE_EQ(sim.drive().torque, 12.0) << "still within 5 ms at " << t << " ms";
    ++held;
  }
  EXPECT_EQ(held, 4) << "steps 1..4 ms after the last command keep its torque";
  ASSERT_TRUE(sim.Step(t * kMs, {}));
  EXPECT_EQ(sim.drive().torque, 0.0) << "safe torque off 5 ms after the last command";
  EXPECT_FALSE(sim.drive().enabled);
  EXPECT_FALSE(sim.drive().brake_released);
}

TEST(DoorEcuSimulator, CorruptedCommandsAreRejectedAndNeverApplied) {
  DoorEcuSimulator sim = Make(DefaultConfig());
  CommandSender hal;
  for (std::int64_t t = 0; t < 20; ++t) {
    can::Frame cmd = hal.Encode(20.0);
    cmd.data[0] ^= 0x5A;  // CRC wrong
    ASSERT_TRUE(sim.Step(t * kMs, {&cmd, 1}));
  }
  EXPECT_EQ(sim.rejected_commands(), 20u);
  EXPECT_EQ(sim.drive().torque, 0.0);
}

// A passive door (drive_fitted = false) has no drive ECU: valid commands do nothing, no
// Drive1_Feedback goes out, and no holding brake resists. Near the rest position 0.35 rad a
// user torque of 20 N m moves it: more than the hinge's and detent's 6.5 N m of breakaway plus
// the few N m of detent and gravity there, less than that plus the 40 N m of an engaged brake,
// which holds the fitted door.
TEST(DoorEcuSimulator, PassiveDoorHasNoDriveNoFeedbackAndNoBrake) {
  for (const bool fitted : {true, false}) {
    DoorEcuConfig c = DefaultConfig();
    c.initial_angle = 0.35;
    c.drive_fitted = fitted;
    DoorEcuSimulator sim = Make(c);
    auto fb = devices::DriveFeedbackDecoder::Create(sim.database(), 1);
    ASSERT_TRUE(fb);
    CommandSender hal;
    int feedback_frames = 0;
    for (std::int64_t t = 0; t < 20; ++t) {  // a released command: enabled, 12 N m
      const can::Frame cmd = hal.Encode(12.0);
      auto frames = sim.Step(t * kMs, {&cmd, 1});
      ASSERT_TRUE(frames) << frames.message();
      for (const can::Frame& f : *frames) feedback_frames += f.id == fb->message().id ? 1 : 0;
    }
    EXPECT_EQ(sim.drive().enabled, fitted);
    EXPECT_EQ(sim.drive().torque, fitted ? 12.0 : 0.0);
    EXPECT_EQ(feedback_frames, fitted ? 20 : 0);
    // No more commands: the fitted drive times out and brakes; then the user pushes.
    for (std::int64_t t = 20; t < 40; ++t) ASSERT_TRUE(sim.Step(t * kMs, {}));  // comes to rest
    const double start = sim.plant().state().angle;
    sim.SetUserContact({.torque = 20.0, .contact_force = 18.0});
    for (std::int64_t t = 40; t < 540; ++t) ASSERT_TRUE(sim.Step(t * kMs, {}));
    const double moved = sim.plant().state().angle - start;
    if (fitted) {
      EXPECT_NEAR(moved, 0.0, 1e-6) << "held by the brake";
    } else {
      EXPECT_GT(moved, 0.01) << "nothing brakes a passive door";
    }
  }
}

TEST(DoorEcuSimulator, FramesPassTheE2eCheckAndDecode) {
  DoorEcuSimulator sim = Make(DefaultConfig());
  const can::Database& db = sim.database();
  auto fast = devices::SensorNodeFastCodec::Create(db);
  auto slow = devices::SensorNodeSlowCodec::Create(db);
  auto fb = devices::DriveFeedbackDecoder::Create(db, 1);
  ASSERT_TRUE(fast && slow && fb);
  auto fast_rx = devices::ProtectedReceiver::Create(fast->message());
  auto slow_rx = devices::ProtectedReceiver::Create(slow->message());
  auto fb_rx = devices::ProtectedReceiver::Create(fb->message());
  ASSERT_TRUE(fast_rx && slow_rx && fb_rx);

  int n_fast = 0, n_slow = 0, n_fb = 0;
  devices::SensorNodeFast f;
  devices::SensorNodeSlow s;
  devices::DriveFeedback d;
  for (std::int64_t t = 0; t < 1000; ++t) {
    const std::int64_t now = t * kMs;
    auto frames = sim.Step(now, {});
    ASSERT_TRUE(frames) << frames.message();
    for (const can::Frame& frame : *frames) {
      if (frame.id == fast->message().id) {
        if (fast_rx->Check(frame, now).released) {
          ASSERT_TRUE(fast->Decode(frame, f));
          ++n_fast;
        }
      } else if (frame.id == slow->message().id) {
        slow_rx->Check(frame, now);
        ASSERT_TRUE(slow->Decode(frame, s));
        ++n_slow;
      } else if (frame.id == fb->message().id) {
        if (fb_rx->Check(frame, now).released) {
          ASSERT_TRUE(fb->Decode(frame, d));
          ++n_fb;
        }
      } else if (frame.id != 321u) {  // DoorLock_Status: door_lock_sim_test
        ADD_FAILURE() << "unexpected frame id " << frame.id;
      }
    }
  }
  EXPECT_GE(n_fast, 995) << "every 1 ms frame released once VALID";
  EXPECT_GE(n_fb, 995);
  EXPECT_EQ(n_slow, 10) << "DoorSensor_Slow every 100 ms";
  EXPECT_EQ(slow_rx->checker().counters().error, 0u);
  EXPECT_GE(slow_rx->checker().counters().ok, 9u) << "counter advanced by one each frame";
  EXPECT_TRUE(fast_rx->valid(999 * kMs));
  EXPECT_TRUE(fb_rx->valid(999 * kMs));
  EXPECT_TRUE(f.angle_valid);
  EXPECT_NEAR(f.hinge_angle, sim.plant().state().angle, 0.01);
  EXPECT_TRUE(s.inclination_valid);
  EXPECT_TRUE(d.ready);
  EXPECT_FALSE(d.fault);
}

}  // namespace
}  // namespace activedoor::sim::ecus

// The door lock inside DoorEcuSimulator: a door pushed shut is caught by the plant, the lock
// reports it on DoorLock_Status with the closing speed judged against its window; Release on
// DoorLock_Command unlatches the plant; RemoteControl_Buttons goes on the bus once powered.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/sim/ecus/door_ecu_simulator.h"

namespace activedoor::sim::ecus {
namespace {

using devices::LatchPosition;
using devices::LockRequestCode;
constexpr std::int64_t kMs = 1'000'000;

can::Database LoadDb() {
  auto db = can::LoadDbc(ACTIVEDOOR_DEFAULT_DBC);
  EXPECT_TRUE(db) << db.message();
  return std::move(*db);
}

DoorEcuConfig Config() {
  auto door =
      LoadSwingDoorParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) + "/swing_door_bmw3_like.yaml");
  EXPECT_TRUE(door) << door.message();
  DoorEcuConfig c;
  c.door = std::move(*door);
  c.seed = 5;
  return c;
}

// The hal's side of the lock: decodes DoorLock_Status, encodes DoorLock_Command.
struct LockPeer {
  can::Database db = LoadDb();
  devices::DoorLockStatusCodec status = std::move(*devices::DoorLockStatusCodec::Create(db));
  devices::DoorLockCommandCodec command = std::move(*devices::DoorLockCommandCodec::Create(db));
  devices::ProtectedReceiver rx = std::move(*devices::ProtectedReceiver::Create(status.message()));
  devices::RemoteButtonsCodec buttons = std::move(*devices::RemoteButtonsCodec::Create(db));
  std::optional<devices::DoorLockStatus> last;
  std::optional<devices::RemoteButtons> last_buttons;
  int status_frames = 0;
  int button_frames = 0;

  void Read(const std::vector<can::Frame>& frames, std::int64_t now) {
    for (const can::Frame& f : frames) {
      if (f.id == status.message().id) {
        ++status_frames;
        if (rx.Check(f, now).status != can::E2eStatus::kError) {
          devices::DoorLockStatus s;
          ASSERT_TRUE(status.Decode(f, s));
          last = s;
        }
      } else if (f.id == buttons.message().id) {
        ++button_frames;
        devices::RemoteButtons b;
        ASSERT_TRUE(buttons.Decode(f, b));
        last_buttons = b;
      }
    }
  }
};

// Pushes the door shut from 0.35 rad with a constant closing hand torque, the drive off and
// its brake released, until the plant latches (at most 5 s); returns the simulator.
DoorEcuSimulator CloseWith(double user_torque, LockPeer& peer, bool expect_latch = true) {
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), Config()));
  auto hal = std::move(*devices::DriveCommandEncoder::Create(peer.db, 1));
  sim.SetUserContact({.torque = user_torque, .contact_force = 0.0});
  double before = 0.0;
  for (std::int64_t t = 0; t < 5000 && !sim.plant().state().latched; ++t) {
    before = -sim.plant().state().velocity;
    const can::Frame free = *hal.Encode({.enable = false, .brake_release = true});
    auto frames = sim.Step(t * kMs, {&free, 1});
    EXPECT_TRUE(frames) << frames.message();
    peer.Read(*frames, t * kMs);
    if (sim.plant().state().latched) {
      EXPECT_DOUBLE_EQ(*sim.last_latch_speed(), before) << "the closing speed before the catch";
    }
  }
  EXPECT_EQ(sim.plant().state().latched, expect_latch) << "hand torque " << user_torque;
  return sim;
}

TEST(DoorLockSim, StatusEvery20MsWhileNothingChanges) {
  LockPeer peer;
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), Config()));
  for (std::int64_t t = 0; t < 1000; ++t) peer.Read(*sim.Step(t * kMs, {}), t * kMs);
  EXPECT_EQ(peer.status_frames, 50);
  ASSERT_TRUE(peer.last);
  EXPECT_EQ(peer.last->latch, LatchPosition::kOpen);
  EXPECT_TRUE(peer.last->ajar);
  EXPECT_EQ(peer.button_frames, 0) << "receiver not powered before SetButtons";
  EXPECT_FALSE(sim.last_latch_speed());
}

TEST(DoorLockSim, GentleCloseEndsInTheMainLatchInsideTheWindow) {
  LockPeer peer;
  DoorEcuSimulator sim = CloseWith(-12.0, peer);
  ASSERT_TRUE(sim.last_latch_speed());
  const double v = *sim.last_latch_speed();
  std::printf("hand torque -12 Nm: caught at %.3f rad/s\n", v);
  ASSERT_GE(v, 0.1);
  ASSERT_LE(v, 0.6);
  sim.Step(6000 * kMs, {});  // the status of the change goes out in the step after it
  peer.Read(*sim.Step(6001 * kMs, {}), 6001 * kMs);
  ASSERT_TRUE(peer.last);
  EXPECT_EQ(peer.last->latch, LatchPosition::kMainLatch);
  EXPECT_FALSE(peer.last->ajar);
  EXPECT_EQ(sim.lock().slams(), 0u);
}

TEST(DoorLockSim, SlammedDoorIsLatchedAndCountedAsASlam) {
  LockPeer peer;
  DoorEcuSimulator sim = CloseWith(-30.0, peer);
  std::printf("hand torque -30 Nm: caught at %.3f rad/s\n", *sim.last_latch_speed());
  EXPECT_GT(*sim.last_latch_speed(), 0.6);
  EXPECT_EQ(sim.lock().latch(), LatchPosition::kMainLatch);
  EXPECT_EQ(sim.lock().slams(), 1u);
  EXPECT_EQ(sim.lock().last_latch()->outcome, LatchOutcome::kSlam);
}

TEST(DoorLockSim, DoorTooSlowToCompressTheSealIsNotCaught) {
  LockPeer peer;
  DoorEcuSimulator sim = CloseWith(-10.0, peer, /*expect_latch=*/false);
  EXPECT_GT(sim.plant().state().angle, 0.0);
  EXPECT_LT(sim.plant().state().angle, 0.015) << "resting against the seal";
  EXPECT_EQ(sim.lock().latch(), LatchPosition::kOpen);
  EXPECT_FALSE(sim.last_latch_speed());
}

TEST(DoorLockSim, StatusGoesOutAtOnceWhenTheLatchChanges) {
  LockPeer peer;
  DoorEcuSimulator sim = CloseWith(-12.0, peer);
  ASSERT_TRUE(peer.last);
  EXPECT_EQ(peer.last->latch, LatchPosition::kMainLatch) << "sent in the step of the catch";
}

TEST(DoorLockSim, ReleaseCommandUnlatchesThePlantAndThePackingPushesTheDoorOpen) {
  DoorEcuConfig c = Config();
  c.initially_latched = true;
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), c));
  LockPeer peer;
  ASSERT_TRUE(sim.plant().state().latched);
  std::optional<std::int64_t> opened_ms;
  for (std::int64_t t = 0; t < 500; ++t) {
    std::vector<can::Frame> in;
    if (t % 20 == 0) in.push_back(*peer.command.Encode(LockRequestCode::kRelease));
    auto frames = sim.Step(t * kMs, in);
    ASSERT_TRUE(frames);
    peer.Read(*frames, t * kMs);
    if (t == 100) {
      EXPECT_EQ(peer.last->latch, LatchPosition::kReleasing);
    }
    if (!opened_ms && !sim.plant().state().latched) opened_ms = t;
  }
  ASSERT_TRUE(opened_ms) << "released";
  // The lock's E2E receiver is VALID with the 4th command (60 ms), then 80 ms release time.
  EXPECT_NEAR(static_cast<double>(*opened_ms), 140.0, 2.0);
  EXPECT_EQ(sim.lock_request(), LockRequestCode::kRelease);
  EXPECT_EQ(peer.last->latch, LatchPosition::kOpen);
  EXPECT_GT(sim.plant().state().angle, 0.005) << "the seal pushed the door off the latch";
  EXPECT_FALSE(sim.last_latch_speed()) << "starting latched is no catch";
}

TEST(DoorLockSim, LockCommandWithBadCrcIsRejectedAndNeverReleases) {
  DoorEcuConfig c = Config();
  c.initially_latched = true;
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), c));
  LockPeer peer;
  for (std::int64_t t = 0; t < 300; ++t) {
    std::vector<can::Frame> in;
    if (t % 20 == 0) {
      can::Frame f = *peer.command.Encode(LockRequestCode::kRelease);
      f.data[0] ^= 0x33;
      in.push_back(f);
    }
    ASSERT_TRUE(sim.Step(t * kMs, in));
  }
  EXPECT_TRUE(sim.plant().state().latched);
  EXPECT_EQ(sim.rejected_lock_commands(), 15u);
  EXPECT_EQ(sim.lock().latch(), LatchPosition::kMainLatch);
}

TEST(DoorLockSim, ButtonsGoOnTheBusOncePoweredAndAtOnceOnAChange) {
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), Config()));
  LockPeer peer;
  sim.SetButtons({});
  for (std::int64_t t = 0; t < 100; ++t) peer.Read(*sim.Step(t * kMs, {}), t * kMs);
  EXPECT_EQ(peer.button_frames, 5);
  sim.SetButtons({.auto_open = true, .source = devices::ButtonSource::kRemoteKey});
  peer.Read(*sim.Step(100 * kMs + 1, {}), 100 * kMs + 1);  // 0 ms after the last cyclic one
  EXPECT_EQ(peer.button_frames, 6);
  ASSERT_TRUE(peer.last_buttons);
  EXPECT_TRUE(peer.last_buttons->auto_open);
  EXPECT_EQ(peer.last_buttons->source, devices::ButtonSource::kRemoteKey);
}

TEST(DoorLockSim, ActuatorForceFollowsTheTorqueThroughTheSpindleJacobian) {
  auto sim = std::move(*DoorEcuSimulator::Create(LoadDb(), Config()));
  auto kin = SpindleKinematics::Create(0.400, 0.076, 0.360);
  ASSERT_TRUE(kin);
  can::Database db = LoadDb();
  auto encoder = std::move(*devices::DriveCommandEncoder::Create(db, 1));
  auto decoder = std::move(*devices::DriveFeedbackDecoder::Create(db, 1));
  devices::DriveFeedback fb;
  for (std::int64_t t = 0; t < 10; ++t) {
    const can::Frame cmd = *encoder.Encode({.enable = true, .brake_release = true, .torque = 20.0});
    auto frames = sim.Step(t * kMs, {&cmd, 1});
    for (const can::Frame& f : *frames) {
      if (f.id == decoder.message().id) {
        ASSERT_TRUE(decoder.Decode(f, fb));
      }
    }
  }
  const double expected = 20.0 * kin->Jacobian(sim.plant().state().angle);
  EXPECT_GT(expected, 100.0) << "a lever of a few cm: hundreds of N";
  EXPECT_NEAR(fb.actuator_force, expected, 0.05 * expected + 0.1);
}

}  // namespace
}  // namespace activedoor::sim::ecus

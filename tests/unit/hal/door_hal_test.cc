// hal.door_hal in lock-step: a fake sensor node and drive ECU on an in-process CAN bus, a fake
// controller publishing actuator_command and door_mode, and a probe on the hal's outputs.
// Checks the ports first, then the bridge and every rule of the safety gate end to end.
#include "activedoor/hal/door_hal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/in_process_bus.h"
#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/hal/register.h"
#include "activedoor/msg/health.h"
#include "activedoor/state_machine/door_state_machine_component.h"
#include "test_components.h"

namespace activedoor::hal {
namespace {

using namespace std::chrono_literals;
using testing::LockstepWorld;

// The sensor node and drive 1 of a swing door: every ms one DoorSensor_Fast and one
// Drive1_Feedback frame; records the Drive1_Command frames the hal sends.
class FakeEcu {
 public:
  explicit FakeEcu(can::InProcessBus& bus)
      : bus_(bus),
        endpoint_(bus.Connect()),
        db_(std::move(*can::LoadDbc(ACTIVEDOOR_DEFAULT_DBC))),
        fast_(std::move(*devices::SensorNodeFastCodec::Create(db_))),
        feedback_(std::move(*devices::DriveFeedbackEncoder::Create(db_, 1))),
        command_(std::move(*devices::DriveCommandDecoder::Create(db_, 1))),
        lock_status_(std::move(*devices::DoorLockStatusCodec::Create(db_))),
        lock_command_(std::move(*devices::DoorLockCommandCodec::Create(db_))),
        buttons_codec_(std::move(*devices::RemoteButtonsCodec::Create(db_))) {}

  // Sends this millisecond's frames and reads what the hal sent.
  void Step(runtime::Time now) {
    bus_.set_now(now.count());
    auto fast = fast_.Encode(sensor);
    ASSERT_TRUE(fast) << fast.message();
    if (alter_sensor) {
      alter_sensor(fast_.message(), *fast);
      ASSERT_TRUE(can::E2eRefreshCrc(fast_.message(), *fast));
    }
    if (corrupt_sensor_crc) fast->data[0] ^= 0x5A;
    if (send_sensor) {
      ASSERT_TRUE(endpoint_->Send(*fast));
    }
    auto fb = feedback_.Encode(drive);
    ASSERT_TRUE(fb) << fb.message();
    if (alter_feedback) {
      alter_feedback(feedback_.message(), *fb);
      ASSERT_TRUE(can::E2eRefreshCrc(feedback_.message(), *fb));
    }
    if (send_feedback) {
      ASSERT_TRUE(endpoint_->Send(*fb));
    }
    // The lock and the remote control every 20 ms (and the remote at once on a change).
    const bool slot = now.count() % 20'000'000 == 0;
    if (send_lock && slot) {
      auto f = lock_status_.Encode(lock);
      ASSERT_TRUE(f) << f.message();
      ASSERT_TRUE(endpoint_->Send(*f));
    }
    if (send_buttons && (slot || buttons != buttons_sent_)) {
      auto f = buttons_codec_.Encode(buttons);
      ASSERT_TRUE(f) << f.message();
      if (corrupt_buttons_crc) f->data[0] ^= 0x0F;
      ASSERT_TRUE(endpoint_->Send(*f));
      buttons_sent_ = buttons;
    }
    while (true) {
      auto r = endpoint_->Receive();
      ASSERT_TRUE(r) << r.message();
      if (!*r) break;
      if ((*r)->frame.id == lock_command_.message().id) {
        devices::LockRequestCode request;
        ASSERT_TRUE(lock_command_.Decode((*r)->frame, request));
        lock_requests.push_back(request);
        continue;
      }
      if ((*r)->frame.id != command_.message().id) continue;
      devices::DriveCommand c;
      ASSERT_TRUE(command_.Decode((*r)->frame, c));
      last_command = c;
      ++commands_received;
    }
  }

  devices::SensorNodeFast sensor{
      .angle_valid = true, .accel_valid = true, .hinge_angle = 0.75, .accel = 0.5};
  devices::DriveFeedback drive{.enabled = true,
                               .brake_released = true,
                               .ready = true,
                               .encoder_count = 1234,
                               .motor_current = 1.5,
                               .temperature = 30.0};
  devices::DoorLockStatus lock{.latch = devices::LatchPosition::kMainLatch};
  devices::RemoteButtons buttons;
  // Alter a protected frame before it is sent; its CRC is recomputed afterwards (a sender
  // that encodes wrongly, not a corrupted wire).
  std::function<void(const can::Message&, can::Frame&)> alter_sensor;
  std::function<void(const can::Message&, can::Frame&)> alter_feedback;
  bool corrupt_sensor_crc = false;
  bool corrupt_buttons_crc = false;
  bool send_sensor = true;
  bool send_feedback = true;
  bool send_lock = true;
  bool send_buttons = false;
  std::vector<devices::LockRequestCode> lock_requests;  // DoorLock_Command frames of the hal
  std::optional<devices::DriveCommand> last_command;
  int commands_received = 0;

 private:
  can::InProcessBus& bus_;
  std::unique_ptr<can::InProcessEndpoint> endpoint_;
  can::Database db_;
  devices::SensorNodeFastCodec fast_;
  devices::DriveFeedbackEncoder feedback_;
  devices::DriveCommandDecoder command_;
  devices::DoorLockStatusCodec lock_status_;
  devices::DoorLockCommandCodec lock_command_;
  devices::RemoteButtonsCodec buttons_codec_;
  devices::RemoteButtons buttons_sent_;
};

// Stands in for a controller and the state machine: publishes the set command (while
// `sending`) of `source` and, if `publishes_mode`, the door mode with its law every ms.
class FakeController final : public runtime::Component {
 public:
  explicit FakeController(runtime::ComponentContext c) : Component(std::move(c)) {}
  bool sending = true;
  bool publishes_mode = true;
  double torque = 0.0;
  msg::ActuatorControlMode actuator_mode = msg::ACTUATOR_MODE_TORQUE;
  msg::CommandSource source = msg::COMMAND_SOURCE_MOTION_CONTROL;
  msg::DoorModeState mode = msg::MODE_AUTO_OPEN;
  msg::ControlLaw law = msg::LAW_MOTION_CONTROL;
  msg::LockRequest lock_request = msg::LOCK_REQUEST_NONE;

 private:
  void Tick() {
    if (publishes_mode) {
      msg::DoorMode m;
      m.state(mode);
      m.active_law(law);
      m.lock_request(lock_request);
      (void)mode_.Publish(m);
    }
    if (!sending) return;
    msg::ActuatorCommand c;
    c.mode(actuator_mode);
    c.source(source);
    c.torque({torque});
    (void)command_.Publish(c);
  }
  runtime::Output<msg::ActuatorCommand> command_{*this, "actuator_command", "control"};
  runtime::Output<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

class Probe final : public runtime::Component {
 public:
  explicit Probe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::optional<msg::SensorFrame> frame;
  std::optional<msg::ActuatorStatus> status;
  std::vector<msg::ComponentHealth> health;
  std::vector<msg::UserCommand> user_commands;

 private:
  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
                                           [this](const msg::SensorFrame& f) { frame = f; }};
  runtime::Input<msg::ActuatorStatus> status_{*this, "actuator_status", "control",
                                              [this](const msg::ActuatorStatus& s) { status = s; }};
  runtime::Input<msg::UserCommand> user_{
      *this, "user_command", "command",
      [this](const msg::UserCommand& c) { user_commands.push_back(c); }};
  runtime::Input<msg::ComponentHealth> health_{*this, "component_health", "diagnostics",
                                               [this](const msg::ComponentHealth& h) {
                                                 if (h.component_name() == "hal")
                                                   health.push_back(h);
                                               }};
};

bool HasFault(const msg::ComponentHealth& h, const std::string& text) {
  for (const auto& f : h.faults()) {
    if (f.message().to_string().find(text) != std::string::npos) return true;
  }
  return false;
}

struct HalWorld {
  can::InProcessBus bus;
  ScopedInProcessBus registration{"hal_test", bus};
  FakeEcu ecu{bus};
  LockstepWorld w;
  DoorHal& hal;
  FakeController& controller;
  Probe& probe;

  explicit HalWorld(runtime::ParameterMap params = {})
      : hal(w.Add<DoorHal>("hal", WithDefaults(std::move(params)))),
        controller(w.Add<FakeController>("controller")),
        probe(w.Add<Probe>("probe")) {}

  static runtime::ParameterMap WithDefaults(runtime::ParameterMap p) {
    p.emplace("can_interface", "inproc:hal_test");
    p.emplace("torque_limit", "30");
    p.emplace("rate_limit", "100000");
    p.emplace("command_timeout", "10");
    return p;
  }
  // Runs `d` in 1 ms steps: the ECU sends its frames, then the hal and the others tick.
  void Run(runtime::Duration d) {
    const runtime::Time end = w.loop.clock().Now() + d;
    while (w.loop.clock().Now() < end) {
      ecu.Step(w.loop.clock().Now());
      w.loop.RunFor(1ms);
    }
    ecu.Step(w.loop.clock().Now());  // collect what the hal sent in the last tick
  }
};

TEST(DoorHal, DeclaresItsPortsAndIsRegistered) {
  runtime::ComponentRegistry registry;
  RegisterComponents(registry);
  ASSERT_NE(registry.Find("hal.door_hal"), nullptr);
  HalWorld h;
  std::vector<std::string> topics;
  for (const auto* p : h.hal.ports()) topics.push_back(p->declared_topic());
  EXPECT_EQ(topics,
            (std::vector<std::string>{"actuator_command", "door_mode", "sensor_frame",
                                      "actuator_status", "user_command", "ultrasonic_ranges"}));
}

TEST(DoorHal, UnknownInProcessBusIsAConfigureErrorNamingIt) {
  LockstepWorld w;
  auto hal = std::make_unique<DoorHal>(w.executor.MakeContext("hal", "front_left", {}, 1));
  runtime::Status s = w.executor.Add(std::move(hal), {{"can_interface", "inproc:nowhere"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("nowhere"), std::string::npos) << s.message();
}

// The hal drives the door from its database, so it takes only a consistent one: a warning that
// `can check` would print (here a comment on a signal that does not exist) is a configure error.
TEST(DoorHal, ADatabaseWithAWarningIsAConfigureErrorNamingFileAndLine) {
  std::ifstream door(ACTIVEDOOR_DEFAULT_DBC);
  std::stringstream text;
  text << door.rdbuf();
  text << "CM_ SG_ 256 NoSuchSignal \"a comment\";\n";
  const std::string path = ::testing::TempDir() + "door_with_dangling_comment.dbc";
  std::ofstream(path) << text.str();
  LockstepWorld w;
  can::InProcessBus bus;
  ScopedInProcessBus registration{"hal_strict_dbc", bus};
  auto hal = std::make_unique<DoorHal>(w.executor.MakeContext("hal", "front_left", {}, 1));
  runtime::Status s = w.executor.Add(
      std::move(hal), {{"can_interface", "inproc:hal_strict_dbc"}, {"dbc_path", path}});
  ASSERT_FALSE(s) << "the dangling CM_ was accepted";
  EXPECT_NE(s.message().find("dbc_path"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("door_with_dangling_comment.dbc:"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("NoSuchSignal"), std::string::npos) << s.message();
}

TEST(DoorHal, SensorFramesOnCanAppearOnSensorFrame) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.probe.frame);
  const msg::SensorFrame& f = *h.probe.frame;
  ASSERT_EQ(f.joint_angle().size(), 1u);
  EXPECT_NEAR(f.joint_angle()[0], 0.75, 1e-4);
  ASSERT_EQ(f.encoder_count().size(), 1u);
  EXPECT_EQ(f.encoder_count()[0], 1234);
  EXPECT_NEAR(f.motor_current()[0], 1.5, 1e-3);
  const auto bit = [](msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); };
  EXPECT_TRUE(f.valid_mask() & bit(msg::SENSOR_POTENTIOMETER));
  EXPECT_TRUE(f.valid_mask() & bit(msg::SENSOR_ENCODER));
  EXPECT_TRUE(f.valid_mask() & bit(msg::SENSOR_ACCELEROMETER));
  EXPECT_FALSE(f.valid_mask() & bit(msg::SENSOR_INCLINATION));  // no DoorSensor_Slow sent
}

TEST(DoorHal, CommandInAnAllowedModeReachesCanSaturated) {
  HalWorld h;
  h.controller.torque = 80.0;  // above torque_limit = 30 Nm
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.ecu.last_command);
  EXPECT_TRUE(h.ecu.last_command->enable);
  EXPECT_TRUE(h.ecu.last_command->brake_release);
  EXPECT_NEAR(h.ecu.last_command->torque, 30.0, 1e-9);
  ASSERT_TRUE(h.probe.status);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_SATURATED);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_ACTIVE);
}

TEST(DoorHal, RateLimitParameterShapesTheTorqueOnCan) {
  HalWorld h(runtime::ParameterMap{{"rate_limit", "1000"}});  // 1 Nm per 1 ms cycle
  h.controller.torque = 20.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(10ms);  // sensors VALID after 4 frames; the ramp starts then
  ASSERT_TRUE(h.ecu.last_command);
  EXPECT_GT(h.ecu.last_command->torque, 0.5);
  EXPECT_LT(h.ecu.last_command->torque, 10.0);
  h.Run(30ms);
  EXPECT_NEAR(h.ecu.last_command->torque, 20.0, 1e-9);
}

TEST(DoorHal, CommandInAModeThatDoesNotAllowItGivesZeroTorqueAndBrake) {
  HalWorld h;
  h.controller.torque = 10.0;
  h.controller.mode = msg::MODE_SAFE_STATE;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.ecu.last_command);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  ASSERT_TRUE(h.probe.status);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_MODE);
}

TEST(DoorHal, CommandThatStopsComingGivesZeroTorqueWithinTheTimeout) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  h.controller.sending = false;  // last command at t = 20 ms
  h.Run(9ms);
  EXPECT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);  // still within the 10 ms timeout
  h.Run(3ms);  // timeout + one control period + one for the frame to arrive
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_STALE_INPUT);
}

TEST(DoorHal, SensorFrameWithBadCrcFaultsOnHealthAndGivesSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  ASSERT_FALSE(h.probe.health.empty());
  EXPECT_FALSE(HasFault(h.probe.health.back(), "DoorSensor_Fast"));
  h.ecu.corrupt_sensor_crc = true;
  h.Run(5ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_E2E);
  EXPECT_EQ(h.probe.frame->valid_mask() & (1u << msg::SENSOR_POTENTIOMETER), 0u);
  ASSERT_FALSE(h.probe.health.empty());
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120): E2E state INVALID"))
      << (h.probe.health.back().faults().empty()
              ? "no fault"
              : h.probe.health.back().faults()[0].message().to_string());
}

TEST(DoorHal, DriveFeedbackThatStopsFaultsOnHealthAndGivesSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  h.ecu.send_feedback = false;
  h.Run(5ms);  // E2E timeout: 3 cycle times of Drive1_Feedback
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.frame->valid_mask() & (1u << msg::SENSOR_ENCODER), 0u);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "Drive1_Feedback (0x110): no fresh frame"));
}

TEST(DoorHal, DriveReportingAFaultFaultsOnHealthAndGivesSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.ecu.drive.fault = true;
  h.ecu.drive.fault_code = 2;
  h.Run(3ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_FAULT);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);
  EXPECT_EQ(h.probe.status->drive_fault_code(), 2u);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "fault code 2 (Overtemperature)"));
}

TEST(DoorHal, SensorNodeFlaggingTheAngleInvalidGivesSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.ecu.sensor.angle_valid = false;
  h.Run(3ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_EQ(h.probe.frame->valid_mask() & (1u << msg::SENSOR_POTENTIOMETER), 0u);
}

TEST(DoorHal, SensorNodeThatNeverSendsFaultsAfterTheStartupGrace) {
  HalWorld h;
  h.controller.torque = 10.0;
  h.ecu.send_sensor = false;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(50ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "DoorSensor_Fast"));
  h.Run(60ms);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120): no valid frame"));
}

TEST(DoorHal, SensorNodeSendingOnlyBadCrcsIsReportedWithTheRejectionClass) {
  HalWorld h;
  h.ecu.corrupt_sensor_crc = true;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(110ms);
  EXPECT_TRUE(HasFault(h.probe.health.back(),
                       "DoorSensor_Fast (0x120): no valid frame within 100 ms of activation (E2E "
                       "state NODATA, frames rejected: ERROR)"))
      << h.probe.health.back().faults()[0].message().to_string();
  h.ecu.corrupt_sensor_crc = false;  // the same frames with their right CRC are accepted
  h.Run(10ms);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "DoorSensor_Fast"));
  EXPECT_TRUE(h.probe.frame->valid_mask() & (1u << msg::SENSOR_POTENTIOMETER));
}

// Writes raw `value` into signal `name` of a frame of `m` (layout from the database).
void SetRaw(const can::Message& m, const char* name, std::uint64_t value, can::Frame& f) {
  const can::Signal* signal = m.FindSignal(name);
  ASSERT_NE(signal, nullptr) << name;
  can::InsertRaw(*signal, value, {f.data.data(), f.size});
}

std::string Faults(const msg::ComponentHealth& h) {
  std::string all;
  for (const auto& f : h.faults()) all += f.message().to_string() + "\n";
  return all;
}

constexpr std::uint32_t Bit(msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); }
constexpr std::uint32_t kFastSignals =
    Bit(msg::SENSOR_POTENTIOMETER) | Bit(msg::SENSOR_ACCELEROMETER) | Bit(msg::SENSOR_TOUCH);

TEST(DoorHal, ClassicFrameWithTheSensorIdIsRejected) {
  HalWorld h;
  // Right id, right CRC and counter, but classic CAN (so at most 8 bytes): the database
  // declares DoorSensor_Fast as CAN FD, so this is not that message.
  h.ecu.alter_sensor = [](const can::Message&, can::Frame& f) {
    f.fd = false;
    f.bitrate_switch = false;
    f.size = std::min<std::uint8_t>(f.size, can::kMaxClassicSize);
  };
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(120ms);
  ASSERT_TRUE(h.probe.frame);
  EXPECT_EQ(h.probe.frame->valid_mask() & kFastSignals, 0u);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120)"));
  EXPECT_TRUE(HasFault(h.probe.health.back(), "wrong frame format"))
      << Faults(h.probe.health.back());
}

TEST(DoorHal, FrameOfTheWrongLengthNeverMakesTheSensorValid) {
  HalWorld h;
  // One FD length step longer, CRC computed over all of it: the E2E check alone would pass it.
  h.ecu.alter_sensor = [](const can::Message& m, can::Frame& f) {
    f.size = *can::PaddedFdSize(static_cast<std::uint8_t>(m.size + 1));
  };
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(120ms);
  ASSERT_TRUE(h.probe.frame);
  EXPECT_EQ(h.probe.frame->valid_mask() & kFastSignals, 0u);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120)"));
  EXPECT_TRUE(HasFault(h.probe.health.back(), "wrong length")) << Faults(h.probe.health.back());
  // The right frames again: VALID after the E2E window holds no error (window_size frames).
  h.ecu.alter_sensor = nullptr;
  h.Run(10ms);
  EXPECT_EQ(h.probe.frame->valid_mask() & kFastSignals, kFastSignals);
}

TEST(DoorHal, UndecodableSensorFrameInvalidatesEverySignalItCarries) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_EQ(h.probe.frame->valid_mask() & kFastSignals, kFastSignals);
  // Raw 65535 is outside HingeAngle's [-0.5|2.5] rad (raw 0..30000): the frame cannot decode.
  h.ecu.alter_sensor = [](const can::Message& m, can::Frame& f) {
    SetRaw(m, "DoorSensorFast_HingeAngle", 0xFFFF, f);
  };
  h.Run(3ms);
  EXPECT_EQ(h.probe.frame->valid_mask() & kFastSignals, 0u)
      << "accelerometer and touch of a failed frame must not stay valid";
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120): undecodable"))
      << Faults(h.probe.health.back());
  h.ecu.alter_sensor = nullptr;
  h.Run(2ms);
  EXPECT_EQ(h.probe.frame->valid_mask() & kFastSignals, kFastSignals);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "DoorSensor_Fast")) << Faults(h.probe.health.back());
}

TEST(DoorHal, UndecodableDriveFeedbackIsReportedWithItsCauseNotAsFaultCodeZero) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  // FaultCode 200 is none of the values VAL_ defines (0..10).
  h.ecu.alter_feedback = [](const can::Message& m, can::Frame& f) {
    SetRaw(m, "Drive1Fb_FaultCode", 200, f);
  };
  h.Run(3ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_FAULT);
  EXPECT_EQ(h.probe.frame->valid_mask() & Bit(msg::SENSOR_ENCODER), 0u);
  const std::string faults = Faults(h.probe.health.back());
  EXPECT_EQ(faults.find("fault code 0"), std::string::npos) << faults;
  EXPECT_NE(faults.find("Drive1_Feedback (0x110): feedback undecodable"), std::string::npos)
      << faults;
  EXPECT_NE(faults.find("raw 200"), std::string::npos) << faults;
}

// A health message holds 127 characters: a database deep in a file system must not push the
// cause of a fault out of it (the DBC's location in a fault message is its file name).
TEST(DoorHal, TheCauseOfAFaultFitsTheHealthMessageWhereverTheDatabaseLies) {
  const std::string dir = ::testing::TempDir() + std::string(150, 'd') + "/";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "door.dbc";
  std::filesystem::copy_file(ACTIVEDOOR_DEFAULT_DBC, path,
                             std::filesystem::copy_options::overwrite_existing);
  HalWorld h({{"dbc_path", path}});
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.ecu.alter_feedback = [](const can::Message& m, can::Frame& f) {
    SetRaw(m, "Drive1Fb_FaultCode", 200, f);
  };
  h.Run(3ms);
  const std::string faults = Faults(h.probe.health.back());
  EXPECT_NE(faults.find("raw 200"), std::string::npos) << faults;
  EXPECT_EQ(faults.find(dir), std::string::npos) << faults;
}

TEST(DoorHal, RejectedFramesAreLoggedOncePerCauseAndThenOncePerSecondWithACount) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  // Every frame undecodable, each with another raw value (so another error text).
  std::uint64_t raw = 30001;
  h.ecu.alter_sensor = [&raw](const can::Message& m, can::Frame& f) {
    SetRaw(m, "DoorSensorFast_HingeAngle", raw, f);
    raw = raw < 0xFFFF ? raw + 1 : 30001;
  };
  ::testing::internal::CaptureStderr();
  h.Run(3000ms);
  const std::string log = ::testing::internal::GetCapturedStderr();
  int lines = 0, counted = 0;
  for (std::size_t at = 0; (at = log.find("DoorSensor_Fast", at)) != std::string::npos; ++at) {
    ++lines;
    at = log.find('\n', at);
    if (at == std::string::npos) break;
  }
  for (std::size_t at = 0; (at = log.find("frames rejected", at)) != std::string::npos; ++at) {
    ++counted;
  }
  // 3000 bad frames: the fault once, the first rejection once, then one line per second
  // (3 in 3 s), not one per frame.
  EXPECT_LE(lines, 6) << log.substr(0, 2000);
  EXPECT_GE(counted, 2) << log.substr(0, 2000);
}

// --- the CAN controller: error-passive, bus-off, restart (simulated on the in-process bus).

// HalWorld's FakeEcu connects to the bus first, the hal (on configure) second.
constexpr std::size_t kHalEndpoint = 1;

TEST(DoorHal, ErrorPassiveControllerKeepsTheDoorWorkingAndIsLoggedOnce) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ::testing::internal::CaptureStderr();
  ASSERT_TRUE(h.bus.SetControllerState(kHalEndpoint, can::ControllerState::kErrorPassive));
  const int before = h.ecu.commands_received;
  h.Run(20ms);
  ASSERT_TRUE(h.bus.SetControllerState(kHalEndpoint, can::ControllerState::kErrorActive));
  h.Run(5ms);
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_GE(h.ecu.commands_received - before, 24) << "one command per 1 ms cycle goes on";
  EXPECT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "CAN controller")) << Faults(h.probe.health.back());
  EXPECT_EQ(log.find("error-passive"), log.rfind("error-passive")) << log;
  EXPECT_NE(log.find("error-passive"), std::string::npos) << log;
  EXPECT_NE(log.find("error-active again"), std::string::npos) << log;
}

TEST(DoorHal, BusOffStopsSendingAndTheControllerIsRestartedAfterTheBackoff) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  ASSERT_TRUE(h.bus.SetControllerState(kHalEndpoint, can::ControllerState::kBusOff));
  h.Run(3ms);
  const int at_bus_off = h.ecu.commands_received;
  EXPECT_TRUE(HasFault(h.probe.health.back(), "bus-off")) << Faults(h.probe.health.back());
  // BusOffPolicyConfig: the first restart 50 ms after the bus-off, not earlier.
  h.Run(45ms);
  EXPECT_EQ(h.ecu.commands_received, at_bus_off) << "nothing is sent while bus-off";
  EXPECT_EQ(h.bus.restarts(kHalEndpoint), 0);
  h.Run(5ms);
  EXPECT_EQ(h.bus.restarts(kHalEndpoint), 1);
  EXPECT_EQ(h.bus.controller_state(kHalEndpoint), can::ControllerState::kErrorActive);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "bus-off")) << Faults(h.probe.health.back());
  EXPECT_GT(h.ecu.commands_received, at_bus_off) << "sending resumes";
  // The receivers re-validate (a full E2E window of good frames, 8 ms) before torque passes.
  h.Run(20ms);
  EXPECT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
}

TEST(DoorHal, RepeatedBusOffGivesUpAfterFiveRestartsAndReportsTheBusLost) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.bus.SetControllerState(kHalEndpoint, can::ControllerState::kBusOff));
  const int at_bus_off = h.ecu.commands_received;
  // Backoffs 50, 100, 200, 400, 800 ms: the fifth restart comes 1550 ms after the first
  // bus-off; each restart meets another bus-off at once, and the sixth bus-off gives up.
  for (int ms = 0; ms < 2500; ++ms) {
    h.Run(1ms);
    if (h.bus.controller_state(kHalEndpoint) == can::ControllerState::kErrorActive) {
      ASSERT_TRUE(h.bus.SetControllerState(kHalEndpoint, can::ControllerState::kBusOff));
    }
  }
  EXPECT_EQ(h.bus.restarts(kHalEndpoint), 5);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "bus lost, 5 restarts after bus-off failed"))
      << Faults(h.probe.health.back());
  // Each restart met another bus-off before the hal's next cycle: the drive heard nothing
  // more, so its own 5 ms command timeout holds it in safe torque off.
  EXPECT_EQ(h.ecu.commands_received, at_bus_off);
  h.Run(500ms);
  EXPECT_EQ(h.bus.restarts(kHalEndpoint), 5) << "no restart after giving up";
  EXPECT_TRUE(HasFault(h.probe.health.back(), "bus lost"));
}

TEST(DoorHal, DeactivateSendsZeroTorqueWithBrake) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.ecu.last_command->enable);
  ASSERT_TRUE(h.hal.Deactivate());
  h.ecu.Step(h.w.loop.clock().Now());
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
}

TEST(DoorHal, SensorTimeoutBelowTheFrameCycleIsAConfigureErrorNamingIt) {
  LockstepWorld w;
  can::InProcessBus bus;
  ScopedInProcessBus registration{"hal_timeout_test", bus};
  auto hal = std::make_unique<DoorHal>(w.executor.MakeContext("hal", "front_left", {}, 1));
  runtime::Status s = w.executor.Add(
      std::move(hal), {{"can_interface", "inproc:hal_timeout_test"}, {"sensor_timeout", "0.5"}});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("sensor_timeout: 0.5 ms is below the 1 ms cycle time of "
                             "DoorSensor_Fast"),
            std::string::npos)
      << s.message();
}

// The cycle count is measured with the simulated ECUs (tests/unit/sim_ecus/sensor_fault_test).
TEST(DoorHal, SilentSensorNodeFaultNamesTheSensorTimeout) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.ecu.send_sensor = false;
  h.Run(5ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorSensor_Fast (0x120): no fresh frame for 1.5 ms"))
      << h.probe.health.back().faults()[0].message().to_string();
}

// --- command source filtering: only the controller the active law selects reaches the drive.

// Motion control (5 Nm) and impedance control (12 Nm) both publish; the state machine's law
// decides which torque is on CAN.
struct TwoControllers {
  HalWorld h;
  FakeController& impedance;  // publishes no door mode; h.controller is motion control + mode
  TwoControllers() : impedance(h.w.Add<FakeController>("impedance")) {
    h.controller.torque = 5.0;
    impedance.publishes_mode = false;
    impedance.source = msg::COMMAND_SOURCE_IMPEDANCE_CONTROL;
    impedance.torque = 12.0;
  }
};

TEST(DoorHal, LawMotionControlLetsOnlyMotionControlsCommandThrough) {
  TwoControllers t;
  ASSERT_TRUE(t.h.w.executor.ActivateAll());
  t.h.Run(20ms);
  ASSERT_TRUE(t.h.ecu.last_command);
  EXPECT_NEAR(t.h.ecu.last_command->torque, 5.0, 1e-9);
  EXPECT_EQ(t.h.probe.status->gate_decision(), msg::GATE_PASSED);
}

TEST(DoorHal, LawSwitchToImpedanceControlSwitchesTheTorqueOnCanAtOnce) {
  TwoControllers t;
  ASSERT_TRUE(t.h.w.executor.ActivateAll());
  t.h.Run(20ms);
  ASSERT_NEAR(t.h.ecu.last_command->torque, 5.0, 1e-9);
  t.h.controller.mode = msg::MODE_HAND_MODE;
  t.h.controller.law = msg::LAW_IMPEDANCE_CONTROL;
  t.h.Run(3ms);  // door_mode sample, hal cycle, frame
  EXPECT_NEAR(t.h.ecu.last_command->torque, 12.0, 1e-9);
  EXPECT_TRUE(t.h.ecu.last_command->enable);
}

TEST(DoorHal, EmergencyBrakeLawSelectsMotionControlsBangBangTorque) {
  TwoControllers t;
  t.h.controller.mode = msg::MODE_EMERGENCY_STOP;
  t.h.controller.law = msg::LAW_EMERGENCY_BRAKE;
  t.h.controller.torque = -25.0;
  ASSERT_TRUE(t.h.w.executor.ActivateAll());
  t.h.Run(20ms);
  EXPECT_NEAR(t.h.ecu.last_command->torque, -25.0, 1e-9);  // EMERGENCY_STOP allowed by default
  EXPECT_TRUE(t.h.ecu.last_command->enable);
}

TEST(DoorHal, CommandOfTheSourceTheLawDoesNotSelectIsRejectedAsBlockedMode) {
  HalWorld h;
  h.controller.torque = 10.0;  // motion control's command ...
  h.controller.mode = msg::MODE_HAND_MODE;
  h.controller.law = msg::LAW_IMPEDANCE_CONTROL;  // ... while impedance control is selected
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_TRUE(h.ecu.last_command);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->enable);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_MODE);
  const std::uint32_t rejections = h.probe.status->gate_rejections();
  h.Run(10ms);
  EXPECT_GE(h.probe.status->gate_rejections(), rejections + 9) << "one rejection per cycle";
}

TEST(DoorHal, LawNoneBlocksEveryCommand) {
  HalWorld h;
  h.controller.torque = 10.0;
  h.controller.law = msg::LAW_NONE;  // in a mode that is allowed: the law alone blocks
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_MODE);
}

TEST(DoorHal, ReadyIsAllowedByDefaultSoTheNotchCanHoldTheDoor) {
  HalWorld h;
  h.controller.mode = msg::MODE_READY;
  h.controller.law = msg::LAW_IMPEDANCE_CONTROL;
  h.controller.source = msg::COMMAND_SOURCE_IMPEDANCE_CONTROL;
  h.controller.torque = -3.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  EXPECT_NEAR(h.ecu.last_command->torque, -3.0, 1e-9);
  EXPECT_TRUE(h.ecu.last_command->enable);
}

TEST(DoorHal, BrakeRequestOfTheSelectedSourceEngagesTheBrake) {
  HalWorld h;
  h.controller.mode = msg::MODE_EMERGENCY_STOP;
  h.controller.law = msg::LAW_EMERGENCY_BRAKE;
  h.controller.actuator_mode = msg::ACTUATOR_MODE_BRAKE;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_PASSED);  // asked for, not a rejection
}

// --- the command path: loss of the control ECU latches the safe state until a defined recovery.

bool HasFaultCode(const msg::ComponentHealth& h, std::uint32_t code) {
  for (const auto& f : h.faults()) {
    if (f.code() == code) return true;
  }
  return false;
}

// A stale command in AUTO_OPEN faults (8). The state machine answers with SAFE_STATE, where no
// law sends commands: the fault must clear there, or the state machine, watching the hal, would
// never reset (the door stayed in its safe state for good after a control ECU restart).
TEST(DoorHal, StaleCommandFaultClearsOnceTheStateMachineHoldsTheSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.controller.sending = false;
  h.Run(12ms);  // command_timeout 10 ms + one cycle + one for health
  ASSERT_TRUE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));
  h.controller.mode = msg::MODE_SAFE_STATE;
  h.controller.law = msg::LAW_NONE;
  h.Run(3ms);  // door_mode sample, hal cycle, health
  EXPECT_FALSE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);

  // The state machine's reset: READY selects impedance control, whose commands pass at once.
  h.controller.mode = msg::MODE_READY;
  h.controller.law = msg::LAW_IMPEDANCE_CONTROL;
  h.controller.source = msg::COMMAND_SOURCE_IMPEDANCE_CONTROL;
  h.controller.torque = -3.0;
  h.controller.sending = true;
  h.Run(3ms);
  EXPECT_NEAR(h.ecu.last_command->torque, -3.0, 1e-9);
  EXPECT_TRUE(h.ecu.last_command->enable);
  EXPECT_TRUE(h.probe.health.back().faults().empty());
}

// The stale-command fault latches: commands that come back in the same mode (the state machine
// did not pass SAFE_STATE) reach the drive only after command_recovery_time (20 ms) of fresh
// commands, one per 1 ms cycle; until then zero torque and brake.
TEST(DoorHal, CommandsThatComeBackPassOnlyAfterTheRecoveryTime) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.controller.sending = false;
  h.Run(15ms);
  ASSERT_EQ(h.ecu.last_command->torque, 0.0);
  h.controller.sending = true;
  h.Run(15ms);  // fresh again for 15 ms < 20 ms
  EXPECT_EQ(h.ecu.last_command->torque, 0.0) << "still latched";
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);
  EXPECT_TRUE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));
  h.Run(8ms);  // 20 ms of fresh commands + one cycle + one for the frame
  EXPECT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_ACTIVE);
  EXPECT_FALSE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));
}

// The control ECU dies in AUTO_OPEN: commands and door_mode stop. The hal must not go on
// believing AUTO_OPEN: after door_mode_timeout (300 ms; the state machine repeats its mode every
// 100 ms) it reports the lost command source, naming the last mode, and treats the door as in
// SAFE_STATE; actuator_status says FAULT from the stale command on (10 ms).
TEST(DoorHal, ControlEcuThatDiesIsACommandSourceLostFaultAndTheSafeState) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  h.controller.sending = false;
  h.controller.publishes_mode = false;
  h.Run(12ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_STALE_INPUT);
  h.Run(285ms);  // 297 ms since the last door_mode
  EXPECT_FALSE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandSourceLost));
  h.Run(5ms);
  EXPECT_TRUE(HasFault(h.probe.health.back(),
                       "command source lost: no door_mode for 300 ms (last AUTO_OPEN), "
                       "actuator_command stale: SAFE_STATE, no torque, brake"))
      << h.probe.health.back().faults().back().message().to_string();
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);
  EXPECT_EQ(h.probe.status->gate_decision(), msg::GATE_BLOCKED_STALE_INPUT);
  EXPECT_FALSE(h.ecu.last_command->enable);
}

// A door_mode writer that leaves (the process ends, or DDS declares it lost) is a lost source at
// once, without waiting for door_mode_timeout.
TEST(DoorHal, DoorModeWriterThatLeavesIsACommandSourceLostAtOnce) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.controller.Shutdown();  // its writers leave
  h.Run(3ms);
  EXPECT_TRUE(HasFault(h.probe.health.back(),
                       "command source lost: the door_mode writer is gone (last AUTO_OPEN)"));
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);
}

// The restart of the control ECU, the defined way back: the new state machine starts in
// SAFE_STATE (a fresh door mode without a law) and clears the hal's latch; then it resets to
// READY and impedance control's commands pass. The old state machine's last AUTO_OPEN never
// comes back to life on its own.
TEST(DoorHal, RestartedControlEcuBringsTheDoorBackThroughSafeStateAndReady) {
  HalWorld h;
  h.controller.torque = 10.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.controller.sending = false;
  h.controller.publishes_mode = false;
  h.Run(400ms);
  ASSERT_TRUE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandSourceLost));
  ASSERT_TRUE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));

  h.controller.publishes_mode = true;  // restarted: SAFE_STATE, no law, no commands yet
  h.controller.mode = msg::MODE_SAFE_STATE;
  h.controller.law = msg::LAW_NONE;
  h.Run(3ms);
  EXPECT_TRUE(h.probe.health.back().faults().empty())
      << h.probe.health.back().faults()[0].message().to_string();
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_STANDBY);

  h.controller.mode = msg::MODE_READY;  // its reset, after its own recovery time
  h.controller.law = msg::LAW_IMPEDANCE_CONTROL;
  h.controller.source = msg::COMMAND_SOURCE_IMPEDANCE_CONTROL;
  h.controller.torque = -3.0;
  h.controller.sending = true;
  h.Run(3ms);
  EXPECT_NEAR(h.ecu.last_command->torque, -3.0, 1e-9);
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_ACTIVE);
}

// A door mode back from a stall that still says AUTO_OPEN does not unlatch by itself.
TEST(DoorHal, DoorModeBackFromAStallNeedsFreshCommandsForTheRecoveryTime) {
  HalWorld h;
  h.controller.torque = 10.0;
  h.controller.lock_request = msg::LOCK_REQUEST_CINCH;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  h.controller.sending = false;
  h.controller.publishes_mode = false;
  h.Run(400ms);
  h.controller.publishes_mode = true;  // AUTO_OPEN again, commands still missing
  h.Run(50ms);
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "command source lost: door_mode back"));
  EXPECT_EQ(h.ecu.lock_requests.back(), devices::LockRequestCode::kNone)
      << "a latched command path neither cinches nor releases";
  h.controller.sending = true;
  h.Run(23ms);  // command_recovery_time 20 ms + a cycle + the frame
  EXPECT_NEAR(h.ecu.last_command->torque, 10.0, 1e-9);
  EXPECT_TRUE(h.probe.health.back().faults().empty());
}

// --- a control ECU that dies and restarts, with the real state machine in lock-step.

// The estimator's stand-in: the hal's sensor_frame as a valid estimate of a door at rest.
class FakeEstimator final : public runtime::Component {
 public:
  explicit FakeEstimator(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  void OnFrame(const msg::SensorFrame& f) {
    msg::DoorEstimate e;
    e.valid((f.valid_mask() & (1u << msg::SENSOR_POTENTIOMETER)) != 0 && !f.joint_angle().empty());
    e.position({f.joint_angle().empty() ? 0.0 : f.joint_angle()[0]});
    e.velocity({0.0});
    (void)estimate_.Publish(e);
  }
  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
                                           [this](const msg::SensorFrame& f) { OnFrame(f); }};
  runtime::Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
};

// Impedance control's stand-in: a holding torque on every estimate while its law is selected,
// nothing otherwise (like the real one).
class FakeImpedance final : public runtime::Component {
 public:
  explicit FakeImpedance(runtime::ComponentContext c) : Component(std::move(c)) {}
  static constexpr double kTorque = -3.0;

 private:
  void OnEstimate(const msg::DoorEstimate&) {
    const msg::DoorMode* m = mode_.latest();
    if (m == nullptr || m->active_law() != msg::LAW_IMPEDANCE_CONTROL) return;
    msg::ActuatorCommand c;
    c.mode(msg::ACTUATOR_MODE_TORQUE);
    c.source(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL);
    c.torque({kTorque});
    (void)command_.Publish(c);
  }
  runtime::Input<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Input<msg::DoorEstimate> estimates_{
      *this, "door_estimate", "control", [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
  runtime::Output<msg::ActuatorCommand> command_{*this, "actuator_command", "control"};
};

struct ControlEcuWorld {
  HalWorld h;
  struct Ecu {
    state_machine::DoorStateMachineComponent* machine = nullptr;
    std::vector<std::string> owners;  // transport owners "<ecu>/<component>", for Silence
  };
  ControlEcuWorld() {
    h.controller.sending = false;  // the real control ECU below stands in for it
    h.controller.publishes_mode = false;
  }
  // Starts one instance of the control ECU; `generation` keeps the names apart.
  Ecu Start(int generation) {
    const std::string suffix = generation == 0 ? "" : "_" + std::to_string(generation);
    Ecu ecu;
    h.w.Add<FakeEstimator>("estimator" + suffix);
    ecu.machine = &h.w.Add<state_machine::DoorStateMachineComponent>("state_machine" + suffix);
    h.w.Add<FakeImpedance>("impedance_control" + suffix);
    for (const char* name : {"estimator", "state_machine", "impedance_control"}) {
      ecu.owners.push_back("test_ecu/" + std::string(name) + suffix);
    }
    return ecu;
  }
  // A killed process: its writers fall silent; nobody hears it leave.
  void Kill(const Ecu& ecu) {
    for (const auto& owner : ecu.owners) h.w.transport.Silence(owner);
  }
};

// Kill and restart of the control ECU, in lock-step so the timing is the model's, not the host's.
// Bounds: the state machine's start-up reset needs reset_time (0.1 s) of clean inputs; the hal
// clears its latch on the first SAFE_STATE door_mode of the new state machine (1 ms after its
// first estimate) and the holding torque reaches CAN 2 cycles after READY. 0.15 s leaves margin.
TEST(DoorHal, KilledAndRestartedControlEcuBringsTheDoorBackToReady) {
  ControlEcuWorld world;
  HalWorld& h = world.h;
  const auto first = world.Start(0);
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(300ms);
  ASSERT_NEAR(h.ecu.last_command->torque, FakeImpedance::kTorque, 1e-9) << "READY holds the door";

  world.Kill(first);
  h.Run(350ms);  // past door_mode_timeout (300 ms)
  EXPECT_EQ(h.ecu.last_command->torque, 0.0);
  EXPECT_FALSE(h.ecu.last_command->brake_release);
  EXPECT_TRUE(HasFault(h.probe.health.back(),
                       "command source lost: no door_mode for 300 ms "
                       "(last READY), actuator_command stale"));
  EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_FAULT);

  for (int restart = 1; restart <= 3; ++restart) {  // every restart, not one in three
    const auto next = world.Start(restart);
    ASSERT_TRUE(h.w.executor.ActivateAll());
    h.Run(150ms);
    EXPECT_NEAR(h.ecu.last_command->torque, FakeImpedance::kTorque, 1e-9) << "restart " << restart;
    EXPECT_EQ(h.probe.status->state(), msg::ACTUATOR_STATE_ACTIVE) << "restart " << restart;
    EXPECT_FALSE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandStale));
    EXPECT_FALSE(HasFaultCode(h.probe.health.back(), DoorHal::kFaultCommandSourceLost));
    world.Kill(next);
    h.Run(350ms);
    EXPECT_EQ(h.ecu.last_command->torque, 0.0) << "restart " << restart;
  }
}

// --- the door lock: DoorLock_Status -> latch_state, lock_request -> DoorLock_Command.

TEST(DoorHal, LockStatusAppearsAsLatchStateWithItsValidBit) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);  // E2E VALID after the 4th 20 ms frame
  ASSERT_TRUE(h.probe.frame);
  EXPECT_EQ(h.probe.frame->latch_state(), msg::LATCH_MAIN_LATCH);
  EXPECT_TRUE(h.probe.frame->valid_mask() & Bit(msg::SENSOR_LATCH));
  EXPECT_TRUE(h.probe.frame->valid_mask() & Bit(msg::SENSOR_HANDLE));
  EXPECT_FALSE(h.probe.frame->handle_pulled());
  EXPECT_FALSE(HasFault(h.probe.health.back(), "DoorLock_Status"));
}

TEST(DoorHal, EveryLatchPositionMapsToItsLatchState) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  const std::pair<devices::LatchPosition, msg::LatchState> cases[] = {
      {devices::LatchPosition::kOpen, msg::LATCH_OPEN},
      {devices::LatchPosition::kPreLatch, msg::LATCH_PRE_LATCH},
      {devices::LatchPosition::kCinching, msg::LATCH_PRE_LATCH},
      {devices::LatchPosition::kReleasing, msg::LATCH_RELEASING},
      {devices::LatchPosition::kFault, msg::LATCH_FAULT},
      {devices::LatchPosition::kMainLatch, msg::LATCH_MAIN_LATCH},
  };
  for (const auto& [position, state] : cases) {
    h.ecu.lock.latch = position;
    h.Run(21ms);
    EXPECT_EQ(h.probe.frame->latch_state(), state) << devices::ToString(position);
  }
}

TEST(DoorHal, PulledHandleIsReported) {
  HalWorld h;
  h.ecu.lock.outer_handle = true;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  EXPECT_TRUE(h.probe.frame->handle_pulled());
}

TEST(DoorHal, LockStatusThatStopsGivesUnknownLatchAndAFault) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  ASSERT_EQ(h.probe.frame->latch_state(), msg::LATCH_MAIN_LATCH);
  h.ecu.send_lock = false;
  h.Run(70ms);  // 3 cycle times of 20 ms
  EXPECT_EQ(h.probe.frame->latch_state(), msg::LATCH_UNKNOWN);
  EXPECT_EQ(h.probe.frame->valid_mask() & Bit(msg::SENSOR_LATCH), 0u);
  EXPECT_TRUE(HasFault(h.probe.health.back(), "DoorLock_Status (0x141): no fresh frame"));
}

TEST(DoorHal, SlowFrameTimeoutCyclesStretchTheLockTimeout) {
  HalWorld h(runtime::ParameterMap{{"slow_frame_timeout_cycles", "10"}});
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  h.ecu.send_lock = false;
  h.Run(150ms);  // 7.5 cycles of 20 ms: still fresh
  EXPECT_EQ(h.probe.frame->latch_state(), msg::LATCH_MAIN_LATCH);
  h.Run(70ms);
  EXPECT_EQ(h.probe.frame->latch_state(), msg::LATCH_UNKNOWN);
  EXPECT_TRUE(
      HasFault(h.probe.health.back(), "DoorLock_Status (0x141): no fresh frame for 200 ms"));
}

TEST(DoorHal, MissingDoorLockIsAFaultUnlessTheDoorHasNone) {
  HalWorld with_lock;
  with_lock.ecu.send_lock = false;
  ASSERT_TRUE(with_lock.w.executor.ActivateAll());
  with_lock.Run(400ms);  // start-up grace: 5 timeouts of 60 ms
  EXPECT_TRUE(HasFault(with_lock.probe.health.back(), "DoorLock_Status (0x141): no valid frame"));

  HalWorld without(runtime::ParameterMap{{"door_lock", "false"}});
  without.ecu.send_lock = false;
  ASSERT_TRUE(without.w.executor.ActivateAll());
  without.Run(400ms);
  EXPECT_FALSE(HasFault(without.probe.health.back(), "DoorLock_Status"));
  EXPECT_EQ(without.probe.frame->latch_state(), msg::LATCH_UNKNOWN);
}

TEST(DoorHal, LockRequestGoesOutEvery20MsAndSoonOnAChange) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  const std::size_t cyclic = h.ecu.lock_requests.size();
  EXPECT_GE(cyclic, 4u);
  EXPECT_LE(cyclic, 6u);
  EXPECT_EQ(h.ecu.lock_requests.back(), devices::LockRequestCode::kNone);
  h.controller.lock_request = msg::LOCK_REQUEST_RELEASE;
  h.Run(7ms);  // door_mode sample, hal cycle, at most 5 ms since the last frame, frame
  EXPECT_EQ(h.ecu.lock_requests.back(), devices::LockRequestCode::kRelease);
  h.controller.lock_request = msg::LOCK_REQUEST_CINCH;
  h.Run(7ms);
  EXPECT_EQ(h.ecu.lock_requests.back(), devices::LockRequestCode::kCinch);
}

TEST(DoorHal, LockRequestChangingEveryMsGoesOutAtMostEvery5Ms) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(100ms);
  const std::size_t before = h.ecu.lock_requests.size();
  for (int i = 0; i < 40; ++i) {
    h.controller.lock_request = i % 2 ? msg::LOCK_REQUEST_RELEASE : msg::LOCK_REQUEST_CINCH;
    h.Run(1ms);
  }
  EXPECT_LE(h.ecu.lock_requests.size() - before, 9u) << "40 ms / 5 ms + 1";
  EXPECT_GE(h.ecu.lock_requests.size() - before, 6u) << "changes still go out";
}

TEST(DoorHal, ActuatorForceSensorAppearsOnSensorFrame) {
  HalWorld h;
  h.ecu.drive.actuator_force = 250.0;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(20ms);
  ASSERT_EQ(h.probe.frame->actuator_force().size(), 1u);
  EXPECT_NEAR(h.probe.frame->actuator_force()[0], 250.0, 0.05);
  EXPECT_TRUE(h.probe.frame->valid_mask() & Bit(msg::SENSOR_ACTUATOR_FORCE));
}

// --- the remote control: RemoteControl_Buttons -> user_command on every edge.

struct ButtonWorld {
  HalWorld h;
  ButtonWorld() {
    h.ecu.send_buttons = true;
    h.ecu.buttons.source = devices::ButtonSource::kRemoteKey;
    EXPECT_TRUE(h.w.executor.ActivateAll());
    h.Run(100ms);  // E2E VALID
  }
  std::vector<msg::UserCommand>& commands() { return h.probe.user_commands; }
};

TEST(DoorHal, AutoOpenPressIsOneUserCommandFromTheRemoteKey) {
  ButtonWorld b;
  EXPECT_TRUE(b.commands().empty()) << "nothing pressed: no events";
  b.h.ecu.buttons.auto_open = true;
  b.h.Run(100ms);  // held: still one event
  ASSERT_EQ(b.commands().size(), 1u);
  EXPECT_EQ(b.commands()[0].request(), msg::REQUEST_AUTO_OPEN);
  EXPECT_TRUE(b.commands()[0].active());
  EXPECT_EQ(b.commands()[0].input(), msg::INPUT_REMOTE_KEY);
  EXPECT_TRUE(b.commands()[0].target_position().empty()) << "fully open";
  b.h.ecu.buttons.auto_open = false;
  b.h.Run(40ms);
  EXPECT_EQ(b.commands().size(), 1u) << "releasing AO is no event";
}

TEST(DoorHal, PushOpenIsActiveWhileHeldAndInactiveWhenReleased) {
  ButtonWorld b;
  b.h.ecu.buttons.push_open = true;
  b.h.ecu.buttons.source = devices::ButtonSource::kInteriorButton;
  b.h.Run(60ms);
  b.h.ecu.buttons.push_open = false;
  b.h.Run(40ms);
  ASSERT_EQ(b.commands().size(), 2u);
  EXPECT_EQ(b.commands()[0].request(), msg::REQUEST_PUSH_OPEN);
  EXPECT_TRUE(b.commands()[0].active());
  EXPECT_EQ(b.commands()[0].input(), msg::INPUT_INTERIOR_BUTTON);
  EXPECT_EQ(b.commands()[1].request(), msg::REQUEST_PUSH_OPEN);
  EXPECT_FALSE(b.commands()[1].active());
}

TEST(DoorHal, EmergencyButtonIsAnEmergencyStopRequestWithinAFewMs) {
  ButtonWorld b;
  b.h.ecu.buttons.emergency = true;
  b.h.Run(3ms);  // the remote sends a change at once; the hal publishes in its next cycle
  ASSERT_EQ(b.commands().size(), 1u);
  EXPECT_EQ(b.commands()[0].request(), msg::REQUEST_EMERGENCY_STOP);
}

TEST(DoorHal, ButtonsWithABadCrcAreNoRequestAndAFault) {
  ButtonWorld b;
  b.h.ecu.corrupt_buttons_crc = true;
  b.h.ecu.buttons.auto_close = true;
  b.h.Run(100ms);
  EXPECT_TRUE(b.commands().empty());
  EXPECT_TRUE(HasFault(b.h.probe.health.back(), "RemoteControl_Buttons (0x010)"));
}

TEST(DoorHal, RemoteThatFallsSilentWhilePushCloseIsHeldReleasesIt) {
  ButtonWorld b;
  b.h.ecu.buttons.push_close = true;
  b.h.Run(40ms);
  ASSERT_EQ(b.commands().size(), 1u);
  b.h.ecu.send_buttons = false;
  b.h.Run(80ms);  // 3 cycle times of 20 ms
  ASSERT_EQ(b.commands().size(), 2u);
  EXPECT_EQ(b.commands()[1].request(), msg::REQUEST_PUSH_CLOSE);
  EXPECT_FALSE(b.commands()[1].active());
  EXPECT_TRUE(HasFault(b.h.probe.health.back(), "RemoteControl_Buttons (0x010): no fresh frame"));
}

TEST(DoorHal, DoorWithoutARemoteControlHasNoButtonFault) {
  HalWorld h;
  ASSERT_TRUE(h.w.executor.ActivateAll());
  h.Run(400ms);
  EXPECT_FALSE(HasFault(h.probe.health.back(), "RemoteControl_Buttons"));
  EXPECT_TRUE(h.probe.user_commands.empty());
}

}  // namespace
}  // namespace activedoor::hal

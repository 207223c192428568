#include "activedoor/hal/door_hal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string_view>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/button_events.h"
#include "activedoor/hal/in_process_buses.h"

namespace activedoor::hal {
namespace {

constexpr int kMaxFramesPerCycle = 256;  // bounds one drain; the rest waits for the next cycle
// A sender must be VALID within this after activation, or within the time its E2E checker
// needs to get there (min_ok_init frames, one timeout each), whichever is longer.
constexpr std::int64_t kStartupGraceNs = 100'000'000;
constexpr std::int64_t kMinEventGapNs = 5'000'000;  // event-triggered frames, at most every 5 ms
constexpr double kRpmToRadPerS = 2.0 * std::numbers::pi / 60.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string FormatMs(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", ms);
  return text;
}

// A timeout below the message's cycle time would call every frame stale before the next.
runtime::Status CheckSensorTimeout(const can::Message& m, double timeout_ms) {
  if (m.cycle_time_ms && timeout_ms < static_cast<double>(*m.cycle_time_ms)) {
    return runtime::Error{"parameter sensor_timeout: " + FormatMs(timeout_ms) +
                          " ms is below the " + std::to_string(*m.cycle_time_ms) +
                          " ms cycle time of " + m.name +
                          ": every frame would be stale before the next one"};
  }
  return {};
}

std::string Describe(const can::Message& m) {
  return m.name + " (" + can::FormatId(m.id, m.extended) + ")";
}

msg::LatchState ToLatchState(devices::LatchPosition latch) {
  switch (latch) {
    case devices::LatchPosition::kOpen:
      return msg::LATCH_OPEN;
    case devices::LatchPosition::kPreLatch:
    case devices::LatchPosition::kCinching:  // held in the first stage while being pulled in
      return msg::LATCH_PRE_LATCH;
    case devices::LatchPosition::kMainLatch:
      return msg::LATCH_MAIN_LATCH;
    case devices::LatchPosition::kReleasing:
      return msg::LATCH_RELEASING;
    case devices::LatchPosition::kFault:
      return msg::LATCH_FAULT;
  }
  return msg::LATCH_FAULT;
}

devices::LockRequestCode ToLockRequest(msg::LockRequest request) {
  switch (request) {
    case msg::LOCK_REQUEST_RELEASE:
      return devices::LockRequestCode::kRelease;
    case msg::LOCK_REQUEST_CINCH:
      return devices::LockRequestCode::kCinch;
    case msg::LOCK_REQUEST_NONE:
      return devices::LockRequestCode::kNone;
  }
  return devices::LockRequestCode::kNone;
}

}  // namespace

DoorHal::DoorHal(runtime::ComponentContext context) : Component(std::move(context)) {
  // A killed control ECU: DDS reports its door_mode writer gone (lease or participant timeout);
  // another writer still alive (a restarted state machine) keeps the source.
  door_mode_.set_on_writer_lost(
      [this] { door_mode_writer_lost_ = door_mode_.alive_writers() == 0; });
}
DoorHal::~DoorHal() = default;

runtime::Status DoorHal::OnConfigure() {
  drives_.clear();
  fast_codec_.reset();
  slow_codec_.reset();
  fast_rx_.reset();
  slow_rx_.reset();
  gate_.reset();
  bus_.reset();
  bus_off_ = can::BusOffPolicy();
  error_passive_ = false;
  lock_status_codec_.reset();
  lock_command_codec_.reset();
  lock_rx_.reset();
  buttons_codec_.reset();
  buttons_rx_.reset();
  ultrasonic_codec_.reset();
  ultrasonic_rx_.reset();
  ultrasonic_geometry_.reset();

  auto modes = gate::ParseAllowedModes(allowed_modes_.value());
  if (!modes) return modes.status();

  auto db = can_bus_.LoadDatabase();
  if (!db) return db.status();
  database_ = std::make_unique<can::Database>(std::move(*db));

  auto fast = devices::SensorNodeFastCodec::Create(*database_);
  if (!fast) return fast.status();
  auto slow = devices::SensorNodeSlowCodec::Create(*database_);
  if (!slow) return slow.status();
  const auto sensor_timeout_ns = static_cast<std::int64_t>(sensor_timeout_ms_ * 1e6);
  auto fast_timeout = CheckSensorTimeout(fast->message(), sensor_timeout_ms_);
  if (!fast_timeout) return fast_timeout;
  auto fast_rx = devices::ProtectedReceiver::CreateWithTimeout(fast->message(), sensor_timeout_ns);
  if (!fast_rx) return fast_rx.status();
  auto slow_rx = devices::ProtectedReceiver::Create(slow->message(),
                                                    static_cast<int>(slow_timeout_cycles_.value()));
  if (!slow_rx) return slow_rx.status();
  fast_codec_.emplace(std::move(*fast));
  slow_codec_.emplace(std::move(*slow));
  fast_rx_.emplace(*fast_rx);
  slow_rx_.emplace(*slow_rx);

  const int joints = static_cast<int>(joints_.value());
  for (int j = 1; j <= joints; ++j) {
    auto encoder = devices::DriveCommandEncoder::Create(*database_, j);
    if (!encoder) return encoder.status();
    auto decoder = devices::DriveFeedbackDecoder::Create(*database_, j);
    if (!decoder) return decoder.status();
    if (auto t = CheckSensorTimeout(decoder->message(), sensor_timeout_ms_); !t) return t;
    auto receiver =
        devices::ProtectedReceiver::CreateWithTimeout(decoder->message(), sensor_timeout_ns);
    if (!receiver) return receiver.status();
    drives_.push_back(Drive{std::move(*encoder),
                            std::move(*decoder),
                            *receiver,
                            {},
                            Watch{.code = j == 1 ? kFaultDrive1Feedback : kFaultDrive2Feedback}});
  }

  if (auto p = ConfigurePeripherals(); !p) return p;
  if (auto u = ConfigureUltrasonic(); !u) return u;

  auto gate = gate::ActuatorGate::Create(
      {.gate = {.joints = joints,
                .torque_limit = torque_limit_,
                .rate_limit = rate_limit_,
                .command_timeout_ns = static_cast<std::int64_t>(command_timeout_ms_ * 1e6),
                .allowed_modes = *modes},
       .door_mode_timeout_ns = static_cast<std::int64_t>(door_mode_timeout_ms_ * 1e6),
       .recovery_ns = static_cast<std::int64_t>(command_recovery_time_ms_ * 1e6)});
  if (!gate) return gate.status();
  gate_.emplace(*gate);

  auto bus = can_bus_.OpenBus();
  if (!bus) return bus.status();
  bus_ = std::move(*bus);
  cycle_.set_period(std::chrono::microseconds(control_period_us_.value()));
  return {};
}

runtime::Status DoorHal::ConfigurePeripherals() {
  auto lock_status = devices::DoorLockStatusCodec::Create(*database_);
  if (!lock_status) return lock_status.status();
  auto lock_command = devices::DoorLockCommandCodec::Create(*database_);
  if (!lock_command) return lock_command.status();
  auto lock_rx = devices::ProtectedReceiver::Create(lock_status->message(),
                                                    static_cast<int>(slow_timeout_cycles_.value()));
  if (!lock_rx) return lock_rx.status();
  auto buttons = devices::RemoteButtonsCodec::Create(*database_);
  if (!buttons) return buttons.status();
  auto buttons_rx = devices::ProtectedReceiver::Create(
      buttons->message(), static_cast<int>(slow_timeout_cycles_.value()));
  if (!buttons_rx) return buttons_rx.status();
  lock_status_codec_.emplace(std::move(*lock_status));
  lock_command_codec_.emplace(std::move(*lock_command));
  lock_rx_.emplace(*lock_rx);
  buttons_codec_.emplace(std::move(*buttons));
  buttons_rx_.emplace(*buttons_rx);
  lock_watch_.required = door_lock_;
  return {};
}

runtime::Status DoorHal::ConfigureUltrasonic() {
  if (!ultrasonic_) return {};
  auto codec = devices::UltrasonicCodec::Create(*database_);
  if (!codec) return codec.status();
  auto rx = devices::ProtectedReceiver::Create(codec->message(),
                                               static_cast<int>(slow_timeout_cycles_.value()));
  if (!rx) return rx.status();
  auto mounts =
      devices::ParseNumbers(ultrasonic_mounts_.value(), 12, "parameter ultrasonic_mounts");
  if (!mounts) return mounts.status();
  auto axes = devices::ParseNumbers(ultrasonic_axes_.value(), 12, "parameter ultrasonic_axes");
  if (!axes) return axes.status();
  auto hinge = devices::ParseNumbers(hinge_axis_.value(), 6, "parameter hinge_axis");
  if (!hinge) return hinge.status();
  std::array<devices::UltrasonicMount, devices::kUltrasonicChannels> m{};
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      m[i].position[k] = (*mounts)[3 * i + k];
      m[i].axis[k] = (*axes)[3 * i + k];
    }
  }
  const devices::Vec3 lower{(*hinge)[0], (*hinge)[1], (*hinge)[2]};
  const devices::Vec3 upper{(*hinge)[3], (*hinge)[4], (*hinge)[5]};
  auto geometry = devices::UltrasonicArrayGeometry::Create(m, lower, upper,
                                                           {.half_angle = ultrasonic_half_angle_,
                                                            .min_radius = ultrasonic_min_radius_,
                                                            .max_radius = ultrasonic_max_radius_});
  if (!geometry) return runtime::Error{"hal parameters: " + geometry.message()};
  ultrasonic_codec_.emplace(std::move(*codec));
  ultrasonic_rx_.emplace(*rx);
  ultrasonic_geometry_.emplace(*geometry);
  return {};
}

runtime::Status DoorHal::OnActivate() {
  activated_ns_ = Now().count();
  gate_->Reset();  // nothing from before this activation may reach the drives
  door_mode_writer_lost_ = false;
  buttons_ = {};
  lock_request_sent_.reset();
  obstacles_sent_ns_ = 0;
  return {};
}

void DoorHal::OnCommand(const msg::ActuatorCommand& command) {
  const std::int64_t now = Now().count();
  gate_->Store(command, now);
  if (command.input_stamp_ns() > 0) {
    command_age_.Add(now - static_cast<std::int64_t>(command.input_stamp_ns()));
  }
}

runtime::Status DoorHal::OnDeactivate() {
  logger().Info("command age at the gate (sensor frame to command): " + command_age_.Summary());
  gate::GateOutput safe;  // zero torque, output stage off, brake engaged
  safe.reason = gate::GateReason::kBlockedStale;
  SendCommands(safe);
  gate_->RestartRamp();  // the next activation ramps up from zero
  return {};
}

void DoorHal::Cycle() {
  const std::int64_t now = Now().count();
  Drain(now);
  WatchBusOff(now);

  // Timeouts of silent senders, then the fault bookkeeping of every message.
  (void)fast_rx_->Poll(now);
  (void)slow_rx_->Poll(now);
  for (auto& d : drives_) (void)d.receiver.Poll(now);
  (void)lock_rx_->Poll(now);
  (void)buttons_rx_->Poll(now);
  WatchReceiver(*fast_rx_, fast_watch_, now);
  WatchReceiver(*slow_rx_, slow_watch_, now);
  WatchReceiver(*lock_rx_, lock_watch_, now);
  WatchReceiver(*buttons_rx_, buttons_watch_, now);
  if (!buttons_rx_->valid(now)) ReleaseHeldButtons();
  WatchUltrasonic(now);
  for (auto& d : drives_) WatchReceiver(d.receiver, d.watch, now);

  PublishSensorFrame(now);
  for (const std::string& line : reject_log_.Flush(now)) logger().Warn(line);

  bool sensors_valid = fast_rx_->valid(now) && fast_.angle_valid;
  bool drive_fault = false;
  std::uint32_t fault_code = 0;
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const auto& d = drives_[i];
    const bool valid = d.receiver.valid(now);
    sensors_valid = sensors_valid && valid;
    const bool undecodable = valid && !d.watch.decoded;
    const bool faulted = valid && (d.feedback.fault || d.feedback.fault_code != 0);
    const std::uint32_t code = i == 0 ? kFaultDrive1 : kFaultDrive2;
    if (undecodable) {
      drive_fault = true;  // nothing the drive says can be read: treat it as faulted
      ReportFault(code, Describe(d.decoder.message()) + ": feedback " + d.watch.reject_cause +
                            " (" + d.watch.reject_detail + "): drive treated as faulted");
    } else if (faulted) {
      drive_fault = true;
      if (fault_code == 0) fault_code = d.feedback.fault_code;
      const auto* label =
          d.decoder.message().FindSignal("Drive" + std::to_string(i + 1) + "Fb_FaultCode");
      const auto* value = label ? label->FindLabel(d.feedback.fault_code) : nullptr;
      ReportFault(code, Describe(d.decoder.message()) + ": drive reports fault code " +
                            std::to_string(d.feedback.fault_code) +
                            (value ? " (" + value->label + ")" : std::string()));
    } else if (valid) {
      ClearFault(code);
    }
  }

  const gate::ActuatorGate::Output gated =
      gate_->Step({.now_ns = now,
                   .door_mode = door_mode_.latest(),
                   .door_mode_received_ns = door_mode_.received_at().count(),
                   .door_mode_writer_lost = door_mode_writer_lost_,
                   .sensors_valid = sensors_valid,
                   .drive_fault = drive_fault});
  if (gated.command_stale)
    ReportFault(kFaultCommandStale, *gated.command_stale);
  else
    ClearFault(kFaultCommandStale);
  if (gated.source_lost)
    ReportFault(kFaultCommandSourceLost, *gated.source_lost);
  else
    ClearFault(kFaultCommandSourceLost);
  const gate::GateOutput& out = gated.drives;
  SendCommands(out);
  SendLockCommand(now);

  const std::size_t n = drives_.size();
  auto& st = status_sample_;
  st.state(gated.state);
  st.gate_decision(gate::ToDecision(out.reason));
  st.applied_torque(std::vector<double>(out.torque.begin(), out.torque.begin() + n));
  std::vector<double> current(n), speed(n), temperature(n);
  for (std::size_t i = 0; i < n; ++i) {
    current[i] = drives_[i].feedback.motor_current;
    speed[i] = drives_[i].feedback.motor_speed * kRpmToRadPerS;
    temperature[i] = drives_[i].feedback.temperature;
  }
  st.measured_current(current);
  st.motor_speed(speed);
  st.temperature(temperature);
  st.gate_rejections(gate_->rejections());
  st.drive_fault_code(fault_code);
  (void)status_.Publish(st);
}

void DoorHal::Drain(std::int64_t now_ns) {
  for (int i = 0; i < kMaxFramesPerCycle; ++i) {
    auto received = bus_->Receive();
    if (!received) {
      ReportFault(kFaultBus, "CAN receive on " + can_bus_.interface() + ": " + received.message());
      return;
    }
    if (!*received) return;
    if ((*received)->is_error()) {
      OnControllerEvent(*(*received)->error, now_ns);
      continue;
    }
    OnFrame((*received)->frame, now_ns);
  }
}

void DoorHal::OnControllerEvent(const can::ErrorEvent& event, std::int64_t now_ns) {
  const std::string on = "CAN controller on " + can_bus_.interface();
  if (event.bus_off()) {
    bus_off_.OnBusOff(now_ns);
    return;  // WatchBusOff reports it, once per attempt
  }
  if (event.restarted()) {
    bus_off_.OnRestarted(now_ns);
    error_passive_ = false;
    logger().Info(on + " restarted after bus-off (attempt " + std::to_string(bus_off_.attempts()) +
                  ")");
    ClearFault(kFaultBus);
    return;
  }
  if (event.error_passive()) {
    if (error_passive_) return;
    error_passive_ = true;
    logger().Warn(on + " is error-passive (" + can::Describe(event) +
                  "): still on the bus, the E2E checks watch the frames");
    return;
  }
  if (event.Has(can::ErrorClass::kController) &&
      (event.controller & can::kBackToErrorActive) != 0 && error_passive_) {
    error_passive_ = false;
    logger().Info(on + " is error-active again");
  }
}

void DoorHal::WatchBusOff(std::int64_t now_ns) {
  using State = can::BusOffPolicy::State;
  if (bus_off_.ShouldRetry(now_ns)) {
    if (auto s = bus_->RestartController(); !s) {
      logger().Warn(s.message());  // counts as an unconfirmed attempt
    }
  }
  const State state = bus_off_.state();
  if (state == State::kBusOn) return;
  // The same text while nothing changes: ReportFault logs and publishes only a new one.
  const std::string on = "CAN controller on " + can_bus_.interface();
  if (state == State::kGaveUp) {
    ReportFault(kFaultBus, on + ": bus lost, " + std::to_string(bus_off_.attempts()) +
                               " restarts after bus-off failed; drives in safe state");
  } else {
    ReportFault(kFaultBus, on + " bus-off: nothing sent, restart " +
                               std::to_string(bus_off_.attempts() + (state == State::kWaiting)) +
                               " pending; drives in safe state");
  }
}

void DoorHal::CheckFrame(devices::ProtectedReceiver& rx, Watch& watch, const can::Frame& frame,
                         std::int64_t now_ns, bool& released) {
  const can::E2eResult result = rx.Check(frame, now_ns);
  if (result.status != can::E2eStatus::kOk && result.status != can::E2eStatus::kOkSomeLost) {
    watch.last_bad = result.status;
  }
  released = result.released;
  if (const devices::FrameShape shape = rx.last_shape(); shape != devices::FrameShape::kOk) {
    const can::Message& m = rx.message();
    const std::string detail =
        shape == devices::FrameShape::kWrongFormat
            ? std::string(frame.fd ? "CAN FD" : "classic CAN") + " frame, the database says " +
                  (m.fd ? "CAN FD" : "classic CAN")
            : std::to_string(frame.size) + " bytes, the database says " + std::to_string(m.size);
    Rejected(m, watch, devices::ToString(shape), detail, now_ns);
  }
}

void DoorHal::Rejected(const can::Message& message, Watch& watch, const std::string& cause,
                       const std::string& detail, std::int64_t now_ns) {
  watch.decoded = false;
  const std::string key = Describe(message) + ": " + cause;
  if (auto line = reject_log_.Note(key, detail, now_ns)) logger().Warn(*line);
  if (watch.reject_cause == cause) return;  // one health report per run of a cause
  watch.reject_cause = cause;
  watch.reject_detail = detail;
  ReportFault(watch.code, key + ": " + detail);
}

void DoorHal::Decoded(Watch& watch) {
  watch.decoded = true;
  if (watch.reject_cause.empty()) return;
  watch.reject_cause.clear();
  watch.reject_detail.clear();
  ClearFault(watch.code);
}

void DoorHal::OnFrame(const can::Frame& frame, std::int64_t now_ns) {
  bool released = false;
  if (frame.id == fast_rx_->message().id && frame.extended == fast_rx_->message().extended) {
    CheckFrame(*fast_rx_, fast_watch_, frame, now_ns, released);
    if (!released) return;
    if (auto s = fast_codec_->Decode(frame, fast_); !s) {
      fast_ = {};  // angle, accelerometer and touch: none of them may be used
      Rejected(fast_rx_->message(), fast_watch_, "undecodable", s.message(), now_ns);
      return;
    }
    Decoded(fast_watch_);
    return;
  }
  if (frame.id == slow_rx_->message().id && frame.extended == slow_rx_->message().extended) {
    CheckFrame(*slow_rx_, slow_watch_, frame, now_ns, released);
    if (!released) return;
    if (auto s = slow_codec_->Decode(frame, slow_); !s) {
      slow_ = {};
      Rejected(slow_rx_->message(), slow_watch_, "undecodable", s.message(), now_ns);
      return;
    }
    Decoded(slow_watch_);
    return;
  }
  for (auto& d : drives_) {
    if (frame.id != d.receiver.message().id || frame.extended != d.receiver.message().extended) {
      continue;
    }
    CheckFrame(d.receiver, d.watch, frame, now_ns, released);
    if (!released) return;
    if (auto s = d.decoder.Decode(frame, d.feedback); !s) {
      d.feedback = {};  // undecodable feedback: no value may be used; Cycle faults the drive
      Rejected(d.receiver.message(), d.watch, "undecodable", s.message(), now_ns);
      return;
    }
    Decoded(d.watch);
    return;
  }
  if (frame.id == lock_rx_->message().id && frame.extended == lock_rx_->message().extended) {
    CheckFrame(*lock_rx_, lock_watch_, frame, now_ns, released);
    if (!released) return;
    if (auto s = lock_status_codec_->Decode(frame, lock_status_); !s) {
      lock_status_ = {.latch = devices::LatchPosition::kFault};
      Rejected(lock_rx_->message(), lock_watch_, "undecodable", s.message(), now_ns);
      return;
    }
    Decoded(lock_watch_);
    return;
  }
  if (frame.id == buttons_rx_->message().id && frame.extended == buttons_rx_->message().extended) {
    CheckFrame(*buttons_rx_, buttons_watch_, frame, now_ns, released);
    if (!released) return;
    devices::RemoteButtons buttons;
    if (auto s = buttons_codec_->Decode(frame, buttons); !s) {
      Rejected(buttons_rx_->message(), buttons_watch_, "undecodable", s.message(), now_ns);
      ReleaseHeldButtons();
      return;
    }
    Decoded(buttons_watch_);
    OnButtons(buttons);
    return;
  }
  if (ultrasonic_rx_ && frame.id == ultrasonic_rx_->message().id &&
      frame.extended == ultrasonic_rx_->message().extended) {
    OnUltrasonic(frame, now_ns);
  }
}

void DoorHal::OnUltrasonic(const can::Frame& frame, std::int64_t now_ns) {
  bool released = false;
  CheckFrame(*ultrasonic_rx_, ultrasonic_watch_, frame, now_ns, released);
  if (!released) return;
  devices::UltrasonicDistances distances;
  if (auto s = ultrasonic_codec_->Decode(frame, distances); !s) {
    Rejected(ultrasonic_rx_->message(), ultrasonic_watch_, "undecodable",
             s.message() + "; obstacle set empty", now_ns);
    PublishObstacles(nullptr, now_ns);
    return;
  }
  Decoded(ultrasonic_watch_);
  if (devices::Usable(distances.status)) {
    ClearFault(kFaultUltrasonicStatus);
  } else {
    ReportFault(kFaultUltrasonicStatus,
                Describe(ultrasonic_rx_->message()) + ": the array reports " +
                    devices::ToString(distances.status) + "; obstacle set empty");
  }
  PublishObstacles(&distances, now_ns);
}

void DoorHal::WatchUltrasonic(std::int64_t now_ns) {
  if (!ultrasonic_rx_) return;
  (void)ultrasonic_rx_->Poll(now_ns);
  WatchReceiver(*ultrasonic_rx_, ultrasonic_watch_, now_ns);
  if (!ultrasonic_watch_.ever_valid || ultrasonic_rx_->valid(now_ns)) return;
  // Invalid or stale after it was valid: an empty set, at the frame's own rate.
  const std::int64_t period_ns = ultrasonic_rx_->message().cycle_time_ms.value_or(20) * 1'000'000;
  if (now_ns - obstacles_sent_ns_ >= period_ns) PublishObstacles(nullptr, now_ns);
}

void DoorHal::PublishObstacles(const devices::UltrasonicDistances* distances, std::int64_t now_ns) {
  std::vector<msg::Obstacle> obstacles;
  const bool angle_valid = fast_rx_->valid(now_ns) && fast_.angle_valid;
  if (distances != nullptr && devices::Usable(distances->status) && angle_valid) {
    const double phi = fast_.hinge_angle;
    const float confidence = distances->status == devices::UltrasonicStatus::kOk ? 1.0F : 0.5F;
    for (std::size_t i = 0; i < devices::kUltrasonicChannels; ++i) {
      if (!distances->distance[i]) continue;
      const double d = *distances->distance[i];
      const devices::Vec3 c = ultrasonic_geometry_->EchoPoint(i, d, phi);
      msg::Obstacle o;
      o.id(static_cast<std::uint32_t>(i + 1));
      o.shape(msg::SHAPE_SPHERE);
      o.source(msg::SOURCE_ULTRASONIC);
      o.pose().position().x(c[0]);
      o.pose().position().y(c[1]);
      o.pose().position().z(c[2]);
      o.pose().orientation().w(1.0);
      const double r = ultrasonic_geometry_->Radius(d);
      o.size().x(r);
      o.size().y(r);
      o.size().z(r);
      o.confidence(confidence);
      obstacles.push_back(o);
    }
  }
  obstacles_.obstacles(std::move(obstacles));
  (void)obstacle_set_.Publish(obstacles_);
  obstacles_sent_ns_ = now_ns;
}

void DoorHal::OnButtons(const devices::RemoteButtons& buttons) {
  if (buttons == buttons_) return;
  for (const ButtonEvent& e : ButtonEvents(buttons_, buttons)) {
    user_sample_.request(e.request);
    user_sample_.active(e.active);
    user_sample_.input(e.input);
    (void)user_command_.Publish(user_sample_);
  }
  buttons_ = buttons;
}

void DoorHal::ReleaseHeldButtons() {
  // A remote control that went silent must not keep a push-open/close motion going.
  devices::RemoteButtons released = buttons_;
  released.auto_open = released.auto_close = released.push_open = released.push_close =
      released.emergency = false;
  OnButtons(released);
}

void DoorHal::SendLockCommand(std::int64_t now_ns) {
  if (!bus_off_.may_transmit()) return;
  const msg::LockRequest request = gate_->LockRequest(door_mode_.latest());
  const auto& m = lock_command_codec_->message();
  const std::int64_t period_ns = m.cycle_time_ms.value_or(20) * 1'000'000;
  const std::int64_t since = now_ns - lock_command_sent_ns_;
  if (lock_request_sent_ == request && since < period_ns) return;
  // A change goes out at once, but not sooner than kMinEventGapNs after the last frame: the
  // bus-load budget (doc/can-bus-load.md) counts event frames at that rate at most.
  if (lock_request_sent_ && since < kMinEventGapNs) return;
  auto frame = lock_command_codec_->Encode(ToLockRequest(request));
  if (!frame) {
    ReportFault(kFaultBus, frame.message());
    return;
  }
  auto sent = bus_->Send(*frame);
  if (!sent) {
    ReportFault(kFaultBus, "CAN send of " + Describe(m) + " on " + can_bus_.interface() + ": " +
                               sent.message());
    return;
  }
  lock_request_sent_ = request;
  lock_command_sent_ns_ = now_ns;
}

void DoorHal::WatchReceiver(const devices::ProtectedReceiver& rx, Watch& watch,
                            std::int64_t now_ns) {
  const bool valid = rx.valid(now_ns);
  if (valid) {
    watch.ever_valid = true;
    if (watch.faulted) {
      watch.faulted = false;
      ClearFault(watch.code);
      watch.reject_cause.clear();  // a later rejection reports again
    }
    return;
  }
  // A reported fault is reported again only when frames start failing for another reason.
  if (watch.faulted && watch.last_bad == watch.reported_bad) return;
  const auto& config = rx.checker().config();
  const std::int64_t grace =
      std::max(kStartupGraceNs, config.timeout_ns * (config.min_ok_init + 1));
  if (!watch.ever_valid && (!watch.required || now_ns - activated_ns_ <= grace)) return;
  watch.faulted = true;
  watch.reported_bad = watch.last_bad;
  // A malformed or undecodable frame says more than the E2E status it led to.
  // (Health messages are bounded: the cause replaces the status name rather than adding to it.)
  const std::string rejected =
      watch.reject_cause.empty() ? can::ToString(watch.last_bad) : watch.reject_cause;
  std::string why;
  if (!watch.ever_valid) {
    why = "no valid frame within " + std::to_string(grace / 1'000'000) +
          " ms of activation (E2E state " + can::ToString(rx.state()) +
          (watch.last_bad != can::E2eStatus::kOk ? std::string(", frames rejected: ") + rejected
                                                 : std::string()) +
          ")";
  } else if (rx.state() == can::E2eState::kValid) {
    why = "no fresh frame for " +
          FormatMs(static_cast<double>(rx.checker().config().timeout_ns) * 1e-6) + " ms";
  } else {
    why = std::string("E2E state ") + can::ToString(rx.state()) + " after " + rejected;
  }
  const char* effect = watch.code == kFaultSensorSlow   ? "; inclination marked invalid"
                       : watch.code == kFaultDoorLock   ? "; latch state unknown"
                       : watch.code == kFaultButtons    ? "; held buttons released"
                       : watch.code == kFaultUltrasonic ? "; obstacle set empty"
                                                        : "; drives in safe state";
  ReportFault(watch.code, Describe(rx.message()) + ": " + why + effect);
}

void DoorHal::PublishSensorFrame(std::int64_t now_ns) {
  std::uint32_t mask = 0;
  const auto bit = [](msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); };
  // A frame's signals count only while it is E2E VALID, fresh and its last frame decoded.
  const bool fast_valid = fast_rx_->valid(now_ns) && fast_watch_.decoded;
  if (fast_valid && fast_.angle_valid) mask |= bit(msg::SENSOR_POTENTIOMETER);
  if (fast_valid && fast_.accel_valid) mask |= bit(msg::SENSOR_ACCELEROMETER);
  if (fast_valid) mask |= bit(msg::SENSOR_TOUCH);
  if (slow_rx_->valid(now_ns) && slow_watch_.decoded && slow_.inclination_valid) {
    mask |= bit(msg::SENSOR_INCLINATION);
  }
  const bool lock_valid = lock_rx_->valid(now_ns) && lock_watch_.decoded;
  if (lock_valid) mask |= bit(msg::SENSOR_LATCH) | bit(msg::SENSOR_HANDLE);
  bool drives_valid = !drives_.empty();
  for (const auto& d : drives_) {
    drives_valid = drives_valid && d.receiver.valid(now_ns) && d.watch.decoded;
  }
  if (drives_valid) {
    mask |= bit(msg::SENSOR_ENCODER) | bit(msg::SENSOR_MOTOR_CURRENT) |
            bit(msg::SENSOR_MOTOR_SPEED) | bit(msg::SENSOR_ACTUATOR_FORCE);
  }

  const std::size_t n = drives_.size();
  std::vector<std::int32_t> counts(n);
  std::vector<double> current(n), speed(n), force(n);
  for (std::size_t i = 0; i < n; ++i) {
    counts[i] = drives_[i].feedback.encoder_count;
    current[i] = drives_[i].feedback.motor_current;
    speed[i] = drives_[i].feedback.motor_speed * kRpmToRadPerS;
    force[i] = drives_[i].feedback.actuator_force;
  }
  frame_.joint_angle({fast_.hinge_angle});
  frame_.encoder_count(counts);
  frame_.acceleration({fast_.accel});
  frame_.inclination({slow_.pitch * kDegToRad, slow_.roll * kDegToRad});
  frame_.motor_current(current);
  frame_.motor_speed(speed);
  frame_.actuator_force(force);
  frame_.touch(fast_.touch);
  frame_.handle_pulled(lock_valid && (lock_status_.outer_handle || lock_status_.inner_handle));
  frame_.latch_state(lock_valid ? ToLatchState(lock_status_.latch) : msg::LATCH_UNKNOWN);
  frame_.valid_mask(mask);
  (void)sensor_frame_.Publish(frame_);
}

void DoorHal::SendCommands(const gate::GateOutput& out) {
  if (!bus_off_.may_transmit()) return;  // bus-off: the drives time out into safe torque off
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    devices::DriveCommand command;
    command.enable = out.enable;
    command.brake_release = out.brake_release;
    command.torque = out.torque[i];
    auto frame = drives_[i].encoder.Encode(command);
    if (!frame) {
      ReportFault(kFaultBus, frame.message());
      continue;
    }
    auto sent = bus_->Send(*frame);
    if (!sent) {
      ReportFault(kFaultBus, "CAN send of " + Describe(drives_[i].encoder.message()) + " on " +
                                 can_bus_.interface() + ": " + sent.message());
    } else if (*sent == can::SendOutcome::kWouldBlock) {
      ReportFault(kFaultBus, "CAN send of " + Describe(drives_[i].encoder.message()) + " on " +
                                 can_bus_.interface() + ": transmit queue full");
    }
  }
}

}  // namespace activedoor::hal

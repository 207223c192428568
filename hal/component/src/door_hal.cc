#include "activedoor/hal/door_hal.h"

#include "activedoor/hal/device_topics.h"

namespace activedoor::hal {
namespace {

constexpr int kMaxFramesPerCycle = 256;  // bounds one drain; the rest waits for the next cycle
constexpr std::int64_t kMinEventGapNs = 5'000'000;  // event-triggered frames, at most every 5 ms

}  // namespace

DoorHal::DoorHal(runtime::ComponentContext context) : Component(std::move(context)) {
  // A killed control ECU: DDS reports its door_mode writer gone (lease or participant timeout);
  // another writer still alive (a restarted state machine) keeps the source.
  door_mode_.set_on_writer_lost(
      [this] { session_.door_mode_writer_lost = door_mode_.alive_writers() == 0; });
}
DoorHal::~DoorHal() = default;

runtime::Status DoorHal::OnConfigure() {
  setup_ = Setup{};
  auto gate_config = gate_parameters_.Config(devices_.joints());
  if (!gate_config) return gate_config.status();
  auto gate = gate::ActuatorGate::Create(*gate_config);
  if (!gate) return gate.status();
  auto db = can_bus_.LoadDatabase();
  if (!db) return db.status();
  Setup s;
  s.gate.emplace(std::move(*gate));
  s.database = std::make_unique<can::Database>(std::move(*db));
  if (auto c = AddChannels(s); !c) return c;
  auto lock_command = devices::DoorLockCommandCodec::Create(*s.database);
  if (!lock_command) return lock_command.status();
  s.lock_command.emplace(std::move(*lock_command));
  auto bus = can_bus_.OpenBus();
  if (!bus) return bus.status();
  s.bus.emplace(std::move(*bus), can_bus_.interface(), kFaultBus);
  setup_ = std::move(s);
  cycle_.set_period(std::chrono::microseconds(control_period_us_.value()));
  return {};
}

// The channel table: one row per received device message. A row's handlers say what the hal
// does with a decoded frame, with an undecodable one, and every cycle.
runtime::Status DoorHal::AddChannels(Setup& s) {
  using namespace devices;
  const can::Database& db = *s.database;
  const int slow = devices_.slow_timeout_cycles();
  ChannelTable& table = s.channels;
  s.fast = table.Add<SensorNodeFast>(SensorNodeFastCodec::Create(db),
                                     {.fault_code = kFaultSensorFast,
                                      .effect = "; drives in safe state",
                                      .timeout_ns = devices_.sensor_timeout_ns()});
  s.slow = table.Add<SensorNodeSlow>(SensorNodeSlowCodec::Create(db),
                                     {.fault_code = kFaultSensorSlow,
                                      .effect = "; inclination marked invalid",
                                      .timeout_cycles = slow});
  s.lock = table.Add<DoorLockStatus>(DoorLockStatusCodec::Create(db),
                                     {.fault_code = kFaultDoorLock,
                                      .required = devices_.door_lock(),
                                      .effect = "; latch state unknown",
                                      .timeout_cycles = slow},
                                     {.invalid = {.latch = LatchPosition::kFault}});
  table.Add<RemoteButtons>(
      RemoteButtonsCodec::Create(db),
      {.fault_code = kFaultButtons,
       .required = false,
       .effect = "; held buttons released",
       .timeout_cycles = slow},
      {.decoded = [this](const RemoteButtons& b,
                         std::int64_t) { PublishButtons(session_.buttons.Update(b)); },
       .undecodable = [this](std::int64_t) { PublishButtons(session_.buttons.ReleaseHeld()); },
       .cycle =
           [this](const auto& channel, std::int64_t now) {
             if (!channel.valid(now)) PublishButtons(session_.buttons.ReleaseHeld());
           }});
  if (devices_.ultrasonic()) {
    s.ultrasonic = table.Add<UltrasonicDistances>(
        UltrasonicCodec::Create(db),
        {.fault_code = kFaultUltrasonic,
         .required = false,
         .effect = "; ultrasonic_ranges invalid",
         .timeout_cycles = slow},
        {.decoded = [this](const UltrasonicDistances& d,
                           std::int64_t now) { PublishRanges(&d, now); },
         .undecodable = [this](std::int64_t now) { PublishRanges(nullptr, now); },
         .cycle =
             [this](const auto& channel, std::int64_t now) {
               // Invalid or stale after it was valid: invalid ranges, at the frame's own rate.
               const std::int64_t period = channel.message().cycle_time_ms.value_or(20) * 1'000'000;
               if (channel.ever_valid() && !channel.valid(now) &&
                   now - session_.ranges_sent_ns >= period) {
                 PublishRanges(nullptr, now);
               }
             }});
  }
  for (int j = 1; j <= devices_.joints(); ++j) {
    const std::size_t i = s.drives.size();
    auto drive = DriveChannel::Add(table, db, j,
                                   j == 1 ? std::pair{kFaultDrive1Feedback, kFaultDrive1}
                                          : std::pair{kFaultDrive2Feedback, kFaultDrive2},
                                   devices_.sensor_timeout_ns(),
                                   {.cycle = [this, i](const auto&, std::int64_t now) {
                                     setup_.drives[i].Check(now, *this);
                                   }});
    if (drive) s.drives.push_back(std::move(*drive));
  }
  return table.status();
}

runtime::Status DoorHal::OnActivate() {
  const std::int64_t period_ms = setup_.lock_command->message().cycle_time_ms.value_or(20);
  session_ = Session{.activated_ns = Now().count(),
                     .lock_schedule = LockCommandSchedule(period_ms * 1'000'000, kMinEventGapNs)};
  setup_.gate->Reset();  // nothing from before this activation may reach the drives
  return {};
}

runtime::Status DoorHal::OnDeactivate() {
  logger().Info("command age at the gate (sensor frame to command): " + command_age_.Summary());
  SendCommands(gate::GateOutput{});  // zero torque, output stage off, brake engaged
  setup_.gate->RestartRamp();        // the next activation ramps up from zero
  return {};
}

void DoorHal::OnCommand(const msg::ActuatorCommand& command) {
  const std::int64_t now = Now().count();
  setup_.gate->Store(command, now);
  if (command.input_stamp_ns() > 0) {
    command_age_.Add(now - static_cast<std::int64_t>(command.input_stamp_ns()));
  }
}

void DoorHal::Cycle() {
  Setup& s = setup_;
  const std::int64_t now = Now().count();
  s.bus->Drain(now, kMaxFramesPerCycle, *this, [&](const can::Frame& frame) {
    if (DeviceChannel* channel = s.channels.Find(frame)) channel->Receive(frame, now, *this);
  });
  s.bus->Watch(now, *this);
  for (auto& channel : s.channels) channel->Watch(now, session_.activated_ns, *this);
  const DrivesState drives = Summarize(s.drives, now);
  FillSensorFrame({.fast = s.fast->value(),
                   .fast_usable = s.fast->usable(now),
                   .slow = s.slow->value(),
                   .slow_usable = s.slow->usable(now),
                   .lock = s.lock->value(),
                   .lock_usable = s.lock->usable(now),
                   .drives = drives.feedback,
                   .drives_usable = drives.usable},
                  frame_);
  (void)sensor_frame_.Publish(frame_);
  for (const std::string& line : reject_log_.Flush(now)) logger().Warn(line);

  const gate::ActuatorGate::Output gated = s.gate->Step(
      {.now_ns = now,
       .door_mode = door_mode_.latest(),
       .door_mode_received_ns = door_mode_.received_at().count(),
       .door_mode_writer_lost = session_.door_mode_writer_lost,
       .sensors_valid = s.fast->valid(now) && s.fast->value().angle_valid && drives.valid,
       .drive_fault = drives.faulted});
  Set(kFaultCommandStale, gated.command_stale);
  Set(kFaultCommandSourceLost, gated.source_lost);
  SendCommands(gated.drives);
  SendLockCommand(now);
  FillActuatorStatus(gated, drives.feedback, s.gate->rejections(), drives.fault_code,
                     status_sample_);
  (void)status_.Publish(status_sample_);
}

void DoorHal::SendCommands(const gate::GateOutput& out) {
  // Bus-off: the drives time out into safe torque off. Checked before encoding, so no E2E
  // counter advances for a frame that is never sent.
  if (!setup_.bus->may_transmit()) return;
  for (std::size_t i = 0; i < setup_.drives.size(); ++i) {
    auto& encoder = setup_.drives[i].encoder;
    (void)setup_.bus->Send(
        encoder.Encode(
            {.enable = out.enable, .brake_release = out.brake_release, .torque = out.torque[i]}),
        encoder.message(), *this);
  }
}

void DoorHal::SendLockCommand(std::int64_t now_ns) {
  if (!setup_.bus->may_transmit()) return;
  const msg::LockRequest request = setup_.gate->LockRequest(door_mode_.latest());
  if (!session_.lock_schedule.Due(request, now_ns)) return;
  auto& codec = *setup_.lock_command;
  if (setup_.bus->Send(codec.Encode(ToLockRequest(request)), codec.message(), *this)) {
    session_.lock_schedule.Sent(request, now_ns);
  }
}

void DoorHal::PublishButtons(const std::vector<ButtonEvent>& events) {
  for (const ButtonEvent& e : events) {
    user_sample_.request(e.request);
    user_sample_.active(e.active);
    user_sample_.input(e.input);
    (void)user_command_.Publish(user_sample_);
  }
}

void DoorHal::PublishRanges(const devices::UltrasonicDistances* d, std::int64_t now_ns) {
  if (d != nullptr && devices::Usable(d->status)) {
    ClearFault(kFaultUltrasonicStatus);
  } else if (d != nullptr) {
    ReportFault(kFaultUltrasonicStatus, Describe(setup_.ultrasonic->message()) +
                                            ": the array reports " + devices::ToString(d->status) +
                                            "; no obstacles");
  }
  FillRanges(d, ranges_sample_);
  (void)ranges_.Publish(ranges_sample_);
  session_.ranges_sent_ns = now_ns;
}

}  // namespace activedoor::hal

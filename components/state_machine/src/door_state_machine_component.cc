#include "activedoor/state_machine/door_state_machine_component.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace activedoor::state_machine {

// The library's enums follow the IDL's order, so the mapping is a cast; these keep it honest.
static_assert(static_cast<int>(Mode::kSafeState) == msg::MODE_SAFE_STATE);
static_assert(static_cast<int>(Mode::kHandMode) == msg::MODE_HAND_MODE);
static_assert(static_cast<int>(Mode::kAutoPushClose) == msg::MODE_AUTO_PUSH_CLOSE);
static_assert(static_cast<int>(ControlLaw::kEmergencyBrake) == msg::LAW_EMERGENCY_BRAKE);
static_assert(static_cast<int>(ControlLaw::kImpedanceControl) == msg::LAW_IMPEDANCE_CONTROL);
static_assert(static_cast<int>(LockAction::kCinch) == msg::LOCK_REQUEST_CINCH);
static_assert(static_cast<int>(Latch::kFault) == msg::LATCH_FAULT);
static_assert(static_cast<int>(Request::kEmergencyStop) == msg::REQUEST_EMERGENCY_STOP);
static_assert(static_cast<int>(ClampLevel::kStop) == msg::CLAMP_LEVEL_STOP);
static_assert(static_cast<int>(Danger::kCollision) == msg::DANGER_COLLISION);

namespace {

msg::DoorSignal ToMessage(Signal s) {
  switch (s) {
    case Signal::kAO:
      return msg::SIGNAL_AO;
    case Signal::kAC:
      return msg::SIGNAL_AC;
    case Signal::kAPO:
      return msg::SIGNAL_APO;
    case Signal::kAPC:
      return msg::SIGNAL_APC;
    case Signal::kRelease:
      return msg::SIGNAL_RELEASE;
    case Signal::kStop:
      return msg::SIGNAL_STOP;
    case Signal::kTouch:
      return msg::SIGNAL_TOUCH;
    case Signal::kEmergency:
      return msg::SIGNAL_EMERGENCY;
    case Signal::kFinish:
      return msg::SIGNAL_FINISH;
    case Signal::kFault:
      return msg::SIGNAL_FAULT;
    case Signal::kReset:
      return msg::SIGNAL_RESET;
  }
  return msg::SIGNAL_NONE;
}

constexpr std::uint32_t Bit(msg::SensorSignal s) { return 1u << static_cast<unsigned>(s); }

std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    const auto last = item.find_last_not_of(" \t");
    names.push_back(item.substr(first, last - first + 1));
  }
  return names;
}

std::string FormatSeconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

DoorStateMachineComponent::DoorStateMachineComponent(runtime::ComponentContext context)
    : Component(std::move(context)) {
  estimate_.set_on_deadline_missed(
      [this] { OnEstimateSilent("door_estimate missed its deadline"); });
  estimate_.set_on_writer_lost([this] { OnEstimateSilent("the door_estimate writer was lost"); });
}

bool DoorStateMachineComponent::IsFaultSource(const std::string& component_name,
                                              const std::vector<std::string>& sources) {
  const auto cut = component_name.find_last_of("/.");
  const std::string last =
      cut == std::string::npos ? component_name : component_name.substr(cut + 1);
  for (const std::string& source : sources) {
    if (source == component_name || source == last) return true;
  }
  return false;
}

runtime::Status DoorStateMachineComponent::OnConfigure() {
  fault_source_names_ = SplitNames(fault_sources_.value());
  if (fault_source_names_.empty()) {
    return runtime::Error{name() + ": parameter fault_sources = '" + fault_sources_.value() +
                          "' names no component; the hal and the estimator must be watched"};
  }
  tolerated_.clear();
  for (const std::string& entry : SplitNames(tolerated_faults_.value())) {
    const auto colon = entry.find(':');
    ToleratedFault t;
    char* end = nullptr;
    const std::string code = colon == std::string::npos ? "" : entry.substr(colon + 1);
    const unsigned long value = std::strtoul(code.c_str(), &end, 10);
    if (colon == 0 || code.empty() || end == nullptr || *end != '\0' ||
        value > std::numeric_limits<std::uint32_t>::max()) {
      return runtime::Error{name() + ": parameter tolerated_faults: entry '" + entry +
                            "' is not <component>:<fault code>"};
    }
    t.component = entry.substr(0, colon);
    t.code = static_cast<std::uint32_t>(value);
    tolerated_.push_back(t);
  }
  ModeParameters p;
  p.max_opening = max_opening_;
  p.standstill_speed = standstill_speed_;
  p.standstill_dwell = standstill_dwell_;
  p.target_tolerance = target_tolerance_;
  p.stall_time = stall_time_;
  p.hand_dwell = hand_dwell_;
  p.reverse_distance = reverse_distance_;
  p.release_timeout = release_timeout_;
  p.clamping_warning_stops_short = clamping_warning_stops_short_;
  p.auto_reset = auto_reset_;
  p.reset_time = reset_time_;
  p.recovery_time = recovery_time_;
  if (p.recovery_time <= estimate_timeout_) {
    return runtime::Error{
        name() + ": parameter recovery_time = " + std::to_string(p.recovery_time) +
        " s is not longer than estimate_timeout = " + std::to_string(estimate_timeout_.value()) +
        " s; the end of one stale period would reset the latched safe state"};
  }
  if (p.stall_time < p.standstill_dwell) {
    return runtime::Error{
        name() + ": parameter stall_time = " + std::to_string(p.stall_time) +
        " s is shorter than standstill_dwell = " + std::to_string(p.standstill_dwell) +
        " s; a motion would be given up before its goal could count as reached"};
  }
  parameters_ = p;
  return {};
}

runtime::Status DoorStateMachineComponent::OnActivate() {
  // Every activation starts in SAFE_STATE: nothing is known of the door until inputs come.
  logic_ = std::make_unique<DoorModeLogic>(parameters_);
  source_faulty_.clear();
  pending_event_.reset();
  estimate_silent_ = false;
  published_ = false;
  return {};
}

void DoorStateMachineComponent::OnEstimate(const msg::DoorEstimate&) {
  estimate_silent_ = false;
  Evaluate(false);
}

void DoorStateMachineComponent::OnUserCommand(const msg::UserCommand& command) {
  UserEvent event;
  event.request = static_cast<Request>(command.request());
  event.active = command.active();
  if (!command.target_position().empty()) event.target = command.target_position()[0];
  pending_event_ = event;  // a newer command replaces one the logic has not seen yet
}

void DoorStateMachineComponent::OnHealth(const msg::ComponentHealth& health) {
  const std::string component = health.component_name().to_string();
  if (!IsFaultSource(component, fault_source_names_)) return;
  bool faulty = health.lifecycle() == msg::LIFECYCLE_ERROR;
  for (const msg::Fault& f : health.faults()) {
    if (f.severity() != msg::SEVERITY_ERROR && f.severity() != msg::SEVERITY_FATAL) continue;
    const bool tolerated = std::any_of(tolerated_.begin(), tolerated_.end(), [&](const auto& t) {
      return t.code == f.code() && IsFaultSource(component, {t.component});
    });
    if (!tolerated) faulty = true;
  }
  bool& known = source_faulty_[component];
  if (known == faulty) return;
  known = faulty;
  if (faulty) {
    logger().Warn(component + " reports a fault: the door goes to SAFE_STATE");
  }
  Evaluate(false);  // at once, not only at the next estimate
}

void DoorStateMachineComponent::OnEstimateSilent(const char* why) {
  estimate_silent_ = true;
  logger().Warn(std::string(why) + ": the door goes to SAFE_STATE");
  Evaluate(false);
}

void DoorStateMachineComponent::Evaluate(bool heartbeat) {
  const runtime::Time now = Now();
  CycleInputs in;
  in.time = runtime::ToSeconds(now);
  if (const msg::DoorEstimate* e = estimate_.latest()) {
    in.estimate_valid = e->valid() && !e->position().empty() && !e->velocity().empty();
    if (in.estimate_valid) {
      in.position = e->position()[0];
      in.velocity = e->velocity()[0];
    }
    in.estimate_fresh =
        !estimate_silent_ && runtime::ToSeconds(now - estimate_.received_at()) <= estimate_timeout_;
  }
  if (const msg::SensorFrame* f = sensor_frame_.latest()) {
    in.touch = (f->valid_mask() & Bit(msg::SENSOR_TOUCH)) != 0 && f->touch();
    in.latch = (f->valid_mask() & Bit(msg::SENSOR_LATCH)) != 0
                   ? static_cast<Latch>(f->latch_state())
                   : Latch::kUnknown;
  }
  if (const msg::ClampingWarning* c = clamping_.latest()) {
    in.clamping = static_cast<ClampLevel>(c->level());
  }
  if (const msg::CollisionState* c = collision_.latest()) {
    in.danger = static_cast<Danger>(c->danger_level());
  }
  for (const auto& [component, faulty] : source_faulty_) in.component_fault |= faulty;
  in.user_event = pending_event_;
  pending_event_.reset();

  const bool was_latched = logic_->fault_latched();
  const CycleResult result = logic_->Step(in);
  const ModeOutputs& o = result.outputs;
  if (logic_->fault_latched() && result.transition) {
    ReportLatch();
  } else if (was_latched && !logic_->fault_latched()) {
    ClearFault(kFaultSafeStateLatched);
  }
  const bool changed =
      !published_ || result.transition ||
      static_cast<int>(o.mode) != static_cast<int>(out_.state()) ||
      static_cast<int>(o.law) != static_cast<int>(out_.active_law()) ||
      static_cast<int>(o.lock) != static_cast<int>(out_.lock_request()) ||
      (o.goal ? std::vector<double>{*o.goal} : std::vector<double>{}) != out_.target_position();
  if (!changed && !heartbeat) return;
  out_.state(static_cast<msg::DoorModeState>(o.mode));
  out_.active_law(static_cast<msg::ControlLaw>(o.law));
  out_.lock_request(static_cast<msg::LockRequest>(o.lock));
  out_.target_position(o.goal ? std::vector<double>{*o.goal} : std::vector<double>{});
  out_.safe_state_entries(logic_->safe_state_entries());
  out_.safe_state_recoveries(logic_->safe_state_recoveries());
  SetEventCount("safe_state_entries", logic_->safe_state_entries());
  SetEventCount("safe_state_recoveries", logic_->safe_state_recoveries());
  if (result.transition) {
    const TransitionRecord& t = *result.transition;
    msg::ModeTransition mt;
    mt.from_state(static_cast<msg::DoorModeState>(t.from));
    mt.to_state(static_cast<msg::DoorModeState>(t.to));
    mt.signal(ToMessage(t.signal));
    mt.stamp_ns(static_cast<unsigned long long>(now.count()));
    out_.last_transition(mt);
    logger().Info(std::string(ToString(t.from)) + " -" + std::string(ToString(t.signal)) + "-> " +
                  std::string(ToString(t.to)) + ": " + std::string(t.row->why));
  } else if (!published_) {
    msg::ModeTransition mt;  // the initial mode: nothing fired yet
    mt.from_state(out_.state());
    mt.to_state(out_.state());
    mt.signal(msg::SIGNAL_NONE);
    mt.stamp_ns(static_cast<unsigned long long>(now.count()));
    out_.last_transition(mt);
  }
  if (door_mode_.Publish(out_)) published_ = true;
}

void DoorStateMachineComponent::ReportLatch() {
  const ModeParameters& p = parameters_;
  ReportFault(kFaultSafeStateLatched,
              "SAFE_STATE latched (entry " + std::to_string(logic_->safe_state_entries()) + ", " +
                  std::to_string(logic_->safe_state_recoveries()) + " recoveries): " +
                  (p.auto_reset ? "leaves after " + FormatSeconds(p.recovery_time) +
                                      " s of clean inputs or on a STOP request"
                                : std::string("leaves on a STOP request once the fault is gone")));
}

}  // namespace activedoor::state_machine

#include "activedoor/runtime/component.h"

#include <algorithm>

#include "activedoor/runtime/ports.h"
#include "health_reporter.h"

namespace activedoor::runtime {

namespace {
constexpr std::string_view kForeignDoorSamplesEvent = "foreign_door_samples";
}  // namespace

std::string ToString(LifecycleState s) {
  switch (s) {
    case LifecycleState::kUnconfigured:
      return "unconfigured";
    case LifecycleState::kInactive:
      return "inactive";
    case LifecycleState::kActive:
      return "active";
    default:
      return "finalized";
  }
}

namespace detail {

PortBase::PortBase(Component& owner, std::string topic, std::string qos_class, bool is_input)
    : owner_(owner),
      declared_topic_(std::move(topic)),
      qos_class_(std::move(qos_class)),
      is_input_(is_input) {
  owner_.AddPort(this);
}

}  // namespace detail

Component::Component(ComponentContext context)
    : context_(std::move(context)), logger_(context_.name), random_(context_.seed) {}

// Derived members (ports, timers) are gone by now, so no hook or port may be touched here; the
// executor calls Shutdown() before it destroys a component.
Component::~Component() { health_.reset(); }

LifecycleState Component::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

ComponentHealthCounters Component::health() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::vector<Fault> Component::faults() const {
  std::lock_guard lock(mutex_);
  return faults_;
}

std::vector<EventCount> Component::event_counts() const {
  std::lock_guard lock(mutex_);
  return event_counts_;
}

void Component::AddParameter(ParameterSpec spec, void* parameter, ParameterSetter setter) {
  parameter_specs_.push_back(std::move(spec));
  parameter_slots_.push_back({parameter, setter});
}

std::string Component::TopicName(const std::string& declared) const {
  auto it = context_.remap.find(declared);
  return it == context_.remap.end() ? declared : it->second;
}

Status Component::Configure(const ParameterMap& parameters) {
  if (state() != LifecycleState::kUnconfigured) {
    return Error{name() + ": configure is only allowed when unconfigured (now " +
                 ToString(state()) + ")"};
  }
  if (!context_.loop || !context_.transport || !context_.qos) {
    return Error{name() + ": context has no event loop, transport or QoS table"};
  }
  for (const auto& [key, text] : parameters) {
    auto it = std::find_if(parameter_specs_.begin(), parameter_specs_.end(),
                           [&](const ParameterSpec& s) { return s.name == key; });
    if (it == parameter_specs_.end()) {
      std::string known;
      for (const auto& s : parameter_specs_) known += (known.empty() ? "" : ", ") + s.name;
      return Error{"unknown parameter '" + key + "' (known: " + (known.empty() ? "none" : known) +
                   ")"};
    }
    auto value = ParseParameter(*it, text);
    if (!value) return value.status();
    const auto& slot = parameter_slots_[static_cast<std::size_t>(it - parameter_specs_.begin())];
    slot.setter(slot.parameter, *value);
  }
  {
    std::lock_guard lock(mutex_);
    if (Status s = OnConfigure(); !s) return s;
  }
  for (detail::PortBase* port : ports_) {
    const std::string topic = TopicName(port->declared_topic());
    auto qos = context_.qos->Resolve(topic, port->qos_class());
    if (!qos) {
      UnbindPorts();
      return qos.status();
    }
    TopicSpec spec{topic, &port->type(), *qos, context_.ecu + "/" + name(),
                   port->is_input() ? context_.door : std::string()};
    if (Status s = port->Bind(spec); !s) {
      UnbindPorts();
      return s;
    }
  }
  auto health = HealthReporter::Create(*this);
  if (!health) {
    UnbindPorts();
    return health.status();
  }
  health_ = std::move(*health);
  std::lock_guard lock(mutex_);
  state_ = LifecycleState::kInactive;
  return {};
}

Status Component::Activate() {
  std::lock_guard lock(mutex_);
  if (state_ != LifecycleState::kInactive) {
    return Error{name() + ": activate is only allowed when inactive (now " + ToString(state_) +
                 ")"};
  }
  state_ = LifecycleState::kActive;
  if (Status s = OnActivate(); !s) {
    state_ = LifecycleState::kInactive;
    return s;
  }
  for (detail::TimerBase* timer : timers_) timer->Start();
  return {};
}

Status Component::Deactivate() {
  std::lock_guard lock(mutex_);
  if (state_ != LifecycleState::kActive) {
    return Error{name() + ": deactivate is only allowed when active (now " + ToString(state_) +
                 ")"};
  }
  for (detail::TimerBase* timer : timers_) timer->Stop();
  // The hook runs while still Active so it can publish a last command (e.g. zero torque).
  Status s = OnDeactivate();
  state_ = LifecycleState::kInactive;
  return s;
}

void Component::Shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (state_ == LifecycleState::kFinalized) return;
    if (state_ == LifecycleState::kActive) {
      for (detail::TimerBase* timer : timers_) timer->Stop();
      (void)OnDeactivate();
    }
    if (state_ != LifecycleState::kUnconfigured) OnShutdown();
    state_ = LifecycleState::kFinalized;
  }
  // Outside the mutex: destroying a reader waits for a callback in progress, which needs it.
  health_.reset();
  UnbindPorts();
}

void Component::UnbindPorts() {
  for (detail::PortBase* port : ports_) port->Unbind();
}

void Component::ReportFault(std::uint32_t code, std::string message) {
  auto it =
      std::find_if(faults_.begin(), faults_.end(), [&](const Fault& f) { return f.code == code; });
  if (it != faults_.end() && it->message == message) return;
  logger_.Warn("fault " + std::to_string(code) + ": " + message);
  if (it != faults_.end())
    it->message = std::move(message);
  else
    faults_.push_back({code, std::move(message)});
  if (health_) health_->PublishLocked();
}

void Component::ClearFault(std::uint32_t code) {
  auto it =
      std::find_if(faults_.begin(), faults_.end(), [&](const Fault& f) { return f.code == code; });
  if (it == faults_.end()) return;
  faults_.erase(it);
  if (health_) health_->PublishLocked();
}

void Component::SetEventCount(std::string_view name, std::uint64_t count) {
  if (StoreEventCount(name, count) && health_) health_->PublishLocked();
}

bool Component::StoreEventCount(std::string_view name, std::uint64_t count) {
  auto it = std::find_if(event_counts_.begin(), event_counts_.end(),
                         [&](const EventCount& e) { return e.name == name; });
  if (it == event_counts_.end()) {
    event_counts_.push_back({std::string(name), count});
  } else if (it->count != count) {
    it->count = count;
  } else {
    return false;
  }
  return true;
}

bool Component::AcceptsDoorLocked(std::string_view door, const std::string& topic) {
  if (context_.door.empty() || door == context_.door) return true;
  const bool first_on_topic =
      std::find(topics_with_foreign_doors_.begin(), topics_with_foreign_doors_.end(), topic) ==
      topics_with_foreign_doors_.end();
  if (first_on_topic) {
    topics_with_foreign_doors_.push_back(topic);
    logger_.Warn(topic + ": ignored a sample for door '" + std::string(door) +
                 "'; this component serves '" + context_.door +
                 "' (further ones are counted as foreign_door_samples)");
  }
  // Health goes out at once for the first foreign sample of a topic; the count of the rest rides
  // on the periodic report, so a foreign writer cannot flood the health topic.
  ++foreign_door_samples_;
  if (first_on_topic) {
    SetEventCount(kForeignDoorSamplesEvent, foreign_door_samples_);
  } else {
    StoreEventCount(kForeignDoorSamplesEvent, foreign_door_samples_);
  }
  return false;
}

namespace detail {

TimerBase::TimerBase(Component& owner, std::string name, Duration period)
    : owner_(owner), name_(std::move(name)), period_(period) {
  owner_.AddTimer(this);
}

TimerBase::~TimerBase() {
  if (task_ != 0) owner_.context().loop->Cancel(task_);
}

void TimerBase::Start() { Schedule(owner_.Now() + period_, ++generation_); }

void TimerBase::Stop() {
  ++generation_;
  owner_.context().loop->Cancel(task_);
}

void TimerBase::Schedule(Time when, std::uint64_t generation) {
  task_ = owner_.context().loop->ScheduleAt(when, [this, when, generation] {
    std::lock_guard lock(owner_.mutex_);
    if (generation != generation_ || !owner_.active_locked()) return;
    Tick();
    Time next = when + period_;
    const Time now = owner_.Now();
    if (next <= now) {  // a whole period late: do not fire a burst of stale ticks
      owner_.CountTimerOverrun();
      next = now + period_;
    }
    if (generation == generation_) Schedule(next, generation);
  });
}

}  // namespace detail
}  // namespace activedoor::runtime

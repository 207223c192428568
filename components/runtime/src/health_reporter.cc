#include "health_reporter.h"

#include "activedoor/msg/health.h"
#include "activedoor/msg/introspection.h"

namespace activedoor::runtime {

struct HealthReporter::Impl {
  Component& component;
  std::unique_ptr<WriterPort> writer;
  msg::ComponentHealth sample;
  EventLoop::TaskId task = 0;
};

namespace {
msg::LifecycleState ToMessage(LifecycleState s) {
  switch (s) {
    case LifecycleState::kUnconfigured:
      return msg::LIFECYCLE_UNCONFIGURED;
    case LifecycleState::kInactive:
      return msg::LIFECYCLE_INACTIVE;
    case LifecycleState::kActive:
      return msg::LIFECYCLE_ACTIVE;
    default:
      return msg::LIFECYCLE_FINALIZED;
  }
}
}  // namespace

Expected<std::unique_ptr<HealthReporter>> HealthReporter::Create(Component& component) {
  const ComponentContext& c = component.context();
  auto qos = c.qos->Resolve(kTopic, "diagnostics");
  if (!qos) return Error{qos.message()};
  TopicSpec spec{kTopic, &TopicTypeOf<msg::ComponentHealth>(), *qos, c.ecu + "/" + c.name, {}};
  auto writer = c.transport->CreateWriter(spec);
  if (!writer) return Error{writer.message()};
  auto impl = std::unique_ptr<Impl>(new Impl{component, std::move(*writer), {}, 0});
  impl->sample.header().door(c.door);
  impl->sample.component_name(c.name);
  std::unique_ptr<HealthReporter> reporter(new HealthReporter(std::move(impl)));
  reporter->ScheduleNext(component.Now());
  return reporter;
}

HealthReporter::HealthReporter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

HealthReporter::~HealthReporter() { impl_->component.context().loop->Cancel(impl_->task); }

void HealthReporter::ScheduleNext(Time when) {
  Component& component = impl_->component;
  impl_->task = component.context().loop->ScheduleAt(when, [this, when] {
    {
      std::lock_guard lock(impl_->component.mutex_);
      if (impl_->component.state_ == LifecycleState::kFinalized) return;
      PublishLocked();
    }
    ScheduleNext(when + kPeriod);
  });
}

void HealthReporter::PublishLocked() {
  const Component& c = impl_->component;
  msg::ComponentHealth& h = impl_->sample;
  h.header().stamp_ns(static_cast<unsigned long long>(c.Now().count()));
  h.header().sequence_number(h.header().sequence_number() + 1);
  h.heartbeat(h.heartbeat() + 1);
  h.lifecycle(ToMessage(c.state_));
  h.deadline_misses(c.counters_.deadline_misses);
  h.liveliness_losses(c.counters_.liveliness_lost);
  h.faults().clear();
  for (const Fault& f : c.faults_) {
    if (h.faults().size() == 16) break;  // the IDL bound; the rest wait for the next report
    msg::Fault out;
    out.code(f.code);
    out.severity(msg::SEVERITY_ERROR);
    out.message(f.message.substr(0, 127));
    h.faults().push_back(out);
  }
  h.events().clear();
  for (const EventCount& e : c.event_counts_) {
    if (h.events().size() == 8) break;  // the IDL bound
    msg::EventCount out;
    out.name(e.name.substr(0, 31));
    out.count(e.count);
    h.events().push_back(out);
  }
  (void)impl_->writer->Write(&h);
}

}  // namespace activedoor::runtime

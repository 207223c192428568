#include "activedoor/runtime/executor.h"

#include "activedoor/runtime/loop_delivery.h"

namespace activedoor::runtime {

namespace {

std::unique_ptr<Transport> LoopDeliveryIfNeeded(Transport& transport, EventLoop& loop) {
  if (!transport.calls_listeners_on_own_threads()) return nullptr;
  return std::make_unique<LoopDeliveryTransport>(transport, loop);
}

}  // namespace

Executor::Executor(EventLoop& loop, Transport& transport, QosTable qos, std::string ecu)
    : loop_(loop),
      loop_delivery_(LoopDeliveryIfNeeded(transport, loop)),
      transport_(loop_delivery_ ? *loop_delivery_ : transport),
      qos_(std::move(qos)),
      ecu_(std::move(ecu)) {}

Executor::~Executor() { ShutdownAll(); }

ComponentContext Executor::MakeContext(std::string name, std::string door,
                                       std::map<std::string, std::string> remap,
                                       std::uint64_t seed) const {
  ComponentContext c;
  c.name = std::move(name);
  c.ecu = ecu_;
  c.door = std::move(door);
  c.loop = &loop_;
  c.transport = &transport_;
  c.qos = &qos_;
  c.remap = std::move(remap);
  c.seed = seed;
  return c;
}

Status Executor::Add(std::unique_ptr<Component> component, const ParameterMap& parameters) {
  if (Find(component->name()) != nullptr) {
    return Error{"component '" + component->name() + "' is already in ECU '" + ecu_ + "'"};
  }
  if (Status s = component->Configure(parameters); !s) {
    component->Shutdown();
    return Error{"component '" + component->name() + "': " + s.message()};
  }
  components_.push_back(std::move(component));
  return {};
}

Status Executor::ActivateAll() {
  for (auto& c : components_) {
    if (c->state() == LifecycleState::kActive) continue;
    if (Status s = c->Activate(); !s) return Error{"component '" + c->name() + "': " + s.message()};
  }
  return {};
}

void Executor::DeactivateAll() {
  for (auto& c : components_) {
    if (c->state() == LifecycleState::kActive) (void)c->Deactivate();
  }
}

void Executor::ShutdownAll() {
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) (*it)->Shutdown();
  components_.clear();
}

Component* Executor::Find(const std::string& name) const {
  for (const auto& c : components_) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

}  // namespace activedoor::runtime

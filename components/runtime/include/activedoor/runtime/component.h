// The component model. A component declares its inputs, outputs, timers and parameters as
// members (see ports.h), so its header shows its whole interface; the runtime binds them to a
// transport. Lifecycle: Unconfigured -configure-> Inactive -activate-> Active -deactivate->
// Inactive; shutdown from any state -> Finalized. Timers tick and input callbacks run only while
// Active — for a component that drives an actuator, Active is the only state that may energise
// it. Every callback of one component runs under that component's mutex, so a component's code
// is never entered by two threads at once, whatever the binding (with Fast DDS an input callback
// may run on a Fast DDS thread, a timer on the loop's: never both at once).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/component_mutex.h"
#include "activedoor/runtime/event_loop.h"
#include "activedoor/runtime/logger.h"
#include "activedoor/runtime/parameter.h"
#include "activedoor/runtime/qos.h"
#include "activedoor/runtime/result.h"
#include "activedoor/runtime/transport.h"

namespace activedoor::runtime {

class Component;
class HealthReporter;

// What the executor hands a component: identity, where time and samples come from.
struct ComponentContext {
  std::string name;  // instance name, unique within a deployment
  std::string ecu;   // the ECU (process) it runs in
  std::string door;  // the door it serves; written into every sample's header key
  EventLoop* loop = nullptr;
  Transport* transport = nullptr;
  const QosTable* qos = nullptr;
  std::map<std::string, std::string> remap;  // declared topic name -> deployed topic name
  std::uint64_t seed = 0;                    // for random draws, so lock-step runs repeat
};

enum class LifecycleState { kUnconfigured, kInactive, kActive, kFinalized };
std::string ToString(LifecycleState s);

using ParameterMap = std::map<std::string, std::string>;  // name -> text value from deployment

namespace detail {

// Base of Input/Output: a declared port that the runtime binds on configure.
class PortBase {
 public:
  PortBase(Component& owner, std::string topic, std::string qos_class, bool is_input);
  virtual ~PortBase() = default;
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;

  const std::string& declared_topic() const { return declared_topic_; }
  const std::string& qos_class() const { return qos_class_; }
  bool is_input() const { return is_input_; }
  virtual const TopicType& type() const = 0;

 protected:
  friend class activedoor::runtime::Component;
  virtual Status Bind(const TopicSpec& spec) = 0;
  virtual void Unbind() = 0;
  Component& owner_;

 private:
  std::string declared_topic_;
  std::string qos_class_;
  bool is_input_;
};

class TimerBase;

}  // namespace detail

struct ComponentHealthCounters {
  std::uint64_t heartbeat = 0;
  std::uint32_t deadline_misses = 0;
  std::uint32_t liveliness_lost = 0;
  std::uint32_t timer_overruns = 0;
};

struct Fault {
  std::uint32_t code = 0;
  std::string message;
};

struct EventCount {
  std::string name;  // at most 31 characters, the IDL bound
  std::uint64_t count = 0;
};

class Component {
 public:
  explicit Component(ComponentContext context);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  // Lifecycle, driven by the executor; each returns an error instead of throwing.
  Status Configure(const ParameterMap& parameters);
  Status Activate();
  Status Deactivate();
  void Shutdown();

  LifecycleState state() const;
  const ComponentContext& context() const { return context_; }
  const std::string& name() const { return context_.name; }
  // The context's clock: steady in real time, simulated in lock-step.
  Time Now() const { return context_.loop->clock().Now(); }
  Logger& logger() { return logger_; }

  const std::vector<ParameterSpec>& parameter_specs() const { return parameter_specs_; }
  const std::vector<detail::PortBase*>& ports() const { return ports_; }
  ComponentHealthCounters health() const;
  std::vector<Fault> faults() const;
  std::vector<EventCount> event_counts() const;

 protected:
  // Hooks for the concrete component; called under the component's mutex.
  virtual Status OnConfigure() { return {}; }
  virtual Status OnActivate() { return {}; }
  virtual Status OnDeactivate() { return {}; }
  virtual void OnShutdown() {}

  // A fault stays on the health topic until cleared; reporting one publishes health at once.
  void ReportFault(std::uint32_t code, std::string message);
  void ClearFault(std::uint32_t code);
  // A count of an event the component keeps (at most 8 names reach the health topic); a change
  // publishes health at once, so count rare events only (entries into a safe state, not frames).
  void SetEventCount(std::string_view name, std::uint64_t count);
  // Seeded from the context, so lock-step runs repeat.
  std::mt19937_64& random() { return random_; }

 private:
  friend class detail::PortBase;
  friend class detail::TimerBase;
  template <class T>
  friend class Input;
  template <class T>
  friend class Output;
  template <class T>
  friend class Parameter;
  friend class HealthReporter;

  void AddPort(detail::PortBase* port) { ports_.push_back(port); }
  void AddTimer(detail::TimerBase* timer) { timers_.push_back(timer); }
  using ParameterSetter = void (*)(void* parameter, const ParameterValue& value);
  void AddParameter(ParameterSpec spec, void* parameter, ParameterSetter setter);
  std::string TopicName(const std::string& declared) const;
  bool active_locked() const { return state_ == LifecycleState::kActive; }
  void CountDeadlineMiss() { ++counters_.deadline_misses; }
  void CountLivelinessLost() { ++counters_.liveliness_lost; }
  void CountTimerOverrun() { ++counters_.timer_overruns; }
  // True for a sample keyed to the door this component serves (or to any door, when it serves
  // none). Counts the others as the event `foreign_door_samples` and logs the first per topic.
  bool AcceptsDoorLocked(std::string_view door, const std::string& topic);
  void UnbindPorts();
  bool StoreEventCount(std::string_view name, std::uint64_t count);  // true when it changed

  ComponentContext context_;
  Logger logger_;
  mutable ComponentMutex mutex_;
  LifecycleState state_ = LifecycleState::kUnconfigured;
  std::vector<detail::PortBase*> ports_;
  std::vector<detail::TimerBase*> timers_;
  struct ParameterSlot {
    void* parameter;
    ParameterSetter setter;
  };
  std::vector<ParameterSpec> parameter_specs_;
  std::vector<ParameterSlot> parameter_slots_;
  ComponentHealthCounters counters_;
  std::vector<Fault> faults_;
  std::vector<EventCount> event_counts_;
  std::uint64_t foreign_door_samples_ = 0;
  std::vector<std::string> topics_with_foreign_doors_;
  std::mt19937_64 random_;
  std::unique_ptr<HealthReporter> health_;
};

}  // namespace activedoor::runtime

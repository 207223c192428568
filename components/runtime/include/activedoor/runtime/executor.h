// Hosts several components in one process on one event loop and one transport, and drives
// their lifecycle together. Timers run on the loop's thread; reader callbacks of a transport
// that calls its listeners on its own threads (Fast DDS) run there too, or on the transport's
// thread where that can take the component's mutex without waiting (loop_delivery.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "activedoor/runtime/component.h"

namespace activedoor::runtime {

class Executor {
 public:
  Executor(EventLoop& loop, Transport& transport, QosTable qos, std::string ecu);
  ~Executor();  // shuts every component down before destroying it
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // The context a component of this executor is constructed with.
  ComponentContext MakeContext(std::string name, std::string door,
                               std::map<std::string, std::string> remap = {},
                               std::uint64_t seed = 0) const;
  // Takes the component and configures it; the error names the component.
  Status Add(std::unique_ptr<Component> component, const ParameterMap& parameters = {});
  Status ActivateAll();
  void DeactivateAll();
  void ShutdownAll();

  Component* Find(const std::string& name) const;
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  EventLoop& loop() { return loop_; }

 private:
  EventLoop& loop_;
  std::unique_ptr<Transport> loop_delivery_;  // set when the transport needs one
  Transport& transport_;                      // what components use: loop_delivery_ or given
  QosTable qos_;
  std::string ecu_;
  std::vector<std::unique_ptr<Component>> components_;
};

}  // namespace activedoor::runtime

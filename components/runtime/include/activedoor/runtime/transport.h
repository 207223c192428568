// The binding interface: what a transport (Fast DDS, in-process lock-step, later Cyclone DDS)
// offers the runtime. Components never see it; their ports use it. Samples cross it as
// type-erased pointers described by a TopicType.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/qos.h"
#include "activedoor/runtime/result.h"
#include "activedoor/runtime/topic_type.h"

namespace activedoor::runtime {

struct TopicSpec {
  std::string topic;  // e.g. "sensor_frame"
  const TopicType* type = nullptr;
  QosProfile qos;
  std::string owner;  // "<ecu>/<component>", shown by `activedoor topic info`
  // A reader's door: samples keyed to another door neither reach the listener's deadline watch
  // nor keep it from missing. Empty: every door (tools, writers).
  std::string door;
};

// Receives what a reader sees. Called on the transport's threads (lock-step: the loop thread;
// see Transport::calls_listeners_on_own_threads); `sample` is valid only during the call.
class ReaderListener {
 public:
  virtual void OnSample(const void* sample) = 0;
  // The same, with the time the writer stamped it with on its clock (the DDS source
  // timestamp), for bindings that carry one. A shared simulated clock needs it.
  virtual void OnSampleAt(const void* sample, Time /*written*/) { OnSample(sample); }
  // Runs OnSampleAt now if that needs no waiting for a lock; false, having done nothing, if it
  // would (the caller then delivers the sample later, on the loop).
  virtual bool TryOnSampleAt(const void* /*sample*/, Time /*written*/) { return false; }
  // No sample arrived within the requested deadline; `total` counts misses so far.
  virtual void OnDeadlineMissed(std::uint32_t total) = 0;
  // The number of live matched writers changed; `lost` is true when one lost liveliness.
  virtual void OnLivelinessChanged(int alive_writers, bool lost) = 0;

 protected:
  ~ReaderListener() = default;
};

class WriterPort {
 public:
  virtual ~WriterPort() = default;
  virtual Status Write(const void* sample) = 0;
};

// Destroying a reader stops its callbacks: none runs after the destructor returns.
class ReaderPort {
 public:
  virtual ~ReaderPort() = default;
};

// One endpoint of a transport and how many peers it has matched so far: what a process tells
// the world before a simulated clock starts, so that no sample of time 0 is lost to discovery.
struct EndpointMatch {
  std::string topic;
  bool is_reader = false;
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int matched = 0;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual std::string_view name() const = 0;
  virtual Expected<std::unique_ptr<WriterPort>> CreateWriter(const TopicSpec& spec) = 0;
  virtual Expected<std::unique_ptr<ReaderPort>> CreateReader(const TopicSpec& spec,
                                                             ReaderListener& listener) = 0;
  // Every endpoint the transport has created; empty where matching is immediate (lock-step).
  virtual std::vector<EndpointMatch> Endpoints() const { return {}; }
  // True when listeners run on the transport's own threads (and possibly inside Write, on the
  // writer's thread), not on the event loop: the executor then puts a LoopDeliveryTransport
  // (loop_delivery.h) between it and the components.
  virtual bool calls_listeners_on_own_threads() const { return false; }
};

}  // namespace activedoor::runtime

// Moves a transport's reader callbacks onto the event loop that owns the components. A binding
// such as Fast DDS calls its listeners on its own threads, and with intraprocess delivery on the
// writer's thread, inside Write, while the writing component holds its mutex. A listener that
// took the reading component's mutex there could deadlock two components of one process (each
// publishing to the other under its own mutex) or one component reading its own topic. So the
// listener here never waits for a component's mutex: it copies the sample and posts it to the
// loop, whose thread takes the mutex and runs the callback, as it does for timers. Only when
// the mutex can be had at once (ReaderListener::TryOnSampleAt, ComponentMutex::try_lock) by a
// thread that holds no component mutex does the callback run on the transport's thread,
// sparing the sample the loop's wake-up.
//
// Order: the callbacks of one reader keep their order (one transport thread calls a reader's
// listener at a time, a sample runs at once only while none of the reader's is queued, and the
// loop runs tasks due at the same time in the order they came).
#pragma once

#include <memory>

#include "activedoor/runtime/event_loop.h"
#include "activedoor/runtime/transport.h"

namespace activedoor::runtime {

class LoopDeliveryTransport final : public Transport {
 public:
  LoopDeliveryTransport(Transport& inner, EventLoop& loop) : inner_(inner), loop_(loop) {}

  std::string_view name() const override { return inner_.name(); }
  Expected<std::unique_ptr<WriterPort>> CreateWriter(const TopicSpec& spec) override {
    return inner_.CreateWriter(spec);
  }
  // The reader's destructor waits for a delivery the loop is running (its listener is then
  // gone for good), so do not destroy it from inside that reader's own callback.
  Expected<std::unique_ptr<ReaderPort>> CreateReader(const TopicSpec& spec,
                                                     ReaderListener& listener) override;
  std::vector<EndpointMatch> Endpoints() const override { return inner_.Endpoints(); }
  bool calls_listeners_on_own_threads() const override { return false; }

 private:
  Transport& inner_;
  EventLoop& loop_;
};

}  // namespace activedoor::runtime

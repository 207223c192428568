// The real-time event loop: runs timers, deferred tasks and, posted by the executor, the reader
// callbacks of the Fast DDS binding on one thread against the steady clock (loop_delivery.h).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>

#include "activedoor/runtime/event_loop.h"
#include "activedoor/runtime/task_queue.h"

namespace activedoor::runtime {

class RealtimeLoop final : public EventLoop {
 public:
  const Clock& clock() const override { return clock_; }
  TaskId ScheduleAt(Time when, std::function<void()> task) override;
  void Cancel(TaskId id) override;

  // Runs tasks on the calling thread until Stop() is called (from any thread) or `limit`
  // has passed (Duration::max(): no limit).
  void Run(Duration limit = Duration::max());
  void Stop();

 private:
  SteadyClock clock_;
  std::mutex mutex_;
  std::condition_variable wake_;
  TaskQueue tasks_;
  bool stop_ = false;
};

}  // namespace activedoor::runtime

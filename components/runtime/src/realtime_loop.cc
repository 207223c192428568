#include "activedoor/runtime/realtime_loop.h"

#include <chrono>

namespace activedoor::runtime {

EventLoop::TaskId RealtimeLoop::ScheduleAt(Time when, std::function<void()> task) {
  std::lock_guard lock(mutex_);
  const auto due = tasks_.next_due();
  const TaskId id = tasks_.Add(when, std::move(task));
  if (!due || when < *due) wake_.notify_one();  // the loop may sleep past the new task
  return id;
}

void RealtimeLoop::Cancel(TaskId id) {
  std::lock_guard lock(mutex_);
  tasks_.Cancel(id);
}

void RealtimeLoop::Stop() {
  std::lock_guard lock(mutex_);
  stop_ = true;
  wake_.notify_one();
}

void RealtimeLoop::Run(Duration limit) {
  using SteadyTime = std::chrono::steady_clock::time_point;
  const Time start = clock_.Now();
  const Time end = limit == Duration::max() ? Time::max() : start + limit;
  std::unique_lock lock(mutex_);
  stop_ = false;
  while (!stop_) {
    const Time now = clock_.Now();
    if (now >= end) break;
    auto task = tasks_.PopDue(now);
    if (!task) {
      const auto due = tasks_.next_due();
      const Time until = due ? std::min(end, *due) : end;
      if (until == Time::max()) wake_.wait(lock);
      else wake_.wait_until(lock, SteadyTime(until));
      continue;
    }
    lock.unlock();  // tasks take component mutexes and may schedule more tasks
    task->run();
    lock.lock();
  }
}

}  // namespace activedoor::runtime

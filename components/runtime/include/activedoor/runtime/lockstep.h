// The in-process lock-step binding: an event loop on a simulated clock and a transport that
// delivers samples through it. Everything runs on the caller's thread, in a fixed order (by
// time, then by the order events were scheduled), so the same inputs and seed give the same
// outputs, bit for bit, and a run goes as fast as the CPU allows.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/event_loop.h"
#include "activedoor/runtime/task_queue.h"
#include "activedoor/runtime/transport.h"

namespace activedoor::runtime {

class LockstepLoop final : public EventLoop {
 public:
  const Clock& clock() const override { return clock_; }
  TaskId ScheduleAt(Time when, std::function<void()> task) override;
  void Cancel(TaskId id) override;

  // Runs every task due up to and including `end`, advancing the clock to each task's time,
  // then leaves the clock at `end`.
  void RunUntil(Time end);
  void RunFor(Duration d) { RunUntil(clock_.Now() + d); }
  std::uint64_t tasks_run() const { return tasks_run_; }

 private:
  SimulatedClock clock_;
  TaskQueue tasks_;
  std::uint64_t tasks_run_ = 0;
};

class LockstepTransport final : public Transport {
 public:
  explicit LockstepTransport(LockstepLoop& loop);
  ~LockstepTransport() override;

  std::string_view name() const override { return "lockstep"; }
  Expected<std::unique_ptr<WriterPort>> CreateWriter(const TopicSpec& spec) override;
  Expected<std::unique_ptr<ReaderPort>> CreateReader(const TopicSpec& spec,
                                                     ReaderListener& listener) override;

  // Sees every sample written, in order, before delivery (recording, determinism checks).
  using Tap = std::function<void(const TopicSpec& writer, const void* sample)>;
  void set_tap(Tap tap) { tap_ = std::move(tap); }

  // Fault injection: the writers of `owner` ("<ecu>/<component>") stop sending, as if the
  // process had died; their readers see liveliness lost one lease duration later.
  void Silence(const std::string& owner);

 private:
  class Writer;
  class Reader;
  struct SampleDeleter {
    const TopicType* type;
    void operator()(void* s) const { type->destroy(s); }
  };
  using Sample = std::unique_ptr<void, SampleDeleter>;
  struct ReaderState;
  struct WriterState;

  Status CheckType(const TopicSpec& spec);
  void Write(WriterState& writer, const void* sample);
  void RemoveWriter(int id);
  void RemoveReader(int id);
  void Deliver(int reader_id, const std::shared_ptr<void>& sample);
  void NotifyLiveliness(int reader_id, int delta, bool lost);
  void ScheduleDeadlineCheck(ReaderState& reader);
  static bool Matches(const WriterState& w, const ReaderState& r);

  LockstepLoop& loop_;
  Tap tap_;
  int next_id_ = 1;
  std::map<std::string, const TopicType*> topic_types_;
  std::map<int, std::unique_ptr<WriterState>> writers_;
  std::map<int, std::unique_ptr<ReaderState>> readers_;
};

}  // namespace activedoor::runtime

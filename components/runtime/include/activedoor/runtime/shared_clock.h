// A simulated clock shared by several processes over a real transport, as a simulator's
// synchronous mode: one process leads (the world), the others follow (the ECUs), and time
// advances only when every process has finished the current instant.
//
// Each process runs its components on a SharedClockLoop behind a ClockedTransport. The
// transport's threads never enter a component: a received sample is copied and posted to the
// loop's inbox with the instant it was written at (the DDS source timestamp, which the binding
// takes from the shared clock), and the loop delivers it on its own thread. The clock's
// messages (ClockTick, ClockReport; clock_sync.h) arrive through the same inbox. Why a run
// repeats exactly:
//   * At instant t a process delivers what was written before t, nothing written at t or later
//     (a quicker process may already have sent its samples of t).
//   * Everything written before t has arrived when tick(t) has: a writer sends its samples
//     before it reports the instant done, the leader sends tick(t) only after every report,
//     and one participant's packets are read on one thread, in order.
//   * What is delivered at one instant is sorted by topic (arrival order between processes
//     varies; one writer's samples keep their order), before that instant's timers run.
// This needs one in-order path per participant: UDP without shared memory or data sharing,
// as the Fast DDS binding configures it whenever FastDdsOptions::source_clock is set. DDS deadlines
// and liveliness leases run on the wall clock, so the transport turns them off; a lost process
// stops the clock instead.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/event_loop.h"
#include "activedoor/runtime/task_queue.h"
#include "activedoor/runtime/transport.h"

namespace activedoor::runtime {

class SharedClockLoop final : public EventLoop {
 public:
  const Clock& clock() const override { return clock_; }
  TaskId ScheduleAt(Time when, std::function<void()> task) override;
  void Cancel(TaskId id) override;

  // From any thread: a received sample of `topic`, written at `written` on the shared clock,
  // delivered on the loop thread at the first RunInstant later than that.
  void PostDelivery(std::string topic, Time written, std::function<void()> deliver);
  // From any thread: a message of the clock protocol, handled by NextClockMessage.
  void PostClockMessage(std::function<void()> handle);

  // Loop thread. Waits up to `wall_timeout` for the next clock message; moves the deliveries
  // queued before it to the pending batch and runs its handler. False on time-out.
  bool NextClockMessage(std::chrono::milliseconds wall_timeout);
  // Loop thread. Advances the clock to `t` (never back), delivers the pending batch, then runs
  // every task due at or before `t` (including ones the deliveries schedule).
  void RunInstant(Time t);
  // The time of the next task, if any.
  std::optional<Time> next_due() const;

 private:
  struct Entry {
    std::string topic;  // empty for a clock message
    Time written;
    std::function<void()> run;
  };

  SimulatedClock clock_;
  mutable std::mutex mutex_;  // guards tasks_ and inbox_
  std::condition_variable inbox_ready_;
  TaskQueue tasks_;
  std::deque<Entry> inbox_;
  std::deque<Entry> pending_;  // loop thread only
};

// Wraps a transport for a SharedClockLoop: deliveries go through the loop's inbox; deadlines
// and liveliness leases are off.
class ClockedTransport final : public Transport {
 public:
  ClockedTransport(Transport& inner, SharedClockLoop& loop) : inner_(inner), loop_(loop) {}

  std::string_view name() const override { return inner_.name(); }
  Expected<std::unique_ptr<WriterPort>> CreateWriter(const TopicSpec& spec) override;
  Expected<std::unique_ptr<ReaderPort>> CreateReader(const TopicSpec& spec,
                                                     ReaderListener& listener) override;
  std::vector<EndpointMatch> Endpoints() const override { return inner_.Endpoints(); }

 private:
  Transport& inner_;
  SharedClockLoop& loop_;
};

}  // namespace activedoor::runtime

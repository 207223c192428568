#include "activedoor/runtime/shared_clock.h"

#include <algorithm>
#include <memory>

#include "activedoor/runtime/sample_copy.h"

namespace activedoor::runtime {

EventLoop::TaskId SharedClockLoop::ScheduleAt(Time when, std::function<void()> task) {
  std::lock_guard lock(mutex_);
  return tasks_.Add(std::max(when, clock_.Now()), std::move(task));
}

void SharedClockLoop::Cancel(TaskId id) {
  std::lock_guard lock(mutex_);
  tasks_.Cancel(id);
}

void SharedClockLoop::PostDelivery(std::string topic, Time written, std::function<void()> deliver) {
  std::lock_guard lock(mutex_);
  inbox_.push_back({std::move(topic), written, std::move(deliver)});
}

void SharedClockLoop::PostClockMessage(std::function<void()> handle) {
  {
    std::lock_guard lock(mutex_);
    inbox_.push_back({"", Time::min(), std::move(handle)});
  }
  inbox_ready_.notify_one();
}

bool SharedClockLoop::NextClockMessage(std::chrono::milliseconds wall_timeout) {
  std::function<void()> handle;
  {
    std::unique_lock lock(mutex_);
    const auto until = std::chrono::steady_clock::now() + wall_timeout;
    while (true) {
      while (!inbox_.empty() && !inbox_.front().topic.empty()) {
        pending_.push_back(std::move(inbox_.front()));
        inbox_.pop_front();
      }
      if (!inbox_.empty()) break;
      if (inbox_ready_.wait_until(lock, until) == std::cv_status::timeout && inbox_.empty()) {
        return false;
      }
    }
    handle = std::move(inbox_.front().run);
    inbox_.pop_front();
  }
  handle();
  return true;
}

void SharedClockLoop::RunInstant(Time t) {
  clock_.AdvanceTo(std::max(t, clock_.Now()));
  // A sample written at this instant by a process that got its tick first waits for the next.
  std::deque<Entry> now;
  std::deque<Entry> later;
  for (Entry& e : pending_) (e.written < clock_.Now() ? now : later).push_back(std::move(e));
  pending_ = std::move(later);
  std::stable_sort(now.begin(), now.end(),
                   [](const Entry& a, const Entry& b) { return a.topic < b.topic; });
  for (Entry& e : now) e.run();
  while (true) {
    std::optional<TaskQueue::Task> task;
    {
      std::lock_guard lock(mutex_);
      task = tasks_.PopDue(clock_.Now());
    }
    if (!task) break;
    task->run();
  }
}

std::optional<Time> SharedClockLoop::next_due() const {
  std::lock_guard lock(mutex_);
  return tasks_.next_due();
}

namespace {

// Deadlines and liveliness leases are wall-clock promises a simulated run cannot keep.
TopicSpec WithoutWallClockQos(TopicSpec spec) {
  spec.qos.deadline = Duration{0};
  spec.qos.liveliness_lease = Duration{0};
  return spec;
}

// Copies what the inner reader sees and posts it to the loop. Deliveries still in the inbox
// when the reader goes away find `target` empty (both run on the loop thread).
class PostingReader final : public ReaderPort, private ReaderListener {
 public:
  PostingReader(const TopicSpec& spec, ReaderListener& listener, SharedClockLoop& loop)
      : spec_(spec), target_(std::make_shared<ReaderListener*>(&listener)), loop_(loop) {}
  ~PostingReader() override {
    inner_.reset();  // no transport callback after this
    *target_ = nullptr;
  }

  Status Bind(Transport& inner) {
    auto reader = inner.CreateReader(spec_, *this);
    if (!reader) return Error{reader.message()};
    inner_ = std::move(*reader);
    return {};
  }

 private:
  void OnSample(const void* sample) override { OnSampleAt(sample, Time::min()); }
  void OnSampleAt(const void* sample, Time written) override {
    std::shared_ptr<void> copy = CopySample(*spec_.type, sample);
    loop_.PostDelivery(spec_.topic, written, [target = target_, copy] {
      if (*target) (*target)->OnSample(copy.get());
    });
  }
  void OnDeadlineMissed(std::uint32_t) override {}  // deadlines are off in this mode
  void OnLivelinessChanged(int alive_writers, bool lost) override {
    loop_.PostDelivery(spec_.topic, Time::min(), [target = target_, alive_writers, lost] {
      if (*target) (*target)->OnLivelinessChanged(alive_writers, lost);
    });
  }

  TopicSpec spec_;
  std::shared_ptr<ReaderListener*> target_;
  SharedClockLoop& loop_;
  std::unique_ptr<ReaderPort> inner_;
};

}  // namespace

Expected<std::unique_ptr<WriterPort>> ClockedTransport::CreateWriter(const TopicSpec& spec) {
  return inner_.CreateWriter(WithoutWallClockQos(spec));
}

Expected<std::unique_ptr<ReaderPort>> ClockedTransport::CreateReader(const TopicSpec& spec,
                                                                     ReaderListener& listener) {
  auto reader = std::make_unique<PostingReader>(WithoutWallClockQos(spec), listener, loop_);
  if (Status s = reader->Bind(inner_); !s) return Error{s.message()};
  return std::unique_ptr<ReaderPort>(std::move(reader));
}

}  // namespace activedoor::runtime

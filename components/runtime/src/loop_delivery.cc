#include "activedoor/runtime/loop_delivery.h"

#include <atomic>
#include <mutex>

#include "activedoor/runtime/sample_copy.h"

namespace activedoor::runtime {
namespace {

// Where a reader's posted callbacks go. The reader clears `listener` when it goes away; a
// delivery holds `mutex` while it runs, so the reader's destructor waits for one in progress.
// `posted` counts the reader's callbacks on the loop not yet run: while there are any, a new
// sample must queue behind them to keep the reader's order.
struct Target {
  std::mutex mutex;
  ReaderListener* listener = nullptr;
  std::atomic<int> posted = 0;

  template <class F>
  void Deliver(F f) {
    std::lock_guard lock(mutex);
    if (listener != nullptr) f(*listener);
    posted.fetch_sub(1, std::memory_order_release);
  }
};

class PostingReader final : public ReaderPort, private ReaderListener {
 public:
  PostingReader(const TopicSpec& spec, ReaderListener& listener, EventLoop& loop)
      : type_(*spec.type), listener_(listener), target_(std::make_shared<Target>()), loop_(loop) {
    target_->listener = &listener;
  }
  ~PostingReader() override {
    inner_.reset();  // no transport callback after this
    std::lock_guard lock(target_->mutex);
    target_->listener = nullptr;
  }

  Status Bind(Transport& inner, const TopicSpec& spec) {
    auto reader = inner.CreateReader(spec, *this);
    if (!reader) return Error{reader.message()};
    inner_ = std::move(*reader);
    return {};
  }

 private:
  // Transport threads: nothing here waits for a lock a component holds (the loop's own mutex
  // only). The one shortcut: where nothing of this reader is queued and its component's mutex
  // is free (and this thread holds none, so not inside a Write of a component), the callback
  // runs here at once, which spares a sample the loop's wake-up (tens of microseconds).
  void OnSample(const void* sample) override { OnSampleAt(sample, Time::min()); }
  void OnSampleAt(const void* sample, Time written) override {
    if (target_->posted.load(std::memory_order_acquire) == 0 &&
        listener_.TryOnSampleAt(sample, written)) {
      return;
    }
    std::shared_ptr<void> copy = CopySample(type_, sample);
    Post([copy, written](ReaderListener& l) { l.OnSampleAt(copy.get(), written); });
  }
  void OnDeadlineMissed(std::uint32_t total) override {
    Post([total](ReaderListener& l) { l.OnDeadlineMissed(total); });
  }
  void OnLivelinessChanged(int alive_writers, bool lost) override {
    Post([alive_writers, lost](ReaderListener& l) { l.OnLivelinessChanged(alive_writers, lost); });
  }

  template <class F>
  void Post(F f) {
    target_->posted.fetch_add(1, std::memory_order_relaxed);
    loop_.ScheduleAt(loop_.clock().Now(),
                     [target = target_, f = std::move(f)] { target->Deliver(f); });
  }

  const TopicType& type_;
  ReaderListener& listener_;  // valid while inner_ calls back (the destructor resets it first)
  std::shared_ptr<Target> target_;
  EventLoop& loop_;
  std::unique_ptr<ReaderPort> inner_;
};

}  // namespace

Expected<std::unique_ptr<ReaderPort>> LoopDeliveryTransport::CreateReader(
    const TopicSpec& spec, ReaderListener& listener) {
  auto reader = std::make_unique<PostingReader>(spec, listener, loop_);
  if (Status s = reader->Bind(inner_, spec); !s) return Error{s.message()};
  return std::unique_ptr<ReaderPort>(std::move(reader));
}

}  // namespace activedoor::runtime

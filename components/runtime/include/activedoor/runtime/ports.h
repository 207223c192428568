// What a component declares as members: Input<T>, Output<T>, Timer and Parameter<T>.
//
//   class Estimator final : public Component {
//     Parameter<double> cutoff_{*this, {.name = "cutoff", .unit = "Hz", .default_value = 20.0,
//                                       .min = 1.0, .max = 200.0, .description = "..."}};
//     Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
//                                     [this](const msg::SensorFrame& f) { OnFrame(f); }};
//     Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
//     Timer tick_{*this, "tick", std::chrono::milliseconds(1), [this] { Step(); }};
//   };
//
// The QoS class names a profile of the deployment's QoS table (control, command, state,
// diagnostics, or one of the deployment's own).
#pragma once

#include <functional>
#include <memory>
#include <utility>

#include "activedoor/runtime/component.h"
#include "activedoor/runtime/topic_type.h"

namespace activedoor::runtime {

template <class T>
class Input final : public detail::PortBase, private ReaderListener {
 public:
  using Callback = std::function<void(const T&)>;

  Input(Component& owner, std::string topic, std::string qos_class, Callback on_sample = {})
      : PortBase(owner, std::move(topic), std::move(qos_class), true),
        on_sample_(std::move(on_sample)) {}

  // The newest sample, or nullptr before the first one.
  const T* latest() const { return has_sample_ ? &latest_ : nullptr; }
  // When the newest sample arrived, on the component's clock.
  Time received_at() const { return received_at_; }
  std::uint32_t deadline_misses() const { return deadline_misses_; }
  int alive_writers() const { return alive_writers_; }

  // Called (while Active, under the component's mutex) when no sample came within the QoS
  // deadline (watched per door once a first sample came), or when a matched writer lost
  // liveliness (crashed, unplugged) or the last writer left.
  void set_on_deadline_missed(std::function<void()> f) { on_deadline_missed_ = std::move(f); }
  void set_on_writer_lost(std::function<void()> f) { on_writer_lost_ = std::move(f); }

  const TopicType& type() const override { return TopicTypeOf<T>(); }

 private:
  Status Bind(const TopicSpec& spec) override {
    auto reader = owner_.context().transport->CreateReader(spec, *this);
    if (!reader) return reader.status();
    reader_ = std::move(*reader);
    return {};
  }
  void Unbind() override { reader_.reset(); }

  void OnSample(const void* sample) override {
    std::lock_guard lock(owner_.mutex_);
    TakeLocked(sample);
  }
  bool TryOnSampleAt(const void* sample, Time /*written*/) override {
    std::unique_lock lock(owner_.mutex_, std::try_to_lock);
    if (!lock) return false;
    TakeLocked(sample);
    return true;
  }
  void TakeLocked(const void* sample) {
    const T& s = *static_cast<const T*>(sample);
    // One topic carries every door of the vehicle: a sample keyed to another door is not for
    // this component, whoever wrote it.
    if (!owner_.AcceptsDoorLocked(s.header().door().c_str(), declared_topic())) return;
    latest_ = s;
    has_sample_ = true;
    received_at_ = owner_.Now();
    if (owner_.active_locked() && on_sample_) on_sample_(latest_);
  }
  void OnDeadlineMissed(std::uint32_t total) override {
    std::lock_guard lock(owner_.mutex_);
    deadline_misses_ = total;
    owner_.CountDeadlineMiss();
    if (owner_.active_locked() && on_deadline_missed_) on_deadline_missed_();
  }
  void OnLivelinessChanged(int alive_writers, bool lost) override {
    std::lock_guard lock(owner_.mutex_);
    const bool last_one_gone = alive_writers == 0 && alive_writers_ > 0;
    alive_writers_ = alive_writers;
    if (lost) owner_.CountLivelinessLost();
    // A writer that left in good order is not "lost" to DDS, but the input is gone all the same.
    if ((lost || last_one_gone) && owner_.active_locked() && on_writer_lost_) on_writer_lost_();
  }

  Callback on_sample_;
  std::function<void()> on_deadline_missed_;
  std::function<void()> on_writer_lost_;
  std::unique_ptr<ReaderPort> reader_;
  T latest_{};
  bool has_sample_ = false;
  Time received_at_{0};
  std::uint32_t deadline_misses_ = 0;
  int alive_writers_ = 0;
};

template <class T>
class Output final : public detail::PortBase {
 public:
  Output(Component& owner, std::string topic, std::string qos_class)
      : PortBase(owner, std::move(topic), std::move(qos_class), false) {}

  // Fills the header (door, stamp = now, sequence number) and writes the sample. Call it from
  // the component's callbacks. Not sent, with an error naming why: while the component is not
  // Active, or when a sequence or string exceeds its IDL bound.
  Status Publish(T& sample) {
    if (!owner_.active_locked()) {
      return Error{owner_.name() + ": publish on '" + declared_topic() + "' while not active"};
    }
    auto& header = sample.header();
    header.door(owner_.context().door);
    header.stamp_ns(static_cast<unsigned long long>(owner_.Now().count()));
    std::string violation;
    if (!type().within_bounds(&sample, &violation)) {
      return Error{owner_.name() + ": sample for '" + declared_topic() +
                   "' not sent: " + violation};
    }
    header.sequence_number(++sequence_number_);
    return writer_->Write(&sample);
  }
  std::uint32_t published() const { return sequence_number_; }

  const TopicType& type() const override { return TopicTypeOf<T>(); }

 private:
  Status Bind(const TopicSpec& spec) override {
    auto writer = owner_.context().transport->CreateWriter(spec);
    if (!writer) return writer.status();
    writer_ = std::move(*writer);
    return {};
  }
  void Unbind() override { writer_.reset(); }

  std::unique_ptr<WriterPort> writer_;
  std::uint32_t sequence_number_ = 0;
};

namespace detail {

class TimerBase {
 public:
  TimerBase(Component& owner, std::string name, Duration period);
  virtual ~TimerBase();
  TimerBase(const TimerBase&) = delete;
  TimerBase& operator=(const TimerBase&) = delete;

  const std::string& name() const { return name_; }
  Duration period() const { return period_; }
  // Takes effect at the next activation; call it from OnConfigure.
  void set_period(Duration period) { period_ = period; }

 protected:
  virtual void Tick() = 0;

 private:
  friend class activedoor::runtime::Component;
  void Start();  // under the owner's mutex
  void Stop();   // under the owner's mutex
  void Schedule(Time when, std::uint64_t generation);

  Component& owner_;
  std::string name_;
  Duration period_;
  std::uint64_t generation_ = 0;
  EventLoop::TaskId task_ = 0;
};

}  // namespace detail

// A periodic callback on the component's clock; ticks only while the component is Active.
// Ticks keep their phase (next = previous + period); a tick later than one whole period is
// counted as an overrun on the health topic and the timer resumes from now.
class Timer final : public detail::TimerBase {
 public:
  Timer(Component& owner, std::string name, Duration period, std::function<void()> on_tick)
      : TimerBase(owner, std::move(name), period), on_tick_(std::move(on_tick)) {}

 private:
  void Tick() override { on_tick_(); }
  std::function<void()> on_tick_;
};

// A declared parameter; `spec.default_value` must hold a T (bool, std::int64_t, double or
// std::string). The value is set on configure from the deployment, validated against the spec.
template <class T>
class Parameter final {
 public:
  Parameter(Component& owner, ParameterSpec spec) : value_(std::get<T>(spec.default_value)) {
    owner.AddParameter(std::move(spec), this, &Parameter::Set);
  }
  const T& value() const { return value_; }
  operator const T&() const { return value_; }  // NOLINT: reads like the value it holds

 private:
  static void Set(void* self, const ParameterValue& v) {
    static_cast<Parameter*>(self)->value_ = std::get<T>(v);
  }
  T value_;
};

}  // namespace activedoor::runtime

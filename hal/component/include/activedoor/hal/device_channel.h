// One received device message of the hal: its receiver (E2E check and freshness), its codec,
// its fault code and what the hal does with a decoded frame. The hal keeps a table of them and
// runs every one the same way; a new device is a new row.
//
// Receive path, per frame of the channel's id: shape first (the CAN / CAN FD format and the
// length the database declares; a wrong one is an E2E error and the bytes are not read), then
// the E2E check, then decoding of a released frame. A frame that fails any step invalidates
// every signal it carries (usable() drops, the value falls back to the channel's `invalid`)
// until the next frame decodes. Rejections are logged once per cause and then at most once per
// second with a count (reject_log.h); the fault is reported once per run of a cause.
//
// Fault bookkeeping, once per cycle (Watch): the fault is reported when the message stops being
// valid (E2E state left VALID, or no fresh frame within the timeout) after it was valid once,
// or when it never became valid within the start-up grace (unless the device is optional), and
// cleared with the first valid frame. The text names the message, why, and the effect.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/hal/health_sink.h"

namespace activedoor::hal {

struct ChannelSpec {
  std::uint32_t fault_code = 0;
  bool required = true;  // false: no fault while it never was valid (optional device)
  std::string effect{};  // appended to the fault text, e.g. "; drives in safe state"
  // Stale after timeout_ns (> 0; at least the message's cycle time, else a configure error
  // naming `timeout_parameter`), or else after timeout_cycles of the message's cycle time.
  std::int64_t timeout_ns = 0;
  int timeout_cycles = 3;
  const char* timeout_parameter = "sensor_timeout";
};

class DeviceChannel {
 public:
  virtual ~DeviceChannel() = default;
  DeviceChannel(const DeviceChannel&) = delete;
  DeviceChannel& operator=(const DeviceChannel&) = delete;

  bool Matches(const can::Frame& frame) const {
    return frame.id == message().id && frame.extended == message().extended;
  }
  // One frame of this channel's id (see the receive path above).
  void Receive(const can::Frame& frame, std::int64_t now_ns, HealthSink& health);
  // Once per cycle: the timeout of a silent sender, the fault bookkeeping, then OnCycle.
  void Watch(std::int64_t now_ns, std::int64_t activated_ns, HealthSink& health);

  // E2E VALID and fresh.
  bool valid(std::int64_t now_ns) const { return rx_.valid(now_ns); }
  // valid, and its last released frame decoded: its signals may be used.
  bool usable(std::int64_t now_ns) const { return valid(now_ns) && decoded_; }
  bool ever_valid() const { return ever_valid_; }
  // The cause of the current run of rejected frames ("" if none) and its first detail (which
  // names the database by its file name, to fit a health message).
  const std::string& reject_cause() const { return reject_cause_; }
  const std::string& reject_detail() const { return reject_detail_; }
  const can::Message& message() const { return rx_.message(); }

 protected:
  DeviceChannel(devices::ProtectedReceiver rx, ChannelSpec spec)
      : rx_(std::move(rx)), spec_(std::move(spec)) {}
  // Decodes a released frame into the channel's value.
  virtual can::Status Decode(const can::Frame& frame) = 0;
  // The frame decoded / did not: what the hal does with it.
  virtual void OnDecoded(std::int64_t now_ns) = 0;
  virtual void OnUndecodable(std::int64_t now_ns) = 0;
  virtual void OnCycle(std::int64_t now_ns) = 0;

 private:
  void Rejected(const std::string& cause, const std::string& detail, std::int64_t now_ns,
                HealthSink& health);
  std::string WhyInvalid(std::int64_t grace_ns) const;

  devices::ProtectedReceiver rx_;
  ChannelSpec spec_;
  bool faulted_ = false;
  bool ever_valid_ = false;
  bool decoded_ = false;
  can::E2eStatus last_bad_ = can::E2eStatus::kOk;
  can::E2eStatus reported_bad_ = can::E2eStatus::kOk;  // last_bad_ when the fault was reported
  std::string reject_cause_;
  std::string reject_detail_;
};

// A channel whose codec decodes into a `Value` (Codec::Decode(frame, Value&), message()).
template <class Codec, class Value>
class CodecChannel final : public DeviceChannel {
 public:
  struct Handlers {
    Value invalid{};  // the value after an undecodable frame: nothing in it may be used
    std::function<void(const Value&, std::int64_t)> decoded{};  // a frame decoded
    std::function<void(std::int64_t)> undecodable{};
    std::function<void(const CodecChannel&, std::int64_t)> cycle{};  // every cycle, after Watch
  };

  // Errors: the codec's, a receiver that cannot be made, a timeout below the cycle time.
  static can::Expected<std::unique_ptr<CodecChannel>> Create(can::Expected<Codec> codec,
                                                             ChannelSpec spec,
                                                             Handlers handlers = {});

  const Value& value() const { return value_; }
  const Codec& codec() const { return codec_; }

 private:
  CodecChannel(Codec codec, devices::ProtectedReceiver rx, ChannelSpec spec, Handlers handlers)
      : DeviceChannel(std::move(rx), std::move(spec)),
        codec_(std::move(codec)),
        handlers_(std::move(handlers)),
        value_(handlers_.invalid) {}
  can::Status Decode(const can::Frame& frame) override { return codec_.Decode(frame, value_); }
  void OnDecoded(std::int64_t now_ns) override {
    if (handlers_.decoded) handlers_.decoded(value_, now_ns);
  }
  void OnUndecodable(std::int64_t now_ns) override {
    value_ = handlers_.invalid;
    if (handlers_.undecodable) handlers_.undecodable(now_ns);
  }
  void OnCycle(std::int64_t now_ns) override {
    if (handlers_.cycle) handlers_.cycle(*this, now_ns);
  }

  Codec codec_;
  Handlers handlers_;
  Value value_;
};

// "Name (0x123)" of a message, for faults and log lines.
std::string Describe(const can::Message& message);

// The receiver of `message` as `spec` times it.
can::Expected<devices::ProtectedReceiver> MakeReceiver(const can::Message& message,
                                                       const ChannelSpec& spec);

template <class Codec, class Value>
can::Expected<std::unique_ptr<CodecChannel<Codec, Value>>> CodecChannel<Codec, Value>::Create(
    can::Expected<Codec> codec, ChannelSpec spec, Handlers handlers) {
  if (!codec) return can::Error{codec.message()};
  auto rx = MakeReceiver(codec->message(), spec);
  if (!rx) return can::Error{rx.message()};
  return std::unique_ptr<CodecChannel>(
      new CodecChannel(std::move(*codec), std::move(*rx), std::move(spec), std::move(handlers)));
}

// The table of a device component: every received message's channel, in the order they are
// watched.
class ChannelTable {
 public:
  // Adds a channel of `codec`'s message (Value: what the codec decodes into). When it cannot
  // be made: nullptr, and status() keeps the (first) error.
  template <class Value, class Codec>
  CodecChannel<Codec, Value>* Add(can::Expected<Codec> codec, ChannelSpec spec,
                                  typename CodecChannel<Codec, Value>::Handlers handlers = {}) {
    auto channel =
        CodecChannel<Codec, Value>::Create(std::move(codec), std::move(spec), std::move(handlers));
    if (!channel) {
      if (status_) status_ = can::Error{channel.message()};
      return nullptr;
    }
    channels_.push_back(std::move(*channel));
    return static_cast<CodecChannel<Codec, Value>*>(channels_.back().get());
  }
  // Ok, or the first error of Add (or Fail).
  const can::Status& status() const { return status_; }
  void Fail(const std::string& error) {
    if (status_) status_ = can::Error{error};
  }
  // The channel of `frame`'s id, nullptr if none.
  DeviceChannel* Find(const can::Frame& frame) {
    for (auto& c : channels_) {
      if (c->Matches(frame)) return c.get();
    }
    return nullptr;
  }
  auto begin() { return channels_.begin(); }
  auto end() { return channels_.end(); }

 private:
  std::vector<std::unique_ptr<DeviceChannel>> channels_;
  can::Status status_;
};

}  // namespace activedoor::hal

#include "activedoor/hal/device_channel.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace activedoor::hal {
namespace {

// A sender must be VALID within this after activation, or within the time its E2E checker
// needs to get there (min_ok_init frames, one timeout each), whichever is longer.
constexpr std::int64_t kStartupGraceNs = 100'000'000;

std::string FormatMs(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", ms);
  return text;
}

// `text` with every mention of the database file `path` cut to its file name: a health message
// holds 127 characters, and a deep path would push the cause out of it (the log keeps the path).
std::string WithFileNameOnly(std::string text, const std::string& path) {
  if (path.empty()) return text;
  const std::string name = std::filesystem::path(path).filename().string();
  for (auto at = text.find(path); at != std::string::npos; at = text.find(path, at + name.size())) {
    text.replace(at, path.size(), name);
  }
  return text;
}

}  // namespace

std::string Describe(const can::Message& m) {
  return m.name + " (" + can::FormatId(m.id, m.extended) + ")";
}

can::Expected<devices::ProtectedReceiver> MakeReceiver(const can::Message& m,
                                                       const ChannelSpec& spec) {
  if (spec.timeout_ns <= 0) return devices::ProtectedReceiver::Create(m, spec.timeout_cycles);
  // A timeout below the message's cycle time would call every frame stale before the next.
  const double timeout_ms = static_cast<double>(spec.timeout_ns) * 1e-6;
  if (m.cycle_time_ms && timeout_ms < static_cast<double>(*m.cycle_time_ms)) {
    return can::Error{std::string("parameter ") + spec.timeout_parameter + ": " +
                      FormatMs(timeout_ms) + " ms is below the " +
                      std::to_string(*m.cycle_time_ms) + " ms cycle time of " + m.name +
                      ": every frame would be stale before the next one"};
  }
  return devices::ProtectedReceiver::CreateWithTimeout(m, spec.timeout_ns);
}

void DeviceChannel::Receive(const can::Frame& frame, std::int64_t now_ns, HealthSink& health) {
  const can::E2eResult result = rx_.Check(frame, now_ns);
  if (result.status != can::E2eStatus::kOk && result.status != can::E2eStatus::kOkSomeLost) {
    last_bad_ = result.status;
  }
  if (const devices::FrameShape shape = rx_.last_shape(); shape != devices::FrameShape::kOk) {
    const can::Message& m = message();
    const std::string detail =
        shape == devices::FrameShape::kWrongFormat
            ? std::string(frame.fd ? "CAN FD" : "classic CAN") + " frame, the database says " +
                  (m.fd ? "CAN FD" : "classic CAN")
            : std::to_string(frame.size) + " bytes, the database says " + std::to_string(m.size);
    Rejected(devices::ToString(shape), detail, now_ns, health);
  }
  if (!result.released) return;
  if (auto s = Decode(frame); !s) {
    Rejected("undecodable", s.message(), now_ns, health);
    OnUndecodable(now_ns);
    return;
  }
  decoded_ = true;
  if (!reject_cause_.empty()) {  // the signals are valid again, a decode fault clears
    reject_cause_.clear();
    reject_detail_.clear();
    health.Clear(spec_.fault_code);
  }
  OnDecoded(now_ns);
}

void DeviceChannel::Rejected(const std::string& cause, const std::string& detail,
                             std::int64_t now_ns, HealthSink& health) {
  decoded_ = false;
  const std::string key = Describe(message()) + ": " + cause;
  if (auto line = health.rejects().Note(key, detail, now_ns)) health.log().Warn(*line);
  if (reject_cause_ == cause) return;  // one health report per run of a cause
  reject_cause_ = cause;
  reject_detail_ = WithFileNameOnly(detail, message().file);
  health.Report(spec_.fault_code, key + ": " + reject_detail_);
}

void DeviceChannel::Watch(std::int64_t now_ns, std::int64_t activated_ns, HealthSink& health) {
  (void)rx_.Poll(now_ns);
  if (rx_.valid(now_ns)) {
    ever_valid_ = true;
    if (faulted_) {
      faulted_ = false;
      health.Clear(spec_.fault_code);
      reject_cause_.clear();  // a later rejection reports again
    }
  } else if (!faulted_ || last_bad_ != reported_bad_) {
    // A reported fault is reported again only when frames start failing for another reason.
    const auto& config = rx_.checker().config();
    const std::int64_t grace =
        std::max(kStartupGraceNs, config.timeout_ns * (config.min_ok_init + 1));
    if (ever_valid_ || (spec_.required && now_ns - activated_ns > grace)) {
      faulted_ = true;
      reported_bad_ = last_bad_;
      health.Report(spec_.fault_code,
                    Describe(message()) + ": " + WhyInvalid(grace) + spec_.effect);
    }
  }
  OnCycle(now_ns);
}

std::string DeviceChannel::WhyInvalid(std::int64_t grace_ns) const {
  // A malformed or undecodable frame says more than the E2E status it led to.
  // (Health messages are bounded: the cause replaces the status name rather than adding to it.)
  const std::string rejected = reject_cause_.empty() ? can::ToString(last_bad_) : reject_cause_;
  if (!ever_valid_) {
    return "no valid frame within " + std::to_string(grace_ns / 1'000'000) +
           " ms of activation (E2E state " + can::ToString(rx_.state()) +
           (last_bad_ != can::E2eStatus::kOk ? ", frames rejected: " + rejected : std::string()) +
           ")";
  }
  if (rx_.state() == can::E2eState::kValid) {
    return "no fresh frame for " +
           FormatMs(static_cast<double>(rx_.checker().config().timeout_ns) * 1e-6) + " ms";
  }
  return std::string("E2E state ") + can::ToString(rx_.state()) + " after " + rejected;
}

}  // namespace activedoor::hal

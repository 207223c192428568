#include "activedoor/devices/door_lock.h"

#include <cmath>
#include <string>

#include "signal_lookup.h"

namespace activedoor::devices {
namespace {

constexpr const char* kLatchLabels[] = {"Open",      "PreLatch", "MainLatch",
                                        "Releasing", "Cinching", "Fault"};
constexpr const char* kRequestLabels[] = {"None", "Release", "Cinch", "Lock", "Unlock"};

}  // namespace

const char* ToString(LatchPosition latch) {
  const auto i = static_cast<std::size_t>(latch);
  return i < std::size(kLatchLabels) ? kLatchLabels[i] : "?";
}

const char* ToString(LockRequestCode request) {
  const auto i = static_cast<std::size_t>(request);
  return i < std::size(kRequestLabels) ? kRequestLabels[i] : "?";
}

can::Expected<DoorLockStatusCodec> DoorLockStatusCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "DoorLock_Status");
  if (!message) return can::Error{message.message()};
  DoorLockStatusCodec c(**message, *(*message)->e2e_data_id);
  auto s = detail::ResolveSignals(**message, {{"DoorLockSt_LatchState", &c.latch_},
                                              {"DoorLockSt_Locked", &c.locked_},
                                              {"DoorLockSt_OuterHandle", &c.outer_},
                                              {"DoorLockSt_InnerHandle", &c.inner_},
                                              {"DoorLockSt_Ajar", &c.ajar_}});
  if (!s) return can::Error{s.message()};
  if (auto t = detail::CheckValueTable(**message, c.latch_, kLatchLabels); !t) {
    return can::Error{t.message()};
  }
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> DoorLockStatusCodec::Encode(const DoorLockStatus& status) {
  values_[latch_] = static_cast<double>(status.latch);
  values_[locked_] = status.locked ? 1.0 : 0.0;
  values_[outer_] = status.outer_handle ? 1.0 : 0.0;
  values_[inner_] = status.inner_handle ? 1.0 : 0.0;
  values_[ajar_] = status.ajar ? 1.0 : 0.0;
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status DoorLockStatusCodec::Decode(const can::Frame& frame, DoorLockStatus& out) {
  // can::Decode rejects raw values outside the value table, so the cast is in range.
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.latch = static_cast<LatchPosition>(std::lround(v[latch_]));
  out.locked = v[locked_] != 0.0;
  out.outer_handle = v[outer_] != 0.0;
  out.inner_handle = v[inner_] != 0.0;
  out.ajar = v[ajar_] != 0.0;
  return {};
}

can::Expected<DoorLockCommandCodec> DoorLockCommandCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "DoorLock_Command");
  if (!message) return can::Error{message.message()};
  DoorLockCommandCodec c(**message, *(*message)->e2e_data_id);
  auto s = detail::ResolveSignals(**message, {{"DoorLockCmd_Request", &c.request_}});
  if (!s) return can::Error{s.message()};
  if (auto t = detail::CheckValueTable(**message, c.request_, kRequestLabels); !t) {
    return can::Error{t.message()};
  }
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> DoorLockCommandCodec::Encode(LockRequestCode request) {
  values_[request_] = static_cast<double>(request);
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status DoorLockCommandCodec::Decode(const can::Frame& frame, LockRequestCode& out) {
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  out = static_cast<LockRequestCode>(std::lround(decoded_.values[request_]));
  return {};
}

}  // namespace activedoor::devices

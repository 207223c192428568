// Binding a generated codec (activedoor/can/door_codec.h) to the database loaded at run time:
// the message is found by name and must have exactly the layout the codec was generated
// from, so a renumbered value table or a moved signal is an error on Create, not a wrong
// value later. Errors of the generated Pack/Unpack read as the generic codec's.
#pragma once

#include <cmath>
#include <cstdint>

#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/generated_codec.h"
#include "activedoor/can/status.h"

namespace activedoor::devices::detail {

// The message of `db` named like `layout`, with that layout; errors name the database file,
// the message, and the first difference.
can::Expected<const can::Message*> BindMessage(const can::Database& db,
                                               const can::MessageLayout& layout);
// As BindMessage, and the message must carry an E2EDataId where its profile expects it.
can::Expected<const can::Message*> BindProtectedMessage(const can::Database& db,
                                                        const can::MessageLayout& layout);

// Packs `value` with its generated Pack and E2E-protects the frame (advancing the counter).
template <class Generated>
can::Expected<can::Frame> PackProtected(const can::Message& message, const Generated& value,
                                        can::E2eProtector& protector) {
  can::Frame frame;
  if (const can::CodecResult r = Pack(value, frame); !r) {
    return can::DescribePackError(message, r);
  }
  if (can::Status s = protector.Protect(frame); !s) return can::Error{s.message()};
  return frame;
}

// Unpacks `frame` with its generated Unpack; an error in the generic codec's words.
template <class Generated>
can::Status UnpackChecked(const can::Message& message, const can::Frame& frame, Generated& out) {
  if (const can::CodecResult r = Unpack(frame, out); !r) {
    return can::DescribeUnpackError(message, frame, r);
  }
  return {};
}

// A physical value for an integer (or float) member of a generated struct, converted the way
// the generic codec converts it: refused outside the signal's DBC range (which lies inside
// the member's type), then rounded to the raw grid (nearest, ties to even).
template <class Member>
can::Status ToMember(const can::Message& message, std::int16_t signal, double physical,
                     Member& member) {
  const can::Signal& s = message.signals[static_cast<std::size_t>(signal)];
  if (!std::isfinite(physical) || physical < s.minimum || physical > s.maximum) {
    return can::DescribePackError(message, {can::CodecStatus::kOutOfRange, signal, physical});
  }
  if constexpr (std::is_floating_point_v<Member>) {
    member = static_cast<Member>(physical);
  } else {
    member = static_cast<Member>(std::nearbyint(physical - s.offset) + s.offset);
  }
  return {};
}

}  // namespace activedoor::devices::detail

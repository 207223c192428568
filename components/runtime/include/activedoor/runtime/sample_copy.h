// A sample that a transport hands to a callback is valid only during the callback; a delivery
// posted for later carries a copy that owns itself.
#pragma once

#include <memory>

#include "activedoor/runtime/topic_type.h"

namespace activedoor::runtime {

inline std::shared_ptr<void> CopySample(const TopicType& type, const void* sample) {
  std::shared_ptr<void> copy(type.create(), [destroy = type.destroy](void* s) { destroy(s); });
  type.copy(sample, copy.get());
  return copy;
}

}  // namespace activedoor::runtime

// Where the hal's parts report: the component's faults on component_health, its log, and the
// rate-limited log of rejected frames. The hal component implements it; its channels and the
// bus supervisor only see this.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "activedoor/hal/reject_log.h"
#include "activedoor/runtime/logger.h"

namespace activedoor::hal {

class HealthSink {
 public:
  // A fault with this text (logged and published only when the text is new).
  virtual void Report(std::uint32_t code, const std::string& text) = 0;
  virtual void Clear(std::uint32_t code) = 0;
  virtual runtime::Logger& log() = 0;
  virtual RejectLog& rejects() = 0;
  // Reported with `text` while there is one, else cleared.
  void Set(std::uint32_t code, const std::optional<std::string>& text) {
    if (text) {
      Report(code, *text);
    } else {
      Clear(code);
    }
  }

 protected:
  ~HealthSink() = default;
};

}  // namespace activedoor::hal

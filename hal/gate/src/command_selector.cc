#include "activedoor/gate/command_selector.h"

namespace activedoor::gate {

std::optional<msg::CommandSource> CommandSelector::SourceFor(msg::ControlLaw law) {
  switch (law) {
    case msg::LAW_MOTION_CONTROL:
    case msg::LAW_EMERGENCY_BRAKE:  // the bang-bang stop is motion control's
      return msg::COMMAND_SOURCE_MOTION_CONTROL;
    case msg::LAW_IMPEDANCE_CONTROL:
      return msg::COMMAND_SOURCE_IMPEDANCE_CONTROL;
    case msg::LAW_NONE:
      return std::nullopt;
  }
  return std::nullopt;
}

void CommandSelector::Store(const msg::ActuatorCommand& command, std::int64_t received_ns) {
  const auto source = static_cast<std::size_t>(command.source());
  if (source >= kSources) return;
  held_[source] = Held{command, received_ns};
}

CommandSelector::Selection CommandSelector::Select(msg::ControlLaw law, std::int64_t now_ns,
                                                   std::int64_t timeout_ns) {
  if (law_ != law) {
    law_ = law;
    law_since_ns_ = now_ns;
  }
  const std::optional<msg::CommandSource> selected = SourceFor(law);
  const auto age = [now_ns](const Held& h) { return now_ns - h.received_ns; };
  const auto fresh = [&](const Held& h) { return age(h) >= 0 && age(h) <= timeout_ns; };

  const Held* own =
      selected ? (held_[static_cast<std::size_t>(*selected)] ? &*held_[*selected] : nullptr)
               : nullptr;
  if (own != nullptr && fresh(*own)) return {&own->command, age(*own), false};

  const Held* other = nullptr;
  for (std::size_t s = 0; s < kSources; ++s) {
    if (selected && s == static_cast<std::size_t>(*selected)) continue;
    if (!held_[s] || !fresh(*held_[s])) continue;
    if (other == nullptr || held_[s]->received_ns > other->received_ns) other = &*held_[s];
  }
  if (other != nullptr) return {&other->command, age(*other), true};
  if (own != nullptr) {
    return {&own->command, age(*own), false, now_ns - law_since_ns_ <= timeout_ns};
  }
  return {};
}

std::optional<std::int64_t> CommandSelector::NewestAge(std::int64_t now_ns) const {
  std::optional<std::int64_t> newest;
  for (const auto& h : held_) {
    if (h && (!newest || now_ns - h->received_ns < *newest)) newest = now_ns - h->received_ns;
  }
  return newest;
}

}  // namespace activedoor::gate

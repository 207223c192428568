#include "activedoor/impedance_control/user_profile.h"

#include <array>
#include <cmath>
#include <sstream>

namespace activedoor::impedance_control {
namespace {

UserProfile Make(const char* name, double mass, double damping, bool notch, double decel,
                 double stop_damping, double release) {
  return UserProfile{.name = name,
                     .relative_mass = mass,
                     .damping = damping,
                     .door_notch = notch,
                     .max_deceleration = decel,
                     .stop_damping = stop_damping,
                     .release_time = release,
                     .max_opening = 1.2};
}

const std::array<UserProfile, 7>& Table() {
  static const std::array<UserProfile, 7> table = {
      Make("default", 1.0, 5.0, true, 1.75, 150.0, 0.5),
      Make("light", 0.6, 5.0, true, 1.75, 150.0, 0.5),
      Make("heavy", 1.4, 5.0, true, 1.75, 150.0, 0.5),
      Make("undamped", 1.0, 0.0, true, 1.75, 150.0, 0.5),
      Make("damped", 1.0, 8.0, true, 1.75, 150.0, 0.5),
      Make("gentle_stop", 1.0, 5.0, true, 1.0, 75.0, 1.5),
      Make("no_notch", 1.0, 5.0, false, 1.75, 150.0, 0.5),
  };
  return table;
}

std::string Bad(const char* field, double value, const char* rule) {
  std::ostringstream s;
  s << "user profile: " << field << " = " << value << " " << rule;
  return s.str();
}

}  // namespace

std::span<const UserProfile> NamedUserProfiles() { return Table(); }

std::optional<UserProfile> FindUserProfile(const std::string& name) {
  for (const UserProfile& p : Table()) {
    if (p.name == name) return p;
  }
  return std::nullopt;
}

std::string CheckUserProfile(const UserProfile& p) {
  // 0.6 is the lightest setting the study used: below it the acceleration feedback needed
  // exceeds the ~40 % of the inertia that could be compensated stably (5.2.4.2).
  if (!(p.relative_mass >= 0.5 && p.relative_mass <= 2.0)) {
    return Bad("relative_mass", p.relative_mass, "must lie in [0.5, 2]");
  }
  if (!(p.damping >= 0.0 && p.damping <= 50.0)) {
    return Bad("damping", p.damping, "must lie in [0, 50] Nms/rad");
  }
  if (!(p.max_deceleration > 0.0 && p.max_deceleration <= 10.0)) {
    return Bad("max_deceleration", p.max_deceleration, "must lie in (0, 10] rad/s^2");
  }
  if (!(p.stop_damping > 0.0 && p.stop_damping <= 1000.0)) {
    return Bad("stop_damping", p.stop_damping, "must lie in (0, 1000] Nms/rad");
  }
  if (!(p.release_time >= 0.0 && p.release_time <= 30.0)) {
    return Bad("release_time", p.release_time, "must lie in [0, 30] s");
  }
  if (!(p.max_opening > 0.0 && p.max_opening <= 2.5)) {
    return Bad("max_opening", p.max_opening, "must lie in (0, 2.5] rad");
  }
  return {};
}

}  // namespace activedoor::impedance_control

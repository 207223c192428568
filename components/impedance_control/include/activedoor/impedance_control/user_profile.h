// Haptic user profiles of manual operation: the graduations of the user study (thesis
// 5.2.6.1, Tab. 5.5). The reference setting ("default") is natural mass, low damping, notch
// active, high deceleration, high stop damping and short release time.
#pragma once

#include <optional>
#include <span>
#include <string>

namespace activedoor::impedance_control {

struct UserProfile {
  std::string name = "default";
  double relative_mass = 1.0;      // [1] rendered inertia / door inertia J (Tab. 5.5 m1..m3)
  double damping = 5.0;            // [Nms/rad] synthetic viscous damping d (d1..d3: 0, 5, 8)
  bool door_notch = true;          // stepless door notch (5.18) active
  double max_deceleration = 1.75;  // [rad/s^2] deceleration of the door stop curve (5.16)
  double stop_damping = 150.0;     // [Nms/rad] K_d of the door stop (5.17)
  double release_time = 0.5;       // [s] the stop's stiff wall holds this long, then releases
  double max_opening = 1.2;        // [rad] user-set opening limit (e.g. a low garage)
};

// The named profiles: "default" (the reference setting m2 d2), "light" (m1), "heavy" (m3),
// "undamped" (d1), "damped" (d3), "gentle_stop" (low deceleration, low stop damping, long
// release), "no_notch".
std::span<const UserProfile> NamedUserProfiles();
std::optional<UserProfile> FindUserProfile(const std::string& name);

// Empty when the profile is usable, else a message naming the field, its value and the rule.
std::string CheckUserProfile(const UserProfile& profile);

}  // namespace activedoor::impedance_control

#include "activedoor/sim/runner/run_trace.h"

#include <array>
#include <string_view>

namespace activedoor::sim {
namespace {

constexpr std::array<const char*, 10> kModes = {
    "READY",     "AUTO_OPEN",    "AUTO_CLOSE",     "AUTO_PUSH_OPEN", "AUTO_PUSH_CLOSE",
    "PUSH_STOP", "REGULAR_STOP", "EMERGENCY_STOP", "HAND_MODE",      "SAFE_STATE"};

}  // namespace

const char* ModeName(int mode) {
  return mode >= 0 && mode < static_cast<int>(kModes.size()) ? kModes[mode] : "NONE";
}

int ModeFromName(const std::string& name) {
  for (std::size_t i = 0; i < kModes.size(); ++i) {
    if (name == kModes[i]) return static_cast<int>(i);
  }
  return -1;
}

void RunTrace::WriteCsv(std::ostream& out) const {
  out << "t_s,angle_rad,velocity_rad_s,acceleration_rad_s2,latched,user_torque_Nm,"
         "contact_force_N,obstacle_torque_Nm,clamping_force_N,drive_torque_Nm,drive_enabled,"
         "brake_released,gate_blocked,gravity_torque_Nm,estimate_angle_rad,estimate_velocity_rad_s,"
         "external_torque_Nm,mode,target_rad,phi_obs_rad,clearance_m\n";
  for (const TraceSample& s : samples) {
    out << s.t << ',' << s.angle << ',' << s.velocity << ',' << s.acceleration << ',' << s.latched
        << ',' << s.user_torque << ',' << s.contact_force << ',' << s.obstacle_torque << ','
        << s.clamping_force << ',' << s.drive_torque << ',' << s.drive_enabled << ','
        << s.brake_released << ',' << s.gravity_torque << ',' << s.estimate_angle << ','
        << s.estimate_velocity << ',' << s.external_torque << ',' << ModeName(s.mode) << ','
        << s.target << ',' << s.phi_obs << ',' << s.clearance << '\n';
  }
}

}  // namespace activedoor::sim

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
  // One table of (name, value) makes the header and the rows agree by construction.
  using Value = double (*)(const TraceSample&);
  struct Column {
    const char* name;
    Value value;
  };
  static constexpr Column kColumns[] = {
      {"t_s", [](const TraceSample& s) { return s.t; }},
      {"angle_rad", [](const TraceSample& s) { return s.angle; }},
      {"velocity_rad_s", [](const TraceSample& s) { return s.velocity; }},
      {"acceleration_rad_s2", [](const TraceSample& s) { return s.acceleration; }},
      {"latched", [](const TraceSample& s) { return s.latched ? 1.0 : 0.0; }},
      {"user_torque_Nm", [](const TraceSample& s) { return s.user_torque; }},
      {"contact_force_N", [](const TraceSample& s) { return s.contact_force; }},
      {"obstacle_torque_Nm", [](const TraceSample& s) { return s.obstacle_torque; }},
      {"clamping_force_N", [](const TraceSample& s) { return s.clamping_force; }},
      {"obstacle_force_N", [](const TraceSample& s) { return s.obstacle_force; }},
      {"drive_torque_Nm", [](const TraceSample& s) { return s.drive_torque; }},
      {"drive_enabled", [](const TraceSample& s) { return s.drive_enabled ? 1.0 : 0.0; }},
      {"brake_released", [](const TraceSample& s) { return s.brake_released ? 1.0 : 0.0; }},
      {"gate_blocked", [](const TraceSample& s) { return s.gate_blocked ? 1.0 : 0.0; }},
      {"gravity_torque_Nm", [](const TraceSample& s) { return s.gravity_torque; }},
      {"estimate_angle_rad", [](const TraceSample& s) { return s.estimate_angle; }},
      {"estimate_velocity_rad_s", [](const TraceSample& s) { return s.estimate_velocity; }},
      {"external_torque_Nm", [](const TraceSample& s) { return s.external_torque; }},
      {"mode", nullptr},  // a name, written below
      {"target_rad", [](const TraceSample& s) { return s.target; }},
      {"phi_obs_rad", [](const TraceSample& s) { return s.phi_obs; }},
      {"clearance_m", [](const TraceSample& s) { return s.clearance; }},
  };
  const char* separator = "";
  for (const Column& c : kColumns) {
    out << separator << c.name;
    separator = ",";
  }
  for (const TracedObstacle& o : obstacles)
    out << ",gap_" << o.name << "_m,force_" << o.name << "_N";
  out << '\n';
  const bool per_obstacle = PerObstacle();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TraceSample& s = samples[i];
    separator = "";
    for (const Column& c : kColumns) {
      out << separator;
      separator = ",";
      if (c.value == nullptr) {
        out << ModeName(s.mode);
      } else {
        out << c.value(s);
      }
    }
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      if (per_obstacle) {
        out << ',' << Gap(i, k) << ',' << Force(i, k);
      } else {
        out << ",nan,nan";
      }
    }
    out << '\n';
  }
}

}  // namespace activedoor::sim

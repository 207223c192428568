// Parameters of the mode logic; the component declares each with its unit and range.
#pragma once

namespace activedoor::state_machine {

struct ModeParameters {
  double max_opening = 1.2;        // [rad] fully open: goal of AO without a target, and of APO
  double standstill_speed = 0.02;  // [rad/s] below this |velocity| the door is at rest
  double standstill_dwell = 0.1;   // [s] at rest this long: a stop or a motion is FINISHed
  double target_tolerance = 0.01;  // [rad] |position - goal| that counts as goal reached
  double stall_time = 0.5;         // [s] an automatic motion at rest this long is FINISHed
                                   //     short of its goal (e.g. held at phi_obs)
  double hand_dwell = 1.0;         // [s] hand mode: let go and at rest this long -> READY
  double reverse_distance = 0.2;   // [rad] opening after a clamping stop ("stop and reverse")
  double release_timeout = 2.0;    // [s] AO waits this long for the latch to open, then gives up
  bool clamping_warning_stops_short = false;  // a clamping WARNING brakes like a STOP (when the
                                              // warning comes too late for a smooth stop)
  bool auto_reset = true;   // leave SAFE_STATE by itself once the inputs are clean
  double reset_time = 0.1;  // [s] start-up SAFE_STATE: clean this long before the automatic RESET
  // [s] SAFE_STATE entered by a FAULT: clean this long before the automatic RESET. Longer than
  // any single stale period, so a loaded host that misses deadlines now and then keeps the
  // door latched in SAFE_STATE instead of flapping between it and READY.
  double recovery_time = 0.5;
};

}  // namespace activedoor::state_machine

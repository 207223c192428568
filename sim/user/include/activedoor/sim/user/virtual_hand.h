// A simulated human hand on a swing door: guides it to a target and lets go, or pushes and
// lets go (the closing push of thesis 4.2.1.10), within human limits (4.2.1.1).
#pragma once

#include "activedoor/runtime/result.h"

namespace activedoor::sim {

struct VirtualHandParams {
  double lever = 1.1;        // [m] hinge to the hand when an action names none (outer handle)
  double max_force = 90.0;   // [N] users stay below 90 N (4.2.1.1)
  double bandwidth = 5.0;    // [Hz] force low-pass; must stay below 20 Hz (4.2.1.1)
  double stiffness = 300.0;  // [N/m] arm stiffness at the hand; assumption
  double damping = 80.0;     // [N s/m] arm damping; assumption (~0.7 of critical on 14 kg m^2)
  double max_speed = 1.5;    // [rad/s] how fast the hand's reference moves; assumption
  double position_tolerance = 0.03;  // [rad] target reached (3 cm at the outer handle)
  double speed_tolerance = 0.05;     // [rad/s] and the door nearly still
  double contact_force = 0.5;        // [N] below this while letting go the hand is off the door
  // [s] once the reference has arrived, the hand waits this long for the door to settle at the
  // target, then lets go where it is (a door stop, an obstacle or the notch holds it short).
  // The arm on the door is a spring-damper of K = k r^2, D = d r^2 on the inertia I; it settles
  // (2 %) in about 4 / (zeta omega_n) = 8 I / (d r^2): on the reference door (I = 14.4 kg m^2)
  // 1.2 s at the outer handle (1.1 m) and 2.9 s at the inner one (0.7 m). 4 s covers both.
  double settle_timeout = 4.0;
};

struct HandOutput {
  double force = 0.0;   // [N] tangential at the hand, opening positive
  double torque = 0.0;  // [N m] about the hinge, force * lever
  bool in_contact = false;
  // This update gave up guiding: the door did not settle within position_tolerance of the
  // target within settle_timeout, and the hand lets go.
  bool gave_up = false;
};

// Guiding: a spring-damper at the hand pulls the door to a reference angle that moves to the
// target at max_speed, F* = k r (phi_ref - phi) - d r phi_dot. Pushing: F* = the push force
// until the door passes the release angle. Both are clipped to max_force and low-passed
// (first order, `bandwidth`), so the hand's force has neither steps nor content above it.
// Letting go sets F* = 0; contact ends once |F| < contact_force. The hand grips at the lever
// its action names (r, hinge to hand).
class VirtualHand {
 public:
  enum class Mode { kIdle, kGuiding, kPushing, kLettingGo };

  static runtime::Expected<VirtualHand> Create(const VirtualHandParams& params);

  // Guide the door to `target_angle` [rad], gripping at `lever` [m] (> 0; else an error and
  // nothing changes); without a lever at params().lever.
  runtime::Status MoveTo(double target_angle, double lever);
  void MoveTo(double target_angle) { (void)MoveTo(target_angle, params_.lever); }
  // Push with `force` [N] (negative closes) at `lever` [m] until the door angle passes
  // `release_angle` in the direction of the push.
  runtime::Status Push(double force, double release_angle, double lever);
  void Push(double force, double release_angle) { (void)Push(force, release_angle, params_.lever); }
  void Release();

  // Time comes in as dt [s]; the hand sees the true door state.
  HandOutput Update(double dt, double angle, double velocity);

  Mode mode() const { return mode_; }
  double lever() const { return lever_; }  // [m] of the current (or last) grip
  double target() const { return target_; }
  const VirtualHandParams& params() const { return params_; }

 private:
  explicit VirtualHand(const VirtualHandParams& params) : params_(params), lever_(params.lever) {}

  VirtualHandParams params_;
  Mode mode_ = Mode::kIdle;
  double lever_;
  double target_ = 0.0;
  double reference_ = 0.0;
  bool reference_set_ = false;
  double settling_ = 0.0;  // [s] since the reference arrived at the target
  double push_force_ = 0.0;
  double release_angle_ = 0.0;
  double force_ = 0.0;  // low-passed force [N]
};

}  // namespace activedoor::sim

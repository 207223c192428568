// A door for the mode logic's tests: a point on the hinge axis that obeys the law the mode
// selects, in 1 ms steps. Motion control is a speed- and acceleration-limited approach to the
// goal (0.6 rad/s, 1 rad/s^2, the automatic limits of the contract); its stops decelerate at
// 1 rad/s^2, the emergency brake and the safe-state brake at 5 rad/s^2; under impedance control
// the door follows the test's hand, or the notch stops it at 5 rad/s^2. The latch catches the
// door at 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "activedoor/state_machine/door_mode_logic.h"

namespace activedoor::state_machine::testing {

struct SimpleDoor {
  static constexpr double kDt = 0.001;          // [s]
  static constexpr double kMaxSpeed = 0.6;      // [rad/s]
  static constexpr double kAcceleration = 1.0;  // [rad/s^2]
  static constexpr double kBrake = 5.0;         // [rad/s^2]

  explicit SimpleDoor(ModeParameters p = {}, double position = 0.5) : logic(p) {
    in.position = position;
    in.estimate_valid = true;
    in.estimate_fresh = true;
    in.latch = position <= 0.0 ? Latch::kMainLatch : Latch::kOpen;
  }

  DoorModeLogic logic;
  CycleInputs in;
  std::optional<double> hand_velocity;         // [rad/s] the user moves the door in impedance modes
  Latch latch_on_contact = Latch::kMainLatch;  // what the lock reports once the door reaches 0
  std::vector<TransitionRecord> transitions;
  CycleResult last;

  Mode mode() const { return logic.mode(); }
  const ModeOutputs& out() const { return logic.outputs(); }

  // One control cycle, then one plant step under the cycle's outputs.
  void Step() {
    last = logic.Step(in);
    if (last.transition) transitions.push_back(*last.transition);
    in.user_event.reset();
    Move(last.outputs);
    in.time += kDt;
  }
  void RunFor(double seconds) {
    const double end = in.time + seconds - kDt / 2;
    while (in.time < end) Step();
  }
  // Steps until `done` or `timeout` seconds passed; returns whether `done` came true.
  bool RunUntil(const std::function<bool()>& done, double timeout) {
    const double end = in.time + timeout;
    while (in.time < end) {
      Step();
      if (done()) return true;
    }
    return false;
  }
  bool RunUntilMode(Mode m, double timeout) {
    return RunUntil([&] { return mode() == m; }, timeout);
  }
  void Request(Request r, std::optional<double> target = std::nullopt, bool active = true) {
    in.user_event = UserEvent{r, active, target};
  }
  // Modes entered, in order, since construction.
  std::vector<Mode> Path() const {
    std::vector<Mode> path;
    for (const auto& t : transitions) path.push_back(t.to);
    return path;
  }

 private:
  static double Toward(double v, double target, double rate) {
    return v + std::clamp(target - v, -rate * kDt, rate * kDt);
  }
  void Move(const ModeOutputs& o) {
    double& x = in.position;
    double& v = in.velocity;
    switch (o.law) {
      case ControlLaw::kMotionControl:
        if (IsAutomaticMotion(o.mode) && o.goal && !o.motion_hold) {
          const double e = *o.goal - x;
          const double v_cmd =
              std::copysign(std::min(kMaxSpeed, std::sqrt(2.0 * kAcceleration * std::abs(e))), e);
          v = Toward(v, v_cmd, kAcceleration);
          if (std::abs(e) < 1e-4 && std::abs(v) < 0.01) {
            x = *o.goal;
            v = 0.0;
          }
        } else {
          v = Toward(v, 0.0, kAcceleration);
        }
        break;
      case ControlLaw::kImpedanceControl:
        v = hand_velocity ? *hand_velocity : Toward(v, 0.0, kBrake);
        break;
      case ControlLaw::kEmergencyBrake:
      case ControlLaw::kNone:
        v = Toward(v, 0.0, kBrake);
        break;
    }
    const double before = x;
    x += v * kDt;
    if (x <= 0.0) {
      if (before > 0.0) in.latch = latch_on_contact;  // the lock catches the closing door
      x = 0.0;
      v = std::max(v, 0.0);
    } else if (x > 0.02 && in.latch != Latch::kReleasing) {
      in.latch = Latch::kOpen;
    }
  }
};

}  // namespace activedoor::state_machine::testing

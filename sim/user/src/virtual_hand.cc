#include "activedoor/sim/user/virtual_hand.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace activedoor::sim {

runtime::Expected<VirtualHand> VirtualHand::Create(const VirtualHandParams& p) {
  if (!(p.lever > 0)) return runtime::Error{"virtual hand: lever must be > 0"};
  if (!(p.max_force > 0 && p.max_force <= 90.0)) {
    return runtime::Error{"virtual hand: max_force must be in (0, 90] N (thesis 4.2.1.1)"};
  }
  if (!(p.bandwidth > 0 && p.bandwidth < 20.0)) {
    return runtime::Error{"virtual hand: bandwidth must be in (0, 20) Hz (thesis 4.2.1.1)"};
  }
  if (!(p.stiffness >= 0 && p.damping >= 0 && p.max_speed > 0)) {
    return runtime::Error{"virtual hand: stiffness, damping >= 0 and max_speed > 0 required"};
  }
  if (!(p.settle_timeout > 0)) return runtime::Error{"virtual hand: settle_timeout must be > 0"};
  return VirtualHand(p);
}

namespace {

runtime::Status CheckLever(double lever) {
  if (lever > 0 && std::isfinite(lever)) return {};
  return runtime::Error{"virtual hand: lever " + std::to_string(lever) + " m: must be > 0"};
}

}  // namespace

runtime::Status VirtualHand::MoveTo(double target_angle, double lever) {
  if (runtime::Status s = CheckLever(lever); !s) return s;
  lever_ = lever;
  target_ = target_angle;
  reference_set_ = false;
  settling_ = 0.0;
  mode_ = Mode::kGuiding;
  return {};
}

runtime::Status VirtualHand::Push(double force, double release_angle, double lever) {
  if (runtime::Status s = CheckLever(lever); !s) return s;
  lever_ = lever;
  push_force_ = std::clamp(force, -params_.max_force, params_.max_force);
  release_angle_ = release_angle;
  mode_ = Mode::kPushing;
  return {};
}

void VirtualHand::Release() {
  if (mode_ != Mode::kIdle) mode_ = Mode::kLettingGo;
}

HandOutput VirtualHand::Update(double dt, double angle, double velocity) {
  HandOutput out;
  double wanted = 0.0;
  switch (mode_) {
    case Mode::kGuiding: {
      if (!reference_set_) {
        reference_ = angle;
        reference_set_ = true;
      }
      const double step = params_.max_speed * dt;
      // The reference arrives (or is already) at the target this step: settling time counts.
      const bool arrived = std::abs(target_ - reference_) <= step;
      reference_ = arrived ? target_ : reference_ + std::copysign(step, target_ - reference_);
      const double r = lever_;
      wanted = params_.stiffness * r * (reference_ - angle) - params_.damping * r * velocity;
      if (std::abs(target_ - angle) < params_.position_tolerance &&
          std::abs(velocity) < params_.speed_tolerance) {
        mode_ = Mode::kLettingGo;
        wanted = 0.0;
      } else if (arrived && (settling_ += dt) >= params_.settle_timeout) {
        mode_ = Mode::kLettingGo;
        wanted = 0.0;
        out.gave_up = true;
      }
      break;
    }
    case Mode::kPushing:
      wanted = push_force_;
      if ((push_force_ < 0 && angle <= release_angle_) ||
          (push_force_ > 0 && angle >= release_angle_)) {
        mode_ = Mode::kLettingGo;
        wanted = 0.0;
      }
      break;
    case Mode::kLettingGo:
    case Mode::kIdle:
      break;
  }
  wanted = std::clamp(wanted, -params_.max_force, params_.max_force);
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * params_.bandwidth * dt);
  force_ += alpha * (wanted - force_);
  if (mode_ == Mode::kLettingGo && std::abs(force_) < params_.contact_force) {
    mode_ = Mode::kIdle;
    force_ = 0.0;
  }
  out.in_contact = mode_ != Mode::kIdle;
  out.force = out.in_contact ? force_ : 0.0;
  out.torque = out.force * lever_;
  return out;
}

}  // namespace activedoor::sim

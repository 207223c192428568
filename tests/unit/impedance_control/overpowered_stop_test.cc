// The variable door stop against a user stronger than the drive (90 N at the 1.1 m handle =
// 99 N m against the 50 N m limit, thesis 4.2.1.1 and 5.2.4.3) and what the door does once
// that user lets go. The rule under test: no law moves the door towards closed on its own. A
// correction back inside phi_obs is slow, ends at rest just inside phi_obs, and the energy the
// user put into the door is taken, not handed back as a closing motion into the lock.
// Figures of the door (sim/params/swing_door_bmw3_like.yaml): J = 14.38 kg m^2, hinge
// friction 4 Nm, detent up to 14 Nm, end stop at 1.2 rad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "activedoor/sim/user/virtual_hand.h"
#include "impedance_control/closed_loop.h"

namespace activedoor::impedance_control::testing {
namespace {

constexpr double kEndStop = 1.2;  // [rad] the plant's end stop = the profiles' max_opening

struct Outcome {
  double peak = 0.0;                  // [rad] largest angle
  double speed_at_limit = 0.0;        // [rad/s] when the door first reached phi_obs; 0: never
  double speed_at_end_stop = 0.0;     // [rad/s] when it first reached the plant's end stop
  double fastest_closing_free = 0.0;  // [rad/s] once the hand was off, >= 0
  double final_angle = 0.0;           // [rad] after 6 s
  double final_speed = 0.0;           // [rad/s]
  bool latched = false;               // at any time
};

// The scenario's hand (sim::VirtualHand, force low-passed at 5 Hz): it pushes with `force` [N]
// at the outer handle until the door passes `release_angle`, then lets go.
Outcome PushAndLetGo(const UserProfile& profile, Scheme scheme, double obstacle, double start,
                     double force, double release_angle) {
  ImpedanceControllerParams params;
  params.scheme = scheme;
  Loop loop(params, profile, start);
  loop.obstacle = obstacle;
  const double limit = std::min(obstacle, profile.max_opening);
  auto hand = sim::VirtualHand::Create({});
  EXPECT_TRUE(hand);
  for (int i = 0; i < 200; ++i) loop.Step(0.0);  // at rest first: the notch engages
  hand->Push(force, release_angle);
  Outcome o;
  bool pushed = false;
  for (int i = 0; i < 6000; ++i) {
    const sim::HandOutput out = hand->Update(kDt, loop.angle(), loop.velocity());
    loop.Step(out.torque);
    pushed = pushed || out.in_contact;
    if (o.speed_at_limit == 0.0 && loop.angle() >= limit) o.speed_at_limit = loop.velocity();
    if (o.speed_at_end_stop == 0.0 && loop.angle() >= kEndStop) {
      o.speed_at_end_stop = loop.velocity();
    }
    if (pushed && !out.in_contact) {
      o.fastest_closing_free = std::max(o.fastest_closing_free, -loop.velocity());
    }
    o.peak = std::max(o.peak, loop.angle());
    o.latched = o.latched || loop.plant->state().latched;
  }
  o.final_angle = loop.angle();
  o.final_speed = loop.velocity();
  return o;
}

UserProfile Profile(const char* name) { return FindUserProfile(name).value_or(UserProfile{}); }

constexpr Scheme kSchemes[] = {Scheme::kOpenLoopForce, Scheme::kForceFeedbackPd,
                               Scheme::kPositionBasedForceFeedback,
                               Scheme::kPositionBasedForceObserver};

// A post at phi_obs = 0.554 rad (the near post of the manual_* scenarios); the hand pushes
// from closed until 0.3 rad and its fading force carries the door ~0.1 rad past phi_obs.
TEST(OverpoweredDoorStop, DoorPushedThroughTheStopIsReturnedSlowlyAndHeldInsidePhiObs) {
  const double obstacle = 0.554;
  const double phi_stop = obstacle - VariableDoorStopParams{}.margin;
  for (Scheme scheme : kSchemes) {
    const Outcome o = PushAndLetGo(Profile("default"), scheme, obstacle, 0.02, 90.0, 0.3);
    ASSERT_GT(o.peak, obstacle + 0.05) << ToString(scheme) << ": the user carried it through";
    EXPECT_FALSE(o.latched) << ToString(scheme);
    // The return is a speed servo towards the return speed: faster comes only from what pushes
    // the door besides the law, the detent's <= 14 Nm against the wall's 500 Nms/rad (0.028
    // rad/s); 0.03 rad/s of margin.
    EXPECT_LE(o.fastest_closing_free, VariableDoorStopParams{}.return_speed + 0.03)
        << ToString(scheme);
    // At rest at phi_stop: the return speed falls to zero there; the notch then holds it
    // within its breakaway deflection (15 Nm / 1500 Nm/rad = 0.01 rad).
    EXPECT_LT(std::abs(o.final_speed), 1e-3) << ToString(scheme);
    EXPECT_GE(o.final_angle, phi_stop - 0.01) << ToString(scheme);
    EXPECT_LE(o.final_angle, obstacle) << ToString(scheme);
  }
}

// phi_obs inside the lock's zone (0.15 rad): the locking support must not take a door that
// the stop returns, or it would pull it into the lock.
TEST(OverpoweredDoorStop, DoorPushedPastAnObstacleNextToTheLockIsNotPulledIntoIt) {
  const double obstacle = 0.16;
  const double phi_stop = obstacle - VariableDoorStopParams{}.margin;
  const Outcome o =
      PushAndLetGo(Profile("default"), Scheme::kForceFeedbackPd, obstacle, 0.02, 90.0, 0.1);
  ASSERT_GT(o.peak, obstacle) << "the user carried it through";
  EXPECT_FALSE(o.latched);
  EXPECT_LT(std::abs(o.final_speed), 1e-3);
  EXPECT_GE(o.final_angle, phi_stop - 0.01);
}

// The brief's fling without an obstacle: 90 N until 0.45 rad, about 2 rad/s. The stop takes
// the door's energy before the plant's end stop (limit = max_opening = 1.2 rad).
TEST(OverpoweredDoorStop, FlungDoorIsStoppedBeforeTheEndStop) {
  const UserProfile profile = Profile("default");
  const double phi_stop = profile.max_opening - VariableDoorStopParams{}.margin;
  const Outcome o = PushAndLetGo(profile, Scheme::kForceFeedbackPd, 10.0, 0.02, 90.0, 0.45);
  EXPECT_LT(o.peak, kEndStop);
  EXPECT_FALSE(o.latched);
  EXPECT_GE(o.final_angle, phi_stop - 0.01);
}

// The user pushes on until 0.65 rad: the drive cannot hold 99 N m, the door reaches the end
// stop. The passive end stop returns at most the impact speed; from there the drive brakes at
// its limit plus the hinge friction, less the detent's push towards closed (<= 8 Nm while
// closing near 1.2 rad): a >= (50 + 4 - 8) / 14.38 = 3.2 rad/s^2. The gate's 2000 Nm/s rate
// limit takes 50 ms to turn -50 into +50 Nm, travelled at no more than the impact speed. So
// the door rests within v^2 / (2 a) + 0.05 s * v of the end stop instead of swinging back.
TEST(OverpoweredDoorStop, ReboundOffTheEndStopIsBrakedToRestNearTheStop) {
  for (Scheme scheme : kSchemes) {
    for (const char* name : {"default", "light", "heavy"}) {
      const Outcome o = PushAndLetGo(Profile(name), scheme, 10.0, 0.02, 90.0, 0.65);
      ASSERT_GT(o.peak, kEndStop) << ToString(scheme) << " " << name << ": reached the end stop";
      const double v = o.speed_at_end_stop;
      const double rebound = v * v / (2.0 * (50.0 + 4.0 - 8.0) / 14.38) + 0.05 * v;
      EXPECT_FALSE(o.latched) << ToString(scheme) << " " << name;
      EXPECT_LT(std::abs(o.final_speed), 1e-3) << ToString(scheme) << " " << name;
      EXPECT_GE(o.final_angle, kEndStop - rebound)
          << ToString(scheme) << " " << name << " hit the end stop at " << v << " rad/s";
    }
  }
}

// A profile may ask for a late, hard stop (max_deceleration up to 10 rad/s^2) that the drive
// cannot give: 50 Nm brake the BMW door at only a_lim = 3.48 rad/s^2. The stop's full brake
// begins in the cycle in which the drive's own stopping distance v t_d + v^2 / (2 a_lim)
// reaches the free angle phi_obs - phi (from 2 rad/s: 0.03 + 0.575 = 0.605 rad); from then the
// drive brakes at its limit plus the hinge's 4 Nm, more than a_lim, and t_d = 15 ms covers the
// gate's ramp (50 Nm at 2000 Nm/s, 12.5 ms on average): the door stops before phi_obs = 0.8.
TEST(OverpoweredDoorStop, StopBrakesAtTheDrivesLimitWhenTheProfileAsksForMoreThanItCanGive) {
  UserProfile hard = Profile("default");
  hard.max_deceleration = 6.0;
  ASSERT_EQ(CheckUserProfile(hard), "");
  Loop loop({}, hard, 0.1);
  loop.plant->Reset({0.1, 2.0, false});
  loop.obstacle = 0.8;
  double peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    loop.Step(0.0);
    peak = std::max(peak, loop.angle());
  }
  EXPECT_LT(peak, 0.8);
  EXPECT_FALSE(loop.plant->state().latched);
}

}  // namespace
}  // namespace activedoor::impedance_control::testing

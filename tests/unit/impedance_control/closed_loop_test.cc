// The impedance law against the simulator's detailed door (closed_loop.h): each test states
// the model figure its tolerance comes from.
#include "impedance_control/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "activedoor/sim/user/virtual_hand.h"

namespace activedoor::impedance_control::testing {
namespace {

UserProfile Profile(const char* name) {
  auto p = FindUserProfile(name);
  EXPECT_TRUE(p) << name;
  return p.value_or(UserProfile{});
}

// A user swung the door to 2 rad/s and let go: the stop must bring it to rest before phi_obs.
// From 2 rad/s the door holds 0.5 J 2^2 = 28.8 J; 50 Nm of drive plus 4 Nm of hinge friction
// take it in 0.53 rad, so obstacles >= 0.55 rad ahead of the release point can be respected.
void ExpectStoppedBefore(const char* profile, double start, double obstacle) {
  Loop loop({}, Profile(profile), start);
  loop.plant->Reset({start, 2.0, false});
  loop.obstacle = obstacle;
  double max_angle = start;
  for (int i = 0; i < 4000; ++i) {
    loop.Step(0.0);
    max_angle = std::max(max_angle, loop.angle());
  }
  EXPECT_LT(max_angle, obstacle) << profile << " from " << start << " toward " << obstacle;
  EXPECT_NEAR(loop.velocity(), 0.0, 1e-3) << "at rest at the end";
  // It stops at the stop, not far before it (the curve, then the wall, then the detent).
  EXPECT_GT(max_angle, obstacle - 0.1) << profile;
}

TEST(ClosedLoopDoorStop, DoorSwungAtTwoRadPerSecondStopsBeforeTheObstacle) {
  ExpectStoppedBefore("default", 0.1, 0.75);
  ExpectStoppedBefore("default", 0.2, 0.9);
  ExpectStoppedBefore("gentle_stop", 0.1, 0.75);
  ExpectStoppedBefore("light", 0.1, 0.8);
  ExpectStoppedBefore("heavy", 0.1, 0.8);
}

TEST(ClosedLoopDoorStop, ObstacleAppearingDuringTheSwingIsRespected) {
  Loop loop({}, Profile("default"), 0.1);
  loop.plant->Reset({0.1, 2.0, false});
  double max_angle = 0.0;
  for (int i = 0; i < 4000; ++i) {
    // The collision check reports the obstacle only once the door is already swinging.
    loop.obstacle = loop.time < 0.02 ? 10.0 : 0.8;
    loop.Step(0.0);
    max_angle = std::max(max_angle, loop.angle());
  }
  EXPECT_LT(max_angle, 0.8);
}

TEST(ClosedLoopDoorStop, ProfileMaxOpeningIsAStopToo) {
  UserProfile garage = Profile("default");
  garage.max_opening = 0.7;
  Loop loop({}, garage, 0.1);
  loop.plant->Reset({0.1, 2.0, false});
  double max_angle = 0.0;
  for (int i = 0; i < 4000; ++i) {
    loop.Step(0.0);
    max_angle = std::max(max_angle, loop.angle());
  }
  EXPECT_LT(max_angle, 0.7);
}

TEST(ClosedLoopDoorStop, StopReleasesAfterTheReleaseTimeSoTheUserCanPushOn) {
  Loop loop({}, Profile("default"), 0.5);
  loop.obstacle = 0.62;  // phi_stop = 0.60
  loop.plant->Reset({0.55, 0.3, false});
  for (int i = 0; i < 1500; ++i) loop.Step(0.0);  // comes to rest at the stop, holds 0.5 s
  const double rest = loop.angle();
  EXPECT_LT(rest, 0.62);
  // A firm push (30 Nm, above the 15 Nm notch breakaway) after the release moves it on.
  for (int i = 0; i < 1500; ++i) loop.Step(30.0);
  EXPECT_GT(loop.angle(), 0.62) << "released stop lets the user move the door on";
}

// Notch on an inclined car. Gravity at 5 deg is m l g sin(5 deg) ~ 14 Nm, which the
// feed-forward removes; what is left are the plant's detent (up to 14 Nm, not in the nominal
// model) against 4.5 Nm of static friction, and the one-cycle-late acceleration. The notch
// spring must hold the rest: drift <= (|residual| - dynamic friction) / K_p + 1 mrad.
void ExpectNotchHolds(double pitch, double roll, double angle) {
  Loop loop({}, Profile("default"), angle);
  loop.Incline(pitch, roll);
  // The user holds the door still at `angle` (against detent and whatever the feed-forward
  // leaves) until the notch engages, then lets go within 0.2 s.
  const auto& plant_model = loop.plant->model();
  const double hold = -(plant_model.SmoothTorque(angle, 0.0) + loop.sent);
  for (int i = 0; i < 300; ++i) {
    loop.Step(-(plant_model.SmoothTorque(angle, 0.0) + loop.sent));
  }
  for (int i = 0; i < 200; ++i) loop.Step(hold * (1.0 - i / 200.0));
  const double start = loop.angle();
  ASSERT_TRUE(loop.controller->impedance().notch().engaged())
      << pitch << " " << roll << " " << angle << " v " << loop.velocity();
  double drift = 0.0;
  for (int i = 0; i < 5000; ++i) {
    loop.Step(0.0);
    drift = std::max(drift, std::abs(loop.angle() - start));
  }
  const auto& model = loop.plant->model();
  const double residual = model.SmoothTorque(start, 0.0) - model.Torques(start, 0.0).gravity +
                          (model.Torques(start, 0.0).gravity - (-loop.last.feed_forward.gravity));
  // Once the notch spring yields the door slides, so the dynamic level applies; 1 mrad covers
  // the detent's slope over the deflection and the late acceleration.
  const double bound = std::max(0.0, std::abs(residual) - model.DynamicFriction(start)) /
                           loop.controller->params().impedance.notch.stiffness +
                       1e-3;
  EXPECT_LE(drift, bound) << "pitch " << pitch << " roll " << roll << " at " << angle
                          << " residual " << residual;
  EXPECT_LT(drift, 0.5 * kDeg);
}

TEST(ClosedLoopNotch, HoldsTheDoorAtRestOnACarInclinedByFiveDegrees) {
  for (double angle : {0.3, 0.6, 0.95}) {
    ExpectNotchHolds(0.0, 0.0, angle);
    ExpectNotchHolds(5 * kDeg, 0.0, angle);
    ExpectNotchHolds(-5 * kDeg, 0.0, angle);
    ExpectNotchHolds(0.0, 5 * kDeg, angle);
    ExpectNotchHolds(0.0, -5 * kDeg, angle);
  }
}

TEST(ClosedLoopNotch, WithoutTheNotchTheInclinedDoorDrifts) {
  // Shows the hold test can fail: with the notch off and no feed-forward the door rolls away.
  UserProfile off = Profile("no_notch");
  ImpedanceControllerParams p;
  p.scheme = Scheme::kOpenLoopForce;
  Loop loop(p, off, 0.6);
  loop.Incline(0.0, 5 * kDeg);
  loop.control = false;
  for (int i = 0; i < 5000; ++i) loop.Step(0.0);
  EXPECT_GT(std::abs(loop.angle() - 0.6), 0.05);
}

TEST(ClosedLoopNotch, ReleasesWithAPushAboveBreakawayAndHoldsBelow) {
  const double breakaway = DoorNotchParams{}.breakaway_torque;
  for (double push : {0.5 * breakaway, 2.0 * breakaway}) {
    Loop loop({}, Profile("default"), 0.72);  // a rest position of the plant's detent
    for (int i = 0; i < 300; ++i) loop.Step(0.0);
    ASSERT_TRUE(loop.controller->impedance().notch().engaged());
    double max_torque_rate = 0.0;
    double previous = loop.sent;
    for (int i = 0; i < 1000; ++i) {
      loop.Step(push);
      // Only while the notch lets go (breakaway 0.01 rad + fade 0.02 rad + a margin).
      if (loop.angle() < 0.72 + 0.04) {
        max_torque_rate = std::max(max_torque_rate, std::abs(loop.sent - previous) / kDt);
      }
      previous = loop.sent;
    }
    if (push < breakaway) {
      EXPECT_LT(std::abs(loop.angle() - 0.72), breakaway / DoorNotchParams{}.stiffness + 1e-3);
    } else {
      EXPECT_GT(loop.angle(), 0.77) << "released and moving";
      // Smooth: the notch's torque fades over fade_distance instead of jumping to zero.
      EXPECT_LT(max_torque_rate, 1500.0) << "Nm/s";
    }
  }
}

// With gravity feed-forward, the torque a hand needs to open the door slowly (0.2 rad/s from
// 0.3 to 0.9 rad) is the same on a level car and at 5 deg. The nominal model has the plant's
// mass, hinge and centre of gravity, so the only differences left are the one-cycle-late
// acceleration and the notch breaking at a slightly different moment: tolerance 0.3 Nm on the
// mean, against a gravity difference of several Nm that the test first shows is there.
double MeanOpeningTorque(double pitch, double roll, bool feed_forward) {
  Loop loop({}, Profile("default"), 0.3);
  loop.Incline(pitch, roll);
  if (!feed_forward) loop.control = false;
  auto hand = sim::VirtualHand::Create({.max_speed = 0.2});
  EXPECT_TRUE(hand);
  for (int i = 0; i < 300; ++i) loop.Step(0.0);
  hand->MoveTo(0.9);
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 6000; ++i) {
    const sim::HandOutput out = hand->Update(kDt, loop.angle(), loop.velocity());
    loop.Step(out.torque);
    if (loop.angle() > 0.4 && loop.angle() < 0.8) {
      sum += out.torque;
      ++n;
    }
  }
  EXPECT_GT(n, 1000);
  return sum / n;
}

TEST(ClosedLoopFeedForward, UserTorqueForASlowOpeningIsTheSameOnLevelAndInclinedCar) {
  const double level = MeanOpeningTorque(0.0, 0.0, true);
  const double passive_level = MeanOpeningTorque(0.0, 0.0, false);
  for (auto [pitch, roll] : {std::pair{5 * kDeg, 0.0}, {0.0, 5 * kDeg}, {0.0, -5 * kDeg}}) {
    const double inclined = MeanOpeningTorque(pitch, roll, true);
    const double passive_inclined = MeanOpeningTorque(pitch, roll, false);
    EXPECT_GT(std::abs(passive_inclined - passive_level), 2.0)
        << "without feed-forward the inclination is felt";
    EXPECT_NEAR(inclined, level, 0.3) << "pitch " << pitch << " roll " << roll;
  }
}

// Locking support: a door let go at a small closing speed near the lock reaches phi = 0
// inside the lock's window. The seal takes ~1.5 J (300 Nm * 0.015 rad / 3), more than the
// door's 0.5 J (0.35 rad/s)^2 at the window's middle, so without support such a door bounces
// off the seal and never latches.
double LatchingSpeed(const UserProfile& profile, double start, double speed, bool support,
                     bool* latched) {
  Loop loop({}, profile, start);
  loop.plant->Reset({start, speed, false});
  loop.control = support;
  double before = 0.0;
  for (int i = 0; i < 3000 && !loop.plant->state().latched; ++i) {
    before = loop.velocity();
    loop.Step(0.0);
  }
  *latched = loop.plant->state().latched;
  return -before;
}

TEST(ClosedLoopLockingSupport, DoorLetGoNearTheLockLatchesInsideTheSpeedWindow) {
  const LockingSupportParams window;
  for (const char* name : {"default", "light", "heavy"}) {
    for (double start : {0.08, 0.12}) {
      for (double speed : {-0.05, -0.1, -0.2, -0.4}) {
        bool latched = false;
        const double v = LatchingSpeed(Profile(name), start, speed, true, &latched);
        EXPECT_TRUE(latched) << name << " " << start << " " << speed;
        EXPECT_GE(v, window.speed_min) << name << " " << start << " " << speed;
        EXPECT_LE(v, window.speed_max) << name << " " << start << " " << speed;
      }
    }
  }
  bool latched = true;
  (void)LatchingSpeed(Profile("default"), 0.12, -0.2, false, &latched);
  EXPECT_FALSE(latched) << "without the support this door does not latch";
}

// Rendered mass: the controlled door must move like a plant whose inertia is m_rel J with
// gravity removed and the same synthetic damping. The one-cycle-late acceleration is the only
// difference: tolerance 5 % on the speed after a 0.3 s push.
double SpeedAfterPush(const UserProfile& profile, bool reference) {
  if (!reference) {
    Loop loop({}, profile, 0.3);
    for (int i = 0; i < 300; ++i) loop.Step(20.0);
    return loop.velocity();
  }
  // A door of m_rel times the mass and inertia (the plant insists on I >= m l^2), whose
  // gravity the reference removes exactly.
  sim::SwingDoorParams params = PlantParams();
  params.inertia *= profile.relative_mass;
  params.mass *= profile.relative_mass;
  auto plant = sim::SwingDoorPlant::Create(params, std::make_unique<HingeTorqueDrive>());
  EXPECT_TRUE(plant);
  plant->Reset({0.3, 0.0, false});
  const door_model::SwingDoorModel model = NominalModel(params);
  const SyntheticDamping damping{SyntheticDampingParams{}};
  for (int i = 0; i < 300; ++i) {
    const double command = -model.GravityTorque(plant->state().angle, {}) +
                           damping.Torque(plant->state().velocity, profile.damping);
    plant->Step(kDt, {.user_torque = 20.0, .actuator_command = command});
  }
  return plant->state().velocity;
}

TEST(ClosedLoopProfiles, ProfileSwitchChangesTheRenderedMassAndDamping) {
  double light = 0.0;
  double heavy = 0.0;
  for (const char* name : {"light", "default", "heavy", "undamped", "damped"}) {
    UserProfile p = Profile(name);
    p.door_notch = false;
    const double rendered = SpeedAfterPush(p, false);
    const double expected = SpeedAfterPush(p, true);
    EXPECT_NEAR(rendered, expected, 0.05 * expected) << name;
    if (p.name == "light") light = rendered;
    if (p.name == "heavy") heavy = rendered;
  }
  EXPECT_GT(light, 1.8 * heavy) << "0.6 J vs 1.4 J";
}

TEST(ClosedLoopProfiles, SwitchingTheProfileAtRunTimeTakesEffectAtOnce) {
  Loop loop({}, Profile("light"), 0.3);
  UserProfile heavy = Profile("heavy");
  for (int i = 0; i < 100; ++i) loop.Step(20.0);
  const double v_light = loop.velocity();
  loop.controller->SetProfile(heavy);
  for (int i = 0; i < 100; ++i) loop.Step(20.0);
  const double dv_heavy = loop.velocity() - v_light;
  EXPECT_LT(dv_heavy, 0.7 * v_light) << "the heavier door gains speed more slowly";
}

// Every scheme: a 35 Nm push for 0.3 s (above notch breakaway, friction and detent) moves
// the door, the command stays within the limit, the speed stays below 1.5 times the push's
// impulse over J (10.5 Nms / 14.4 kg m^2 = 0.73 rad/s), nothing oscillates, and the door comes
// to rest within the door's range when the user has let go.
TEST(ClosedLoopSchemes, EachSchemeGivesABoundedStableStepResponse) {
  for (Scheme scheme : {Scheme::kOpenLoopForce, Scheme::kForceFeedbackPd,
                        Scheme::kPositionBasedForceFeedback, Scheme::kPositionBasedForceObserver}) {
    ImpedanceControllerParams p;
    p.scheme = scheme;
    Loop loop(p, Profile("default"), 0.4);
    double max_speed = 0.0;
    double max_torque = 0.0;
    double max_angle = 0.0;
    int reversals = 0;
    double previous_v = 0.0;
    for (int i = 0; i < 10000; ++i) {
      const double user = loop.time > 0.5 && loop.time < 0.8 ? 35.0 : 0.0;
      loop.Step(user);
      ASSERT_TRUE(std::isfinite(loop.last.torque)) << ToString(scheme);
      max_speed = std::max(max_speed, std::abs(loop.velocity()));
      max_torque = std::max(max_torque, std::abs(loop.last.torque));
      max_angle = std::max(max_angle, loop.angle());
      if (loop.time > 0.8 && std::abs(loop.velocity()) > 0.01 && loop.velocity() * previous_v < 0)
        ++reversals;
      if (std::abs(loop.velocity()) > 0.01) previous_v = loop.velocity();
    }
    EXPECT_LE(max_torque, p.torque_limit) << ToString(scheme);
    EXPECT_LT(max_speed, 1.5 * 35.0 * 0.3 / 14.38) << ToString(scheme);
    EXPECT_GT(max_angle, 0.41) << ToString(scheme) << " moved by the push (> 11 mm at the handle)";
    EXPECT_LT(max_angle, 1.2) << ToString(scheme);
    EXPECT_LT(std::abs(loop.velocity()), 0.01) << ToString(scheme) << " at rest at the end";
    EXPECT_LE(reversals, 2) << ToString(scheme) << " no sustained oscillation";
  }
}

// The inertia terms need phi_ddot, which an estimator delivers late and noisy. With a 5 Hz
// first-order lag and 0.3 rad/s^2 of white noise on it, every rendered mass (including the
// light 0.6, i.e. 40 % positive acceleration feedback) stays stable: the speed after a push
// stays within 10 % of the one with the ideal estimate and the door comes to rest.
TEST(ClosedLoopProfiles, RenderedMassStaysStableWithALateNoisyAccelerationEstimate) {
  for (const char* name : {"light", "default", "heavy"}) {
    double max_speed[2] = {0.0, 0.0};
    for (int lagged = 0; lagged < 2; ++lagged) {
      Loop loop({}, Profile(name), 0.4);
      std::mt19937 rng(7);
      std::normal_distribution<double> noise(0.0, 0.3);
      double estimate = 0.0;
      for (int i = 0; i < 6000; ++i) {
        const double user = loop.time > 0.5 && loop.time < 1.0 ? 40.0 : 0.0;
        if (lagged) {
          estimate +=
              kDt * 2.0 * 3.14159 * 5.0 * (loop.plant->acceleration() + noise(rng) - estimate);
          loop.previous_acceleration = estimate;
        }
        loop.Step(user);
        max_speed[lagged] = std::max(max_speed[lagged], std::abs(loop.velocity()));
      }
      EXPECT_LT(std::abs(loop.velocity()), 0.01) << name << " at rest at the end";
    }
    EXPECT_NEAR(max_speed[1], max_speed[0], 0.1 * max_speed[0]) << name;
  }
}

// Force feedback (5.21) against a drive with 3 Nm of Coulomb friction (the spindle's ~2.2 Nm
// plus margin): the error between desired and delivered torque falls from the friction f in
// open loop to f / (1 + K_p) with the PD loop (steady state of e = tau_r - (tau_c - f)).
double MeanRenderingError(Scheme scheme) {
  ImpedanceControllerParams p;
  p.scheme = scheme;
  Loop loop(p, Profile("no_notch"), 0.3);
  loop.actuator_friction = 3.0;
  auto hand = sim::VirtualHand::Create({.max_speed = 0.3});
  EXPECT_TRUE(hand);
  hand->MoveTo(0.9);
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 4000; ++i) {
    loop.Step(hand->Update(kDt, loop.angle(), loop.velocity()).torque);
    if (loop.angle() > 0.4 && loop.angle() < 0.8 && loop.velocity() > 0.1) {
      sum += std::abs(loop.last.desired_torque - loop.delivered);
      ++n;
    }
  }
  EXPECT_GT(n, 500);
  return sum / n;
}

TEST(ClosedLoopSchemes, ForceFeedbackPdRejectsTheDrivesFriction) {
  const double open = MeanRenderingError(Scheme::kOpenLoopForce);
  const double closed = MeanRenderingError(Scheme::kForceFeedbackPd);
  EXPECT_NEAR(open, 3.0, 0.3);
  EXPECT_NEAR(closed, 3.0 / (1.0 + ForceFeedbackParams{}.kp), 0.3);
}

}  // namespace
}  // namespace activedoor::impedance_control::testing

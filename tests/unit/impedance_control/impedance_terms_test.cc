// The pieces of the impedance law against their equations (no plant).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "activedoor/impedance_control/impedance_controller.h"
#include "activedoor/impedance_control/model_feed_forward.h"
#include "activedoor/impedance_control/synthetic_damping.h"
#include "activedoor/impedance_control/variable_door_stop.h"

namespace activedoor::impedance_control {
namespace {

constexpr double kDt = 1e-3;

DoorState At(double position, double velocity = 0.0) {
  return {.position = position, .velocity = velocity, .acceleration = 0.0, .inclination = {}};
}

TEST(SyntheticDamping, IsMinusDTimesSpeedOutsideTheSmallSpeedBand) {
  const SyntheticDamping damping{SyntheticDampingParams{}};
  const double v_th = damping.params().threshold_speed;
  for (double d : {0.0, 5.0, 8.0}) {
    for (double v : {v_th, 0.1, 0.5, 1.0, 2.0}) {
      EXPECT_DOUBLE_EQ(damping.Torque(v, d), -d * v) << d << " " << v;
      EXPECT_DOUBLE_EQ(damping.Torque(-v, d), d * v) << d << " " << -v;
    }
  }
}

TEST(SyntheticDamping, IsContinuousThroughZeroWithAFiniteSlope) {
  const SyntheticDamping damping{SyntheticDampingParams{}};
  const SyntheticDampingParams& p = damping.params();
  const double d = 5.0;
  // Steepest slope of the law: d + tau_s / v_s near zero speed. A step of h in speed may then
  // change the torque by at most that slope times h: no jump anywhere, none at zero either.
  const double slope = d + p.stiction_torque / p.slope_speed;
  const double h = 1e-5;
  double worst = 0.0;
  for (double v = -0.2; v < 0.2; v += h) {
    worst = std::max(worst, std::abs(damping.Torque(v + h, d) - damping.Torque(v, d)) / h);
  }
  EXPECT_LE(worst, slope * 1.0001);
  EXPECT_DOUBLE_EQ(damping.Torque(0.0, d), 0.0);
  // The synthesized static friction reaches tau_s at v_s and opposes the motion.
  EXPECT_NEAR(damping.Torque(p.slope_speed, d), -p.stiction_torque - d * p.slope_speed, 1e-12);
  EXPECT_NEAR(damping.Torque(-p.slope_speed, d), p.stiction_torque + d * p.slope_speed, 1e-12);
}

TEST(ModelFeedForward, CompensatesGravityFullyAndFortyPercentOfTheInertia) {
  const door_model::SwingDoorModel model;
  const ModelFeedForward ff(model, {});
  const door_model::Inclination incl{.pitch = 0.05, .roll = -0.08};
  const DoorState s{.position = 0.7, .velocity = 0.3, .acceleration = 2.0, .inclination = incl};
  const FeedForwardTorques t = ff.Torque(s);
  EXPECT_DOUBLE_EQ(t.gravity, -model.GravityTorque(0.7, incl));
  EXPECT_DOUBLE_EQ(t.inertia, 0.4 * model.inertia() * 2.0);
  EXPECT_NE(t.gravity, 0.0);
  // No friction compensation: the torque does not depend on the direction of motion.
  DoorState reverse = s;
  reverse.velocity = -0.3;
  EXPECT_DOUBLE_EQ(ff.Torque(reverse).Total(), t.Total());
}

TEST(VariableDoorStop, CurveFollowsTheConstantDecelerationTrajectory) {
  EXPECT_DOUBLE_EQ(VariableDoorStop::CurveSpeed(0.5, 1.0, 1.75), std::sqrt(2 * 1.75 * 0.5));
  EXPECT_DOUBLE_EQ(VariableDoorStop::CurveSpeed(1.0, 1.0, 1.75), 0.0);
  EXPECT_DOUBLE_EQ(VariableDoorStop::CurveSpeed(1.1, 1.0, 1.75), 0.0);
}

TEST(VariableDoorStop, FreeBelowTheCurveBrakesBeyondItAndNeverPushes) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const DoorStopSettings set{};
  const double limit = 1.0;
  const double phi_stop = limit - stop.params().margin;
  const double v_c = VariableDoorStop::CurveSpeed(0.5, phi_stop, set.max_deceleration);
  EXPECT_DOUBLE_EQ(stop.Step(At(0.5, v_c - 0.15), limit, set, kDt), 0.0);
  // Beyond: K_d on the velocity error plus the deceleration to rest at phi_stop.
  const double v = v_c + 0.2;
  EXPECT_NEAR(stop.Step(At(0.5, v), limit, set, kDt),
              -set.stop_damping * 0.2 - 14.38 * v * v / (2.0 * (phi_stop - 0.5)), 1e-9);
  EXPECT_DOUBLE_EQ(stop.Step(At(0.5, -1.0), limit, set, kDt), 0.0);
}

TEST(VariableDoorStop, HoldsForTheReleaseTimeThenReleasesToPureDamping) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const DoorStopSettings set{.max_deceleration = 1.75, .stop_damping = 150, .release_time = 0.5};
  const double limit = 1.0;
  const double phi_stop = limit - stop.params().margin;
  const DoorState at_rest = At(phi_stop - 0.01);
  (void)stop.Step(at_rest, limit, set, kDt);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kHolding);
  for (int i = 0; i < 490; ++i) (void)stop.Step(at_rest, limit, set, kDt);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kHolding);
  // Holding: the wall resists a violation.
  EXPECT_LT(stop.Step(At(phi_stop + 0.01, 0.0), limit, set, kDt), -20.0);
  for (int i = 0; i < 20; ++i) (void)stop.Step(at_rest, limit, set, kDt);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kReleased);
  // Released: no wall, only damping against further opening.
  EXPECT_DOUBLE_EQ(stop.Step(At(phi_stop + 0.01, 0.0), limit, set, kDt), 0.0);
  EXPECT_DOUBLE_EQ(stop.Step(At(phi_stop + 0.01, 0.1), limit, set, kDt), -15.0);
}

TEST(VariableDoorStop, RetractsWhenTheUserReversesDuringTheHold) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const DoorStopSettings set{};
  const double phi_stop = 1.0 - stop.params().margin;
  (void)stop.Step(At(phi_stop - 0.01, 0.0), 1.0, set, kDt);
  ASSERT_EQ(stop.phase(), VariableDoorStop::Phase::kHolding);
  (void)stop.Step(At(phi_stop - 0.01, -0.2), 1.0, set, kDt);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kArmed);
}

TEST(VariableDoorStop, DoorAlreadyBeyondANewObstacleIsDampedNotPushedShut) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  EXPECT_DOUBLE_EQ(stop.Step(At(0.9, 0.0), 0.6, {}, kDt), 0.0);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kReleased);
  EXPECT_LT(stop.Step(At(0.9, 0.1), 0.6, {}, kDt), 0.0);
}

// Beyond phi_stop the wall is -K_w x - K_v v near the line, and its spring part is limited to
// K_v v_ret: it holds a push of up to 50 Nm, and pushes a door back no faster than v_ret.
TEST(VariableDoorStop, WallHoldsAPushButReturnsTheDoorNoFasterThanTheReturnSpeed) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const VariableDoorStopParams& p = stop.params();
  const DoorStopSettings set{};
  const double limit = 1.0;
  const double phi_stop = limit - p.margin;
  (void)stop.Step(At(phi_stop - 0.2, 0.5), limit, set, kDt);
  (void)stop.Step(At(phi_stop + 0.001, 0.5), limit, set, kDt);  // pushed through
  ASSERT_TRUE(stop.correcting());
  const double x = 0.004;  // below the spring's limit v_ret K_v / K_w = 0.0167 rad
  EXPECT_NEAR(stop.Step(At(phi_stop + x, 0.0), limit, set, kDt), -p.wall_stiffness * x, 1e-9);
  EXPECT_NEAR(stop.Step(At(phi_stop + 0.1, 0.0), limit, set, kDt), -p.wall_damping * p.return_speed,
              1e-9);
  // Returning at v_ret: no more push; faster (a rebound): braked.
  EXPECT_NEAR(stop.Step(At(phi_stop + 0.1, -p.return_speed), limit, set, kDt), 0.0, 1e-9);
  EXPECT_GT(stop.Step(At(phi_stop + 0.1, -0.5), limit, set, kDt), 0.0);
}

// The "new obstacle" rule (a door beyond phi_stop that is closing gets no wall) must not take
// a door the user pushed through: turning back, it is returned, not released and re-armed
// into a wall that throws it shut.
TEST(VariableDoorStop, DoorPushedThroughAndTurningBackIsReturnedNotThrownShut) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const DoorStopSettings set{};
  const double limit = 1.0;
  const double phi_stop = limit - stop.params().margin;
  for (double phi = phi_stop - 0.2; phi < phi_stop + 0.1; phi += 0.002) {
    (void)stop.Step(At(phi, 1.0), limit, set, kDt);
  }
  for (int i = 0; i < 100; ++i) {
    const double torque = stop.Step(At(phi_stop + 0.1, -0.3), limit, set, kDt);
    EXPECT_NE(stop.phase(), VariableDoorStop::Phase::kReleased);
    EXPECT_GT(torque, 0.0) << "closing at 0.3 rad/s, faster than the return: braked";
  }
  // A door at rest this far out is pushed back with at most K_v v_ret.
  EXPECT_GE(stop.Step(At(phi_stop + 0.1, 0.0), limit, set, kDt),
            -stop.params().wall_damping * stop.params().return_speed - 1e-9);
}

// An obstacle closing in on a door at rest (phi_obs sinks below it a millimetre a cycle, as a
// moving obstacle would make it): the stop never pushes the door away towards closed and never
// brakes a user pulling it closed; it only brakes an opening.
TEST(VariableDoorStop, ObstacleMovingOntoADoorAtRestDoesNotPushItShut) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const double phi = 0.9;
  for (double limit = 1.0; limit > phi + stop.params().margin - 0.04; limit -= 0.001) {
    EXPECT_DOUBLE_EQ(stop.Step(At(phi, 0.0), limit, {}, kDt), 0.0) << "limit " << limit;
    EXPECT_FALSE(stop.correcting());
  }
  const double limit = phi + stop.params().margin - 0.04;  // 0.04 rad beyond phi_stop
  EXPECT_DOUBLE_EQ(stop.Step(At(phi, -0.2), limit, {}, kDt), 0.0);
  EXPECT_LT(stop.Step(At(phi, 0.2), limit, {}, kDt), 0.0);
}

// Pushed farther than return_range beyond phi_stop, the door is left where it rests.
TEST(VariableDoorStop, DoorPushedFartherThanTheReturnRangeIsLeftWhereItRests) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const VariableDoorStopParams& p = stop.params();
  const double limit = 1.0;
  const double phi_stop = limit - p.margin;
  for (double phi = phi_stop - 0.1; phi < phi_stop + p.return_range + 0.05; phi += 0.002) {
    (void)stop.Step(At(phi, 1.0), limit, {}, kDt);
  }
  EXPECT_DOUBLE_EQ(stop.Step(At(phi_stop + p.return_range + 0.05, 0.0), limit, {}, kDt), 0.0);
  EXPECT_EQ(stop.phase(), VariableDoorStop::Phase::kReleased);
}

// After the door went through phi_stop, a closing motion is braked inside phi_stop too, until
// the door has rested settle_time; then a closing (the user's) is free again.
TEST(VariableDoorStop, ReboundGuardBrakesClosingUntilTheDoorRests) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const VariableDoorStopParams& p = stop.params();
  const double limit = 1.0;
  const double phi_stop = limit - p.margin;
  (void)stop.Step(At(phi_stop - 0.01, 0.5), limit, {}, kDt);
  (void)stop.Step(At(phi_stop + 0.01, 0.5), limit, {}, kDt);
  EXPECT_NEAR(stop.Step(At(phi_stop - 0.05, -0.4), limit, {}, kDt), p.wall_damping * 0.4, 1e-9);
  EXPECT_TRUE(stop.rebound_guard());
  EXPECT_TRUE(stop.correcting());
  const int settle = static_cast<int>(std::ceil(p.settle_time / kDt)) + 1;
  for (int i = 0; i < settle; ++i) (void)stop.Step(At(phi_stop - 0.05, 0.0), limit, {}, kDt);
  EXPECT_FALSE(stop.rebound_guard());
  EXPECT_DOUBLE_EQ(stop.Step(At(phi_stop - 0.06, -0.4), limit, {}, kDt), 0.0);
}

// Full brake from the first cycle in which the drive's own stopping distance, v t_d + v^2 /
// (2 tau_lim / J), reaches the free angle to phi_limit (not to phi_stop).
TEST(VariableDoorStop, AsksForTheFullBrakeWhenTheDrivesStoppingDistanceReachesPhiObs) {
  VariableDoorStop stop{VariableDoorStopParams{}, 14.38, 50.0};
  const double v = 2.0;
  const double distance = v * stop.params().brake_dead_time + v * v / (2.0 * 50.0 / 14.38);
  EXPECT_NEAR(stop.FullBrakeDistance(v), distance, 1e-12);
  const double limit = 1.0;
  const DoorStopSettings hard{.max_deceleration = 10.0, .stop_damping = 150, .release_time = 0.5};
  (void)stop.Step(At(limit - distance - 0.01, v), limit, hard, kDt);
  EXPECT_FALSE(stop.full_brake());
  (void)stop.Step(At(limit - distance + 0.001, v), limit, hard, kDt);
  EXPECT_TRUE(stop.full_brake());
  // The controller then commands the limit, whatever the other terms say.
  const door_model::SwingDoorModel model;
  UserProfile profile = *FindUserProfile("default");
  profile.max_deceleration = 10.0;
  ImpedanceController c(model, {}, profile);
  ControllerInput in;
  in.obstacle_position = limit;
  in.state = At(limit - distance - 0.2, v);
  EXPECT_FALSE(c.Step(in).full_brake);
  in.state = At(limit - distance + 0.001, v);
  const ControllerOutput out = c.Step(in);
  EXPECT_TRUE(out.full_brake);
  EXPECT_DOUBLE_EQ(out.torque, -c.params().torque_limit);
}

TEST(DoorNotch, EngagesAtStandstillWhereverTheDoorStopsAndFadesOutBeyondBreakaway) {
  DoorNotch notch{DoorNotchParams{}};
  const DoorNotchParams& p = notch.params();
  for (int i = 0; i < 200; ++i) (void)notch.Step(At(0.4321), true, kDt);
  ASSERT_TRUE(notch.engaged());
  EXPECT_DOUBLE_EQ(notch.reference(), 0.4321);
  const double breakaway = p.breakaway_torque / p.stiffness;
  EXPECT_NEAR(notch.Step(At(0.4321 + 0.5 * breakaway), true, kDt), -0.5 * p.breakaway_torque, 1e-9);
  EXPECT_NEAR(notch.Step(At(0.4321 + breakaway), true, kDt), -p.breakaway_torque, 1e-9);
  // Halfway through the fade: half the breakaway torque, continuous.
  EXPECT_NEAR(notch.Step(At(0.4321 + breakaway + 0.5 * p.fade_distance), true, kDt),
              -0.5 * p.breakaway_torque, 1e-9);
  EXPECT_DOUBLE_EQ(notch.Step(At(0.4321 + breakaway + p.fade_distance), true, kDt), 0.0);
  EXPECT_FALSE(notch.engaged());
  // Moving doors do not engage it; disabled (profile notch off) gives nothing.
  for (int i = 0; i < 500; ++i) (void)notch.Step(At(0.5, 0.1), true, kDt);
  EXPECT_FALSE(notch.engaged());
  for (int i = 0; i < 500; ++i) (void)notch.Step(At(0.5), false, kDt);
  EXPECT_FALSE(notch.engaged());
}

TEST(LockingSupport, ReferenceSpeedCarriesTheSealEnergyToTheWindowMiddle) {
  const LockingSupportParams p;
  const double inertia = 14.38;
  LockingSupport lock(p, inertia);
  const double v_r = lock.ReferenceSpeed();
  const double mid = 0.5 * (p.speed_min + p.speed_max);
  EXPECT_NEAR(0.5 * inertia * v_r * v_r - p.seal_energy, 0.5 * inertia * mid * mid, 1e-9);
  // Only while closing inside the zone.
  EXPECT_DOUBLE_EQ(lock.Step(At(0.2, -0.2)), 0.0);
  EXPECT_DOUBLE_EQ(lock.Step(At(0.1, 0.2)), 0.0);
  EXPECT_LT(lock.Step(At(0.05, -0.1)), 0.0);
  EXPECT_GT(lock.Step(At(0.05, -1.5)), 0.0) << "brakes a slammed door";
}

TEST(LockingSupport, NotPermittedItNeitherEngagesNorActs) {
  LockingSupport lock(LockingSupportParams{}, 14.38);
  EXPECT_DOUBLE_EQ(lock.Step(At(0.05, -0.1), false), 0.0);
  EXPECT_FALSE(lock.engaged());
  EXPECT_LT(lock.Step(At(0.05, -0.1), true), 0.0);
  EXPECT_DOUBLE_EQ(lock.Step(At(0.05, -0.1), false), 0.0) << "lets go when it loses permission";
  EXPECT_FALSE(lock.engaged());
}

TEST(UserProfiles, NamedProfilesSpanTheStudyGridOfTable55) {
  const auto reference = FindUserProfile("default");
  ASSERT_TRUE(reference);
  EXPECT_EQ(reference->relative_mass, 1.0);
  EXPECT_EQ(reference->damping, 5.0);
  EXPECT_TRUE(reference->door_notch);
  EXPECT_EQ(reference->max_deceleration, 1.75);
  EXPECT_EQ(reference->stop_damping, 150.0);
  EXPECT_EQ(reference->release_time, 0.5);
  EXPECT_EQ(FindUserProfile("light")->relative_mass, 0.6);
  EXPECT_EQ(FindUserProfile("heavy")->relative_mass, 1.4);
  EXPECT_EQ(FindUserProfile("undamped")->damping, 0.0);
  EXPECT_EQ(FindUserProfile("damped")->damping, 8.0);
  EXPECT_EQ(FindUserProfile("gentle_stop")->max_deceleration, 1.0);
  EXPECT_EQ(FindUserProfile("gentle_stop")->stop_damping, 75.0);
  EXPECT_EQ(FindUserProfile("gentle_stop")->release_time, 1.5);
  EXPECT_FALSE(FindUserProfile("no_notch")->door_notch);
  EXPECT_FALSE(FindUserProfile("turbo"));
  for (const UserProfile& p : NamedUserProfiles()) EXPECT_EQ(CheckUserProfile(p), "") << p.name;
}

TEST(UserProfiles, BadValueIsAnErrorNamingTheField) {
  UserProfile p;
  p.relative_mass = 0.2;
  EXPECT_NE(CheckUserProfile(p).find("relative_mass = 0.2"), std::string::npos);
  p = {};
  p.max_deceleration = 0.0;
  EXPECT_NE(CheckUserProfile(p).find("max_deceleration"), std::string::npos);
}

TEST(ImpedanceControllerParams, SchemesParseByNameAndBadParametersAreNamed) {
  for (Scheme s : {Scheme::kOpenLoopForce, Scheme::kForceFeedbackPd,
                   Scheme::kPositionBasedForceFeedback, Scheme::kPositionBasedForceObserver}) {
    EXPECT_EQ(ParseScheme(ToString(s)), s);
  }
  EXPECT_FALSE(ParseScheme("admittance"));
  EXPECT_EQ(ImpedanceControllerParams{}.scheme, Scheme::kForceFeedbackPd);
  ImpedanceControllerParams p;
  EXPECT_EQ(CheckImpedanceControllerParams(p), "");
  p.feed_forward.inertia_compensation = 1.0;
  EXPECT_NE(CheckImpedanceControllerParams(p).find("inertia_compensation = 1"), std::string::npos);
  p = {};
  p.impedance.lock.speed_max = 0.05;
  EXPECT_NE(CheckImpedanceControllerParams(p).find("lock_speed_max"), std::string::npos);
  p = {};
  p.impedance.stop.return_speed = 2.0 * p.impedance.stop.retract_speed;
  EXPECT_NE(CheckImpedanceControllerParams(p).find("stop_return_speed = 0.2"), std::string::npos);
}

TEST(ImpedanceController, ForceFeedbackClosesOnTheMeasuredActuatorTorque) {
  const door_model::SwingDoorModel model;
  ImpedanceControllerParams p;
  p.scheme = Scheme::kForceFeedbackPd;
  ImpedanceController c(model, p, *FindUserProfile("no_notch"));
  ControllerInput in;
  in.state = At(0.5, 0.5);
  const double desired = c.Step(in).desired_torque;
  // The drive delivers 2 Nm less than asked (actuator friction): the PD adds K_p * 2 Nm.
  in.measured_actuator_torque = desired - 2.0;
  ControllerOutput out = c.Step(in);
  out = c.Step(in);
  EXPECT_NEAR(out.torque - out.desired_torque, p.force_feedback.kp * 2.0, 1e-6);
  // Without a measurement it is the open-loop law.
  in.measured_actuator_torque.reset();
  out = c.Step(in);
  EXPECT_DOUBLE_EQ(out.torque, out.desired_torque);
}

TEST(ImpedanceController, CommandIsLimitedAndReportsTheExpectedCurrent) {
  const door_model::SwingDoorModel model;
  ImpedanceControllerParams p;
  p.torque_limit = 10.0;
  ImpedanceController c(model, p, *FindUserProfile("default"));
  ControllerInput in;
  in.state = At(0.5, 1.5);
  in.obstacle_position = 0.6;  // far beyond the curve: the stop brakes hard
  const ControllerOutput out = c.Step(in);
  EXPECT_DOUBLE_EQ(out.torque, -10.0);
  EXPECT_TRUE(out.saturated);
  EXPECT_DOUBLE_EQ(out.expected_current, c.actuator_model().Current(-10.0, 0.5, 1.5));
}

}  // namespace
}  // namespace activedoor::impedance_control

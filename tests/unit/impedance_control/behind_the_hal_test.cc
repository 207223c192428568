// door.impedance_control on the real data path in lock-step: sim.door_ecus (detailed plant,
// sensors with noise, drive ECU) on an in-process CAN bus, hal.door_hal (decoding, safety
// gate), door.state_estimation (EKF and torque observer) and the law on top; a stand-in for
// the state machine publishes HAND_MODE and the collision state. Proves the law works on
// estimated, noisy, quantised and delayed signals, not only on the true state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/impedance_control/impedance_control_component.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/sim/ecus/door_ecus.h"
#include "activedoor/state_estimation/state_estimator.h"
#include "test_components.h"

namespace activedoor::impedance_control {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::LockstepWorld;

class HandModeFeeder final : public runtime::Component {
 public:
  explicit HandModeFeeder(runtime::ComponentContext c) : Component(std::move(c)) {}
  double obstacle = 1.2;  // [rad]

 private:
  void Tick() {
    msg::DoorMode m;
    m.state(msg::MODE_HAND_MODE);
    m.active_law(msg::LAW_IMPEDANCE_CONTROL);
    (void)mode_.Publish(m);
    msg::CollisionState c;
    c.max_collision_free_position({obstacle});
    c.obstacles_known(true);  // no obstacle near, data fresh
    c.minimum_distance(10.0);
    c.door_estimate_stamp_ns(static_cast<unsigned long long>(Now().count()));
    (void)collision_.Publish(c);
  }
  runtime::Output<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Output<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

struct Stack {
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"impedance_control_test", bus};
  LockstepWorld w;
  sim::ecus::DoorEcus& ecus;
  HandModeFeeder& feeder;
  ImpedanceControlComponent& control;

  Stack()
      : ecus(w.Add<sim::ecus::DoorEcus>("ecus", {{"can_interface", "inproc:impedance_control_test"},
                                                 {"initial_angle", "0.5"},
                                                 {"inclination_roll", "0.0873"},  // 5 deg
                                                 {"seed", "5"}})),
        feeder((w.Add<hal::DoorHal>("hal", {{"can_interface", "inproc:impedance_control_test"},
                                            {"door_lock", "false"}}),
                w.Add<HandModeFeeder>("feeder"))),
        control((w.Add<state_estimation::StateEstimator>("estimator"),
                 w.Add<ImpedanceControlComponent>("impedance"))) {}

  // The simulated ECUs take the user's hand as their input.
  sim::ecus::DoorEcuSimulator& simulator() {
    return const_cast<sim::ecus::DoorEcuSimulator&>(*ecus.simulator());
  }
  const sim::SwingDoorState& door() { return simulator().plant().state(); }
  void User(double torque) { simulator().SetUserContact({torque, std::abs(torque) / 1.1}); }
};

TEST(ImpedanceControlBehindTheHal, NotchHoldsTheDoorOnAFiveDegreeRollAndAPushMovesIt) {
  Stack s;
  ASSERT_TRUE(s.w.executor.ActivateAll());
  s.w.loop.RunFor(1s);  // the estimate converges, the notch engages
  const double rest = s.door().angle;
  double drift = 0.0;
  for (int i = 0; i < 5000; ++i) {
    s.w.loop.RunFor(1ms);
    drift = std::max(drift, std::abs(s.door().angle - rest));
  }
  // Residual at 0.5 rad: the plant's detent (~14 Nm closing) minus 6 Nm dry friction against
  // the 1500 Nm/rad notch: 5 mrad, plus the estimate's noise.
  EXPECT_LT(drift, 0.006) << "rad over 5 s";
  EXPECT_TRUE(s.control.controller()->impedance().notch().engaged());
  s.User(40.0);  // above breakaway
  s.w.loop.RunFor(500ms);
  s.User(0.0);
  s.w.loop.RunFor(3s);
  EXPECT_GT(s.door().angle, rest + 0.05) << "the push opened the door further";
  EXPECT_NEAR(s.door().velocity, 0.0, 1e-3) << "and it came to rest again";
}

// The user throws the door open from near the lock with 90 N at the outer handle (99 Nm, the
// most a user applies, 4.2.1.1) and lets go at 0.4 rad; the collision check reports an
// obstacle at 1.1 rad just then. At ~2 rad/s the door carries ~29 J, which 50 Nm of drive
// (the hal's default limit, reached after the 2000 Nm/s rate limit's 25 ms) and 4 Nm of
// hinge friction take out in ~0.6 rad: it must come to rest before 1.1 rad. (An obstacle
// closer than that braking distance cannot be respected with 50 Nm, by any law.)
TEST(ImpedanceControlBehindTheHal, DoorSwungAtTwoRadPerSecondStopsBeforeTheObstacle) {
  Stack s;
  ASSERT_TRUE(s.w.executor.ActivateAll());
  s.w.loop.RunFor(1s);
  s.User(-40.0);  // bring it near the lock first
  for (int i = 0; i < 3000 && s.door().angle > 0.08; ++i) s.w.loop.RunFor(1ms);
  s.User(99.0);
  double max_angle = 0.0;
  double peak_speed = 0.0;
  for (int i = 0; i < 4000; ++i) {
    if (s.door().angle > 0.4) {
      s.User(0.0);
      s.feeder.obstacle = 1.1;
    }
    s.w.loop.RunFor(1ms);
    max_angle = std::max(max_angle, s.door().angle);
    peak_speed = std::max(peak_speed, s.door().velocity);
  }
  EXPECT_GT(peak_speed, 1.7) << "rad/s: the door really was swung";
  EXPECT_LT(max_angle, 1.1);
  EXPECT_GT(max_angle, 0.95) << "the stop is at the obstacle, not far before it";
}

TEST(ImpedanceControlBehindTheHal, DoorClosedByHandLatchesInsideTheLockWindow) {
  Stack s;
  ASSERT_TRUE(s.w.executor.ActivateAll());
  s.w.loop.RunFor(1s);
  s.User(-30.0);
  double before = 0.0;
  for (int i = 0; i < 4000 && !s.door().latched; ++i) {
    if (s.door().angle < 0.2) s.User(0.0);  // lets go near the lock
    before = s.door().velocity;
    s.w.loop.RunFor(1ms);
  }
  ASSERT_TRUE(s.door().latched);
  const LockingSupportParams window;
  EXPECT_GE(-before, window.speed_min);
  EXPECT_LE(-before, window.speed_max);
}

}  // namespace
}  // namespace activedoor::impedance_control

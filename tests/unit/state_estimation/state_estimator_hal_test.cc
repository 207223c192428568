// door.state_estimation behind the real data path in lock-step: sim.door_ecus (the detailed
// plant, its sensors and the drive ECU) on an in-process CAN bus, hal.door_hal decoding the
// frames into sensor_frame, the estimator on top. A stand-in controller drives the door with a
// torque through the hal's safety gate. Proves that the estimator reads the hal's frames as
// the simulated ECUs mean them (encoder count convention, inclination units, valid bits) by
// comparing its estimate with the plant's true state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/hal/in_process_buses.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/sim/ecus/door_ecus.h"
#include "activedoor/state_estimation/state_estimator.h"
#include "test_components.h"

namespace activedoor::state_estimation {
namespace {

using namespace std::chrono_literals;
using activedoor::testing::HalDriver;
using activedoor::testing::LockstepWorld;

class Recorder final : public runtime::Component {
 public:
  Recorder(runtime::ComponentContext c, const sim::ecus::DoorEcus* ecus)
      : Component(std::move(c)), ecus_(ecus) {}
  double sum_velocity_error_sq = 0.0;
  double sum_angle_error_sq = 0.0;
  int compared = 0;
  bool comparing = false;
  std::optional<msg::DoorEstimate> last;
  double peak_speed = 0.0;
  double largest_angle = 0.0;

 private:
  void OnEstimate(const msg::DoorEstimate& e) {
    last = e;
    if (!e.valid() || !comparing) return;
    // The estimate refers to the frame the ECUs sent in the same millisecond; the plant has
    // not stepped since (the ECUs step once per 1 ms cycle).
    const auto& truth = ecus_->simulator()->plant().state();
    sum_velocity_error_sq += std::pow(e.velocity()[0] - truth.velocity, 2);
    sum_angle_error_sq += std::pow(e.position()[0] - truth.angle, 2);
    ++compared;
    peak_speed = std::max(peak_speed, std::abs(truth.velocity));
    largest_angle = std::max(largest_angle, truth.angle);
  }
  const sim::ecus::DoorEcus* ecus_;
  runtime::Input<msg::DoorEstimate> in_{*this, "door_estimate", "control",
                                        [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
};

TEST(StateEstimatorBehindTheHal, TracksTheSimulatedDoorDrivenThroughCan) {
  can::InProcessBus bus;
  hal::ScopedInProcessBus registration{"state_estimation_test", bus};
  LockstepWorld w;
  auto& ecus =
      w.Add<sim::ecus::DoorEcus>("ecus", {{"can_interface", "inproc:state_estimation_test"},
                                          {"initial_angle", "0.35"},
                                          {"inclination_roll", "0.0873"},
                                          {"seed", "5"}});
  w.Add<hal::DoorHal>("hal",
                      {{"can_interface", "inproc:state_estimation_test"}, {"torque_limit", "40"}});
  auto& controller = w.Add<HalDriver>("controller");
  auto& estimator = w.Add<StateEstimator>("estimator");
  auto& recorder = w.Add<Recorder>("recorder", {}, 1, &ecus);
  ASSERT_TRUE(w.executor.ActivateAll());

  // Settle: the first inclination reading (10 Hz slow frame, 0.1 deg noise) leaves an error of
  // g.t(phi) that the accelerometer-offset state takes a few hundred ms to learn.
  w.loop.RunFor(500ms);
  ASSERT_TRUE(recorder.last && recorder.last->valid());
  recorder.comparing = true;
  controller.torque = 20.0;  // open, then brake and close; stays clear of the end stop
  w.loop.RunFor(600ms);
  controller.torque = -15.0;
  w.loop.RunFor(700ms);

  ASSERT_GT(recorder.compared, 1000);
  const double velocity_rms = std::sqrt(recorder.sum_velocity_error_sq / recorder.compared);
  const double angle_rms = std::sqrt(recorder.sum_angle_error_sq / recorder.compared);
  std::printf(
      "behind the hal: velocity rms %.5f rad/s, angle rms %.2e rad, peak speed %.2f "
      "rad/s, largest angle %.3f rad\n",
      velocity_rms, angle_rms, recorder.peak_speed, recorder.largest_angle);
  // The same bounds as on the recorded swing (DoorEkf tests): the encoder's 10 ms difference
  // and two encoder steps.
  const double step = 2.0 * std::numbers::pi / 48000.0;
  EXPECT_LT(velocity_rms, step / std::sqrt(6.0) / 0.01);
  EXPECT_LT(angle_rms, 2.0 * step);
  EXPECT_GT(recorder.peak_speed, 0.8) << "the door must really have moved";
  EXPECT_LT(recorder.largest_angle, 1.18) << "the end stop (1.2 rad) is not this test's subject";
  EXPECT_NEAR(recorder.last->inclination()[1], 0.0873, 0.01) << "inclination from the slow frame";
  EXPECT_TRUE(estimator.faults().empty());
}

}  // namespace
}  // namespace activedoor::state_estimation

// A recorded door swing for the estimator's tests and benchmark: the simulator's detailed
// 1-DOF plant (bmw3_like: detent, friction, ventilation, packing), moved by the virtual hand
// (5 Hz force bandwidth, up to 1.5 rad/s), sampled at 1 kHz by the simulated sensors with
// their noise: potentiometer (3.06e-8 rad^2, 0.06 deg steps), handle accelerometer
// (5.63e-5 m^2/s^4, 0.001 g steps, 20 Hz bandwidth, lever 1 m) and the drive's encoder as the
// simulated drive ECU counts it (floor of gear_ratio phi / (2 pi / 480)); the inclination
// sensor's reading every 100 ms as the sensor node's slow frame carries it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "activedoor/state_estimation/door_ekf.h"

namespace activedoor::state_estimation::test_support {

struct SwingSample {
  std::int64_t stamp_ns = 0;
  double angle = 0.0;           // [rad] ground truth
  double velocity = 0.0;        // [rad/s]
  double acceleration = 0.0;    // [rad/s^2] mean over the last step
  double user_torque = 0.0;     // [N m]
  DoorMeasurement measurement;  // what the sensors read (inclination: the true one)
  // What the inclination sensor read at its last 10 Hz sample (0.1 deg noise), held.
  door_model::Inclination inclination_reading;
};

struct SwingSpec {
  double pitch = 0.0;  // [rad] vehicle inclination
  double roll = 0.0;
  std::vector<double> targets = {1.0, 0.3, 0.9, 0.45};  // [rad] where the hand guides the door
  double initial_angle = 0.35;                          // [rad] at rest (a detent rest position)
  double pause = 0.3;     // [s] between reaching a target and the next move
  double duration = 6.0;  // [s]
  std::uint64_t seed = 7;
  bool detent = true;                 // false: the detent table zeroed (the nominal model's door)
  double constant_user_torque = 0.0;  // [N m] instead of the hand, when non-zero
};

inline constexpr double kGearRatio = 100.0;     // DoorEcuConfig::gear_ratio
inline constexpr double kCountsPerRev = 480.0;  // 5.2.2.1
double EncoderStep();                           // [rad] hinge angle per count
// The encoder reading as door.state_estimation converts a count: centre of the count's step.
double EncoderAngle(double angle);

// Throws std::runtime_error when the simulator's parameters do not load.
std::vector<SwingSample> SimulateSwing(const SwingSpec& spec);

// The EKF parameters matching the simulated sensors.
DoorEkfParams MatchingEkfParams();

}  // namespace activedoor::state_estimation::test_support

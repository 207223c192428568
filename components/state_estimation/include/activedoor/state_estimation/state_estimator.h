// door.state_estimation: the door's state estimate from its sensor frames (thesis 5.2.3.3).
// Runs the DoorEkf and the ExternalTorqueObserver once per sensor frame and publishes one
// door_estimate per frame: angle, velocity, acceleration, their 3x3 covariance (row-major),
// the external torque with its variance and the (smoothed) inclination the estimate used.
//
// valid = false until the filter is initialised from a potentiometer reading and its velocity
// standard deviation is below valid_velocity_stddev, until the gravity model is known (see
// below), and while a fault below holds.
// Faults (component_health):
//   kFaultSensorSilent        sensor frames missed their deadline or the writer was lost; the
//                             filter is reset and one estimate with valid = false goes out
//   kFaultPotentiometerLost   the potentiometer bit of valid_mask stayed clear for longer than
//                             potentiometer_timeout (the encoder is incremental and the
//                             accelerometer blind to the angle, so no absolute angle remains)
// Both clear once their cause is gone.
//
// Gravity at start-up: the inclination reading (the hal's slow frame, 10 Hz) arrives ~0.3 s
// after start. Until then the published inclination is StartupInclination's fit to the handle
// accelerometer of the standing door, and before that fit exists the estimate is invalid, so
// that no law computes a gravity torque for a level car that is not level. The observer starts
// with the first gravity model known, and so does the accelerometer's use in the EKF (without
// it g . t(phi) is unknown; with the fit, the filter's offset state b takes up the fit's error
// at other angles). The encoder angle is
// encoder_angle[0] when the frame carries one, else (encoder_count[0] + 1/2) counts of
// 2 pi / (encoder_counts_per_rev * gear_ratio): the drive floors its count, the half count
// centres the quantisation error.
#pragma once

#include <optional>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/state_estimation/door_ekf.h"
#include "activedoor/state_estimation/external_torque_observer.h"
#include "activedoor/state_estimation/inclination_filter.h"
#include "activedoor/state_estimation/startup_inclination.h"

namespace activedoor::state_estimation {

class StateEstimator final : public runtime::Component {
 public:
  explicit StateEstimator(runtime::ComponentContext context);

  static constexpr std::uint32_t kFaultSensorSilent = 1;
  static constexpr std::uint32_t kFaultPotentiometerLost = 2;

  // For tests and diagnostics; empty before configure.
  const DoorEkf* filter() const { return ekf_ ? &*ekf_ : nullptr; }

 private:
  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;
  void OnFrame(const msg::SensorFrame& frame);
  void OnSensorSilent(const char* why);
  DoorMeasurement Measure(const msg::SensorFrame& frame, std::int64_t stamp_ns);
  // Whether a gravity model is known: an inclination reading, or the start-up fit.
  bool GravityKnown() const;
  door_model::Inclination Inclination() const;
  void WatchPotentiometer(bool valid, std::int64_t stamp_ns);
  void Publish(bool valid);

  // The parameter table keeps its hand layout (one entry per three lines).
  // clang-format off
  // Sensor noise (5.2.2.1, 5.2.3.3) and the filter's process noise.
  runtime::Parameter<double> jerk_spectral_density_{*this, {.name = "jerk_spectral_density",
      .unit = "rad^2/s^5", .default_value = DoorEkfParams{}.jerk_spectral_density, .min = 1e-3,
      .max = 1e9, .description = "process noise: spectral density of the door's jerk"}};
  runtime::Parameter<double> potentiometer_variance_{*this, {.name = "potentiometer_variance",
      .unit = "rad^2", .default_value = DoorEkfParams{}.potentiometer_variance, .min = 0.0,
      .max = 1e-2, .description = "noise variance of the hinge potentiometer"}};
  runtime::Parameter<double> potentiometer_resolution_{*this, {.name = "potentiometer_resolution",
      .unit = "rad", .default_value = DoorEkfParams{}.potentiometer_resolution, .min = 0.0,
      .max = 0.1, .description = "converter step of the potentiometer (adds step^2/12)"}};
  runtime::Parameter<std::int64_t> encoder_counts_per_rev_{*this, {.name = "encoder_counts_per_rev",
      .unit = "1", .default_value = std::int64_t{480}, .min = 1.0, .max = 1e6,
      .description = "encoder counts per motor revolution"}};
  runtime::Parameter<double> gear_ratio_{*this, {.name = "gear_ratio", .unit = "1",
      .default_value = 100.0, .min = 1e-3, .max = 1e5,
      .description = "motor revolutions per hinge revolution (the drive's gear)"}};
  runtime::Parameter<bool> encoder_referenced_{*this, {
      .name = "encoder_referenced_to_potentiometer", .default_value = false,
      .description = "false: the encoder count is absolute (0 = closed door); true: its zero "
                     "is taken from the potentiometer at start"}};
  runtime::Parameter<double> accelerometer_variance_{*this, {.name = "accelerometer_variance",
      .unit = "m^2/s^4", .default_value = DoorEkfParams{}.accelerometer_variance, .min = 0.0,
      .max = 100.0, .description = "noise variance of the handle accelerometer"}};
  runtime::Parameter<double> accelerometer_resolution_{*this, {.name = "accelerometer_resolution",
      .unit = "m/s^2", .default_value = DoorEkfParams{}.accelerometer_resolution, .min = 0.0,
      .max = 1.0, .description = "converter step of the accelerometer (adds step^2/12)"}};
  runtime::Parameter<double> accelerometer_bandwidth_{*this, {.name = "accelerometer_bandwidth",
      .unit = "Hz", .default_value = DoorEkfParams{}.accelerometer_bandwidth, .min = 0.0,
      .max = 1e4, .description = "first-order bandwidth of the accelerometer; 0: unfiltered"}};
  runtime::Parameter<double> accelerometer_range_{*this, {.name = "accelerometer_range",
      .unit = "m/s^2", .default_value = DoorEkfParams{}.accelerometer_range, .min = 0.1,
      .max = 1e3, .description = "readings at or beyond +-range are saturated and skipped"}};
  runtime::Parameter<double> accelerometer_bias_drift_{*this, {.name = "accelerometer_bias_drift",
      .unit = "m^2/s^5", .default_value = DoorEkfParams{}.accelerometer_bias_drift, .min = 0.0,
      .max = 10.0, .description = "random walk of the accelerometer offset (incl. the "
                                  "inclination sensor's error)"}};
  runtime::Parameter<double> accelerometer_lever_{*this, {.name = "accelerometer_lever",
      .unit = "m", .default_value = door_model::SwingDoorModelParams{}.accelerometer_lever,
      .min = 0.05, .max = 2.0, .description = "hinge axis to the handle accelerometer"}};
  // Life cycle and validity.
  runtime::Parameter<double> max_gap_{*this, {.name = "max_gap", .unit = "s",
      .default_value = DoorEkfParams{}.max_gap, .min = 0.002, .max = 1.0,
      .description = "a longer gap between frames re-initialises the filter"}};
  runtime::Parameter<double> potentiometer_timeout_{*this, {.name = "potentiometer_timeout",
      .unit = "s", .default_value = 0.01, .min = 0.001, .max = 1.0,
      .description = "potentiometer invalid for longer: fault, estimate invalid"}};
  runtime::Parameter<double> valid_velocity_stddev_{*this, {.name = "valid_velocity_stddev",
      .unit = "rad/s", .default_value = 0.05, .min = 1e-4, .max = 10.0,
      .description = "the estimate is valid once the velocity's standard deviation is below"}};
  runtime::Parameter<double> inclination_time_constant_{*this, {
      .name = "inclination_time_constant", .unit = "s", .default_value = 0.5, .min = 0.0,
      .max = 60.0, .description = "low-pass on the inclination reading (the car stands still)"}};
  runtime::Parameter<double> startup_rest_speed_{*this, {.name = "startup_rest_speed",
      .unit = "rad/s", .default_value = StartupInclinationParams{}.rest_speed, .min = 1e-4,
      .max = 0.1, .description = "before the first inclination reading: the door stands below "
                                 "this speed, and its accelerometer then gives the gravity"}};
  runtime::Parameter<double> startup_gravity_window_{*this, {.name = "startup_gravity_window",
      .unit = "s", .default_value = StartupInclinationParams{}.window, .min = 0.001, .max = 1.0,
      .description = "average of the standing door's accelerometer that gives the gravity "
                     "before the first inclination reading"}};
  // External torque observer.
  runtime::Parameter<double> actuator_status_timeout_{*this, {.name = "actuator_status_timeout",
      .unit = "s", .default_value = 0.02, .min = 0.001, .max = 1.0,
      .description = "an older actuator_status counts as zero applied torque (the drive "
                     "switches off 5 ms after its last command)"}};
  runtime::Parameter<double> observer_time_constant_{*this, {.name = "observer_time_constant",
      .unit = "s", .default_value = ExternalTorqueObserverParams{}.time_constant, .min = 0.0,
      .max = 1.0, .description = "low-pass on the external torque estimate"}};
  runtime::Parameter<double> observer_moving_speed_{*this, {.name = "observer_moving_speed",
      .unit = "rad/s", .default_value = ExternalTorqueObserverParams{}.moving_speed, .min = 1e-4,
      .max = 1.0, .description = "below this speed the friction direction counts as unknown"}};
  runtime::Parameter<double> hinge_friction_{*this, {.name = "hinge_friction", .unit = "N m",
      .default_value = door_model::SwingDoorModelParams{}.hinge_friction, .min = 0.0,
      .max = 50.0, .description = "dynamic Coulomb friction of the hinge"}};
  // clang-format on

  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
                                           [this](const msg::SensorFrame& f) { OnFrame(f); }};
  runtime::Input<msg::ActuatorStatus> actuator_status_{*this, "actuator_status", "control"};
  runtime::Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};

  std::optional<DoorEkf> ekf_;
  std::optional<ExternalTorqueObserver> observer_;
  double encoder_step_ = 0.0;  // [rad] hinge angle per count
  std::optional<InclinationFilter> inclination_;
  std::optional<StartupInclination> startup_inclination_;
  std::optional<std::int64_t> potentiometer_lost_since_ns_;
  bool potentiometer_fault_ = false;
  bool silent_ = false;
  msg::DoorEstimate out_;
};

}  // namespace activedoor::state_estimation

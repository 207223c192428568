// The vehicle inclination for the first moments after start-up, before the inclination sensor
// has been read: its DoorSensor_Slow frame comes at 10 Hz and the hal's E2E check releases it
// only from the fourth good frame on, ~0.3 s after start. Until then every gravity torque of
// the nominal model would be computed for a level car, and on a car rolled by 10 deg that is
// more than 20 N m wrong: the laws would let the door fall open.
//
// While the door stands, the handle accelerometer reads y = -g.t(phi) + b
// (SwingDoorModel::AccelerometerReading at phi_ddot = 0): it measures the tangential gravity
// that the gravity torque tau_G = m l_CG g.t(phi) is made of. StartupInclination averages the
// reading over `window` once the door has stood still for `settle` (the sensor's first-order
// low-pass settles to < 1 % in 5 time constants: 40 ms at 20 Hz) and fits the smallest
// inclination that explains it at that angle (FitInclination). The fit is exact at that angle,
// where a door that nobody moves is held, and approximate at others (one reading cannot tell
// pitch from roll); the sensor's first reading replaces it. What it cannot see is the
// accelerometer's offset b: 0.05 m/s^2 (the EKF's initial b uncertainty) is 0.84 N m of gravity
// torque on the nominal door.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "activedoor/door_model/swing_door_model.h"

namespace activedoor::state_estimation {

struct StartupInclinationParams {
  double settle = 0.04;       // [s] standing still this long before the average starts
  double window = 0.02;       // [s] the average's length (noise / sqrt(20) at 1 kHz)
  double rest_speed = 0.005;  // [rad/s] |velocity| below this counts as standing
  // [rad] the door may not move more than this during settle + window (0.06 deg, the
  // potentiometer's step): the fit holds for one angle.
  double rest_angle = 0.001;
};

// Empty when usable, else which parameter is wrong and why.
std::string CheckParams(const StartupInclinationParams& params);

// The inclination of smallest |pitch, roll| for which `model`'s tangential gravity at `phi`
// equals `tangential_gravity` [m/s^2] (Gauss-Newton on the minimum-norm solution of the
// linearised equation). A value beyond what +-35 deg of inclination can give is fitted as
// closely as +-35 deg allow.
door_model::Inclination FitInclination(const door_model::SwingDoorModel& model, double phi,
                                       double tangential_gravity);

class StartupInclination {
 public:
  StartupInclination(const StartupInclinationParams& params,
                     const door_model::SwingDoorModel& model);

  // One frame at `stamp_ns`: the door's angle, its velocity (empty while not known well enough
  // to tell standing from moving) and the accelerometer reading, if the frame had a usable one.
  // A door that moves, or a frame without a reading, starts the wait for standstill again.
  // Once a value is fitted it is kept until Reset().
  void Update(std::int64_t stamp_ns, double phi, std::optional<double> velocity,
              std::optional<double> accelerometer);
  void Reset();

  bool has_value() const { return value_.has_value(); }
  // The fitted inclination; level before has_value().
  door_model::Inclination value() const { return value_.value_or(door_model::Inclination{}); }

 private:
  void Restart();

  StartupInclinationParams params_;
  door_model::SwingDoorModel model_;
  std::optional<std::int64_t> standing_since_ns_;
  double rest_phi_ = 0.0;  // [rad] angle when the standstill began
  double sum_reading_ = 0.0;
  double sum_phi_ = 0.0;
  int samples_ = 0;
  std::optional<door_model::Inclination> value_;
};

}  // namespace activedoor::state_estimation

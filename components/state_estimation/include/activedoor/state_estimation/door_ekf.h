// Extended Kalman filter of a 1-DOF swing door (thesis 5.2.3.3): fuses the hinge
// potentiometer, the motor encoder and the handle accelerometer into angle, velocity and
// acceleration with their covariance.
//
// Door state x = [phi, phi_dot, phi_ddot] [rad, rad/s, rad/s^2], driven by white jerk of
// spectral density q (constant-acceleration model, discretised exactly for the sample time dt
// between consecutive frames):
//   F = [1 dt dt^2/2; 0 1 dt; 0 0 1],  Q = q [dt^5/20 dt^4/8 dt^3/6; dt^4/8 dt^3/3 dt^2/2;
//                                             dt^3/6 dt^2/2 dt]
// Measurements, each optional per step:
//   potentiometer  z = phi + n,  R = sigma_pot^2 + res_pot^2 / 12 (noise, then the converter's
//                  0.06 deg steps)
//   encoder        z = phi + n,  R = step^2 / 12, step = 2 pi / (counts per turn * gear ratio)
//   accelerometer  y = LP(r phi_ddot - g . t(phi)) + b + n,  R = sigma_acc^2 + res_acc^2 / 12
// The handle accelerometer of 5.2.1.3 has a first-order bandwidth of 20 Hz: taking its reading
// as the instantaneous r phi_ddot - g.t(phi) would make phi_ddot lag by 1/(2 pi 20 Hz) = 8 ms,
// more than the whole velocity-lag budget of 5 ms. The filter therefore carries the sensor's
// own low-pass output s as an internal state,
//   s_k = (1 - a) s_{k-1} + a h(phi_k, phi_ddot_k),  a = 1 - exp(-2 pi f_c dt),
//   h(phi, phi_ddot) = r phi_ddot - g . t(phi)      (SwingDoorModel::AccelerometerReading)
// The nonlinearity in phi sits in h; its Jacobian uses SwingDoorModel::TangentialGravitySlope.
// With bandwidth 0 (an unfiltered sensor) a = 1 and s = h(x): the classic nonlinear
// measurement y = r phi_ddot - g . t(phi).
// The second internal state b (random walk, spectral density accelerometer_bias_drift) takes
// up what the accelerometer reads beside the model: its zero-g offset and the error of
// g . t(phi) from the inclination sensor (1 deg of inclination error is up to 0.17 m/s^2 of
// tangential gravity). Without it such an offset is integrated into velocity error that the
// encoder corrects only slowly (a 1 deg or 10 mg error quadruples the velocity error on a
// recorded swing); with it, b is learnt from the encoder within a few hundred milliseconds.
//
// The sensor state s is seeded from the first accelerometer reading the filter gets, at
// initialisation or later (s = y - b): until a gravity model is known the caller leaves the
// accelerometer out, and the s predicted meanwhile from h with a wrong g . t(phi) must not be
// taken for a measurement of the door's acceleration.
//
// Life cycle: the first finite potentiometer reading initialises the filter (phi from it,
// velocity and acceleration zero with wide variances); a gap between frames longer than
// max_gap, or a call to Reset(), returns it to uninitialised. Non-finite readings and
// accelerometer readings at the converter's range are skipped and counted.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "activedoor/door_model/swing_door_model.h"

namespace activedoor::state_estimation {

struct DoorEkfParams {
  // [(rad/s^3)^2/Hz] q, process noise. 1e3 is the best trade in state_estimation_bench --sweep
  // between a smooth hand-guided swing (best near 1e2) and a slam into the end stop (best 1e3).
  double jerk_spectral_density = 1.0e3;
  double potentiometer_variance = 3.06e-8;                            // [rad^2] 5.2.3.3
  double potentiometer_resolution = 0.06 * std::numbers::pi / 180.0;  // [rad] converter, 5.2.2.1
  // [rad] hinge angle per count: 480 counts per motor turn (5.2.2.1) behind the drive's 100:1
  double encoder_resolution = 2.0 * std::numbers::pi / (480.0 * 100.0);
  double accelerometer_variance = 5.63e-5;          // [m^2/s^4] 5.2.3.3
  double accelerometer_resolution = 0.00981;        // [m/s^2] 0.001 g, 5.2.2.1
  double accelerometer_bandwidth = 20.0;            // [Hz] sensor's first-order low-pass; 0 = none
  double accelerometer_range = 16.0;                // [m/s^2] |reading| >= this: saturated, skipped
  double accelerometer_bias_drift = 1e-3;           // [(m/s^2)^2/s] random walk of the offset b
  double initial_accelerometer_bias_stddev = 0.05;  // [m/s^2] b at initialisation
  double max_gap = 0.02;                            // [s] a longer gap between frames resets
  // false: the encoder angle is absolute (zero = closed door, as the simulated drive counts).
  // true: an incremental encoder with an unknown zero; its offset is taken from the filter's
  // angle (i.e. the potentiometer) at the first encoder reading after initialisation.
  bool encoder_referenced_to_potentiometer = false;
  double initial_velocity_stddev = 1.0;      // [rad/s] at initialisation
  double initial_acceleration_stddev = 5.0;  // [rad/s^2] at initialisation
};

// Returns an empty string when the parameters are usable, else what is wrong with which one.
std::string CheckParams(const DoorEkfParams& params);

// One sample of the door's sensors; an empty optional is a signal not valid in this frame.
struct DoorMeasurement {
  std::optional<double> potentiometer;  // [rad]
  std::optional<double> encoder;        // [rad] hinge angle from the encoder count
  std::optional<double> accelerometer;  // [m/s^2] tangential specific force at the handle
  door_model::Inclination inclination;  // [rad] used for g . t(phi)
};

// What a Step did with the frame.
enum class StepOutcome {
  kWaitingForPotentiometer,  // not initialised and no finite potentiometer reading
  kInitialised,              // initialised from this frame's potentiometer reading
  kUpdated,                  // predicted to this frame and corrected
  kRejectedStamp,            // stamp not after the previous frame's: frame ignored
};

struct DoorEkfCounters {
  std::uint64_t non_finite = 0;             // readings that were NaN or infinite
  std::uint64_t saturated = 0;              // accelerometer readings at the range limit
  std::uint64_t rejected_stamps = 0;        // frames whose stamp did not advance
  std::uint64_t gap_resets = 0;             // resets after a gap longer than max_gap
  std::uint64_t skipped_encoder = 0;        // updated frames without an encoder reading
  std::uint64_t skipped_accelerometer = 0;  // ... without a usable accelerometer reading
  std::uint64_t skipped_potentiometer = 0;  // ... without a usable potentiometer reading
};

class DoorEkf {
 public:
  using Vector3 = Eigen::Vector3d;
  using Matrix3 = Eigen::Matrix3d;

  // `params` must pass CheckParams; `model` supplies r (accelerometer_lever) and g . t(phi).
  DoorEkf(const DoorEkfParams& params, const door_model::SwingDoorModel& model);

  // Predicts to `stamp_ns` (the frame's stamp, dt from the previous frame) and corrects with
  // the readings present in `z`.
  StepOutcome Step(std::int64_t stamp_ns, const DoorMeasurement& z);
  // Back to uninitialised (e.g. after the sensor frames stopped).
  void Reset();

  bool initialised() const { return initialised_; }
  // [phi, phi_dot, phi_ddot] and its covariance; meaningful once initialised.
  Vector3 state() const { return x_.head<3>(); }
  Matrix3 covariance() const { return P_.topLeftCorner<3, 3>(); }
  double angle() const { return x_(0); }
  double velocity() const { return x_(1); }
  double acceleration() const { return x_(2); }
  // The accelerometer reading the filter expects (s + b) and the offset b [m/s^2].
  double expected_accelerometer() const { return x_(3) + x_(4); }
  double accelerometer_bias() const { return x_(4); }
  const DoorEkfCounters& counters() const { return counters_; }
  const DoorEkfParams& params() const { return params_; }

 private:
  // Full filter state: door [phi, phi_dot, phi_ddot], sensor low-pass s, accelerometer offset b.
  using Vector5 = Eigen::Matrix<double, 5, 1>;
  using Matrix5 = Eigen::Matrix<double, 5, 5>;

  void Initialise(std::int64_t stamp_ns, double potentiometer, const DoorMeasurement& z);
  void Predict(double dt, const door_model::Inclination& inclination);
  void UpdateEncoder(double encoder);
  void SeedAccelerometer(double reading);
  // Scalar update z = h x + n, var(n) = variance (Joseph form keeps P symmetric PSD).
  void Update(const Vector5& h, double measured, double variance);
  // The reading if it is present and usable; counts the ones that are not.
  std::optional<double> Usable(const std::optional<double>& reading, bool is_accelerometer);

  DoorEkfParams params_;
  door_model::SwingDoorModel model_;
  double potentiometer_variance_;  // R including quantisation
  double encoder_variance_;
  double accelerometer_variance_;
  bool initialised_ = false;
  bool accelerometer_seeded_ = false;     // s has been taken from a reading since Initialise
  std::optional<double> encoder_offset_;  // [rad] added to encoder readings
  std::int64_t last_stamp_ns_ = 0;
  Vector5 x_ = Vector5::Zero();
  Matrix5 P_ = Matrix5::Zero();
  DoorEkfCounters counters_;
};

}  // namespace activedoor::state_estimation

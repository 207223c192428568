#include "activedoor/state_estimation/door_ekf.h"

#include <cmath>
#include <numbers>

namespace activedoor::state_estimation {
namespace {

constexpr int kAngle = 0;
constexpr int kLowPass = 3;  // the sensor's low-passed specific force s
constexpr int kBias = 4;     // the accelerometer's offset b

std::string Bad(const char* name, double value, const char* rule) {
  return std::string("DoorEkfParams.") + name + " = " + std::to_string(value) + ": " + rule;
}

}  // namespace

std::string CheckParams(const DoorEkfParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(p.jerk_spectral_density)) {
    return Bad("jerk_spectral_density", p.jerk_spectral_density, "must be > 0");
  }
  // At least one of noise or quantisation must make each measurement variance positive.
  if (!non_negative(p.potentiometer_variance) || !non_negative(p.potentiometer_resolution) ||
      p.potentiometer_variance + p.potentiometer_resolution <= 0.0) {
    return Bad("potentiometer_variance", p.potentiometer_variance,
               "must be >= 0 and, with potentiometer_resolution >= 0, not both zero");
  }
  if (!positive(p.encoder_resolution)) {
    return Bad("encoder_resolution", p.encoder_resolution, "must be > 0");
  }
  if (!non_negative(p.accelerometer_variance) || !non_negative(p.accelerometer_resolution) ||
      p.accelerometer_variance + p.accelerometer_resolution <= 0.0) {
    return Bad("accelerometer_variance", p.accelerometer_variance,
               "must be >= 0 and, with accelerometer_resolution >= 0, not both zero");
  }
  if (!non_negative(p.accelerometer_bandwidth)) {
    return Bad("accelerometer_bandwidth", p.accelerometer_bandwidth, "must be >= 0 (0: none)");
  }
  if (!positive(p.accelerometer_range)) {
    return Bad("accelerometer_range", p.accelerometer_range, "must be > 0");
  }
  if (!non_negative(p.accelerometer_bias_drift)) {
    return Bad("accelerometer_bias_drift", p.accelerometer_bias_drift, "must be >= 0");
  }
  if (!non_negative(p.initial_accelerometer_bias_stddev)) {
    return Bad("initial_accelerometer_bias_stddev", p.initial_accelerometer_bias_stddev,
               "must be >= 0");
  }
  if (!positive(p.max_gap)) return Bad("max_gap", p.max_gap, "must be > 0");
  if (!positive(p.initial_velocity_stddev)) {
    return Bad("initial_velocity_stddev", p.initial_velocity_stddev, "must be > 0");
  }
  if (!positive(p.initial_acceleration_stddev)) {
    return Bad("initial_acceleration_stddev", p.initial_acceleration_stddev, "must be > 0");
  }
  return {};
}

DoorEkf::DoorEkf(const DoorEkfParams& params, const door_model::SwingDoorModel& model)
    : params_(params),
      model_(model),
      potentiometer_variance_(params.potentiometer_variance + params.potentiometer_resolution *
                                                                  params.potentiometer_resolution /
                                                                  12.0),
      encoder_variance_(params.encoder_resolution * params.encoder_resolution / 12.0),
      accelerometer_variance_(params.accelerometer_variance + params.accelerometer_resolution *
                                                                  params.accelerometer_resolution /
                                                                  12.0) {}

void DoorEkf::Reset() {
  initialised_ = false;
  encoder_offset_.reset();
  x_.setZero();
  P_.setZero();
}

std::optional<double> DoorEkf::Usable(const std::optional<double>& reading, bool is_accelerometer) {
  if (!reading) return std::nullopt;
  if (!std::isfinite(*reading)) {
    ++counters_.non_finite;
    return std::nullopt;
  }
  if (is_accelerometer && std::abs(*reading) >= params_.accelerometer_range) {
    ++counters_.saturated;  // the converter clipped: the reading says only "at least this"
    return std::nullopt;
  }
  return reading;
}

void DoorEkf::Initialise(std::int64_t stamp_ns, double potentiometer, const DoorMeasurement& z) {
  const double v0 = params_.initial_velocity_stddev;
  const double a0 = params_.initial_acceleration_stddev;
  x_ << potentiometer, 0.0, 0.0, 0.0, 0.0;
  P_.setZero();
  P_(0, 0) = potentiometer_variance_;
  P_(1, 1) = v0 * v0;
  P_(2, 2) = a0 * a0;
  // The sensor's filter state: from the reading when the accelerometer is there (s = y - b,
  // so s carries b's uncertainty with the opposite sign), else expect a door at rest (h at
  // phi_ddot = 0) with the uncertainty of the assumed acceleration.
  const double b0 = params_.initial_accelerometer_bias_stddev;
  P_(kBias, kBias) = b0 * b0;
  accelerometer_seeded_ = false;
  if (auto y = Usable(z.accelerometer, true)) {
    SeedAccelerometer(*y);
  } else {
    const double r = model_.params().accelerometer_lever;
    x_(kLowPass) = model_.AccelerometerReading(potentiometer, 0.0, z.inclination);
    P_(kLowPass, kLowPass) = r * r * a0 * a0;
  }
  if (auto e = Usable(z.encoder, false)) UpdateEncoder(*e);
  last_stamp_ns_ = stamp_ns;
  initialised_ = true;
}

void DoorEkf::SeedAccelerometer(double reading) {
  // s = y - b: its error is the reading's noise minus b's error, independent of the door's.
  const double pb = P_(kBias, kBias);
  P_.row(kLowPass).setZero();
  P_.col(kLowPass).setZero();
  x_(kLowPass) = reading - x_(kBias);
  P_(kLowPass, kLowPass) = accelerometer_variance_ + pb;
  P_(kLowPass, kBias) = P_(kBias, kLowPass) = -pb;
  accelerometer_seeded_ = true;
}

void DoorEkf::Predict(double dt, const door_model::Inclination& inclination) {
  Matrix3 f;
  f << 1.0, dt, 0.5 * dt * dt,  //
      0.0, 1.0, dt,             //
      0.0, 0.0, 1.0;
  const double dt2 = dt * dt;
  const double dt3 = dt2 * dt;
  Matrix3 q;
  q << dt3 * dt2 / 20.0, dt2 * dt2 / 8.0, dt3 / 6.0,  //
      dt2 * dt2 / 8.0, dt3 / 3.0, dt2 / 2.0,          //
      dt3 / 6.0, dt2 / 2.0, dt;
  q *= params_.jerk_spectral_density;

  const Vector3 door = f * x_.head<3>();
  const double a =
      params_.accelerometer_bandwidth > 0.0
          ? 1.0 - std::exp(-2.0 * std::numbers::pi * params_.accelerometer_bandwidth * dt)
          : 1.0;
  const double r = model_.params().accelerometer_lever;
  const double h = model_.AccelerometerReading(door(0), door(2), inclination);
  // dh/dx at the predicted door state: h = r phi_ddot - g.t(phi).
  const Eigen::RowVector3d dh(-model_.TangentialGravitySlope(door(0), inclination), 0.0, r);

  Matrix5 f5 = Matrix5::Zero();
  f5.topLeftCorner<3, 3>() = f;
  f5.block<1, 3>(kLowPass, 0) = a * dh * f;
  f5(kLowPass, kLowPass) = 1.0 - a;
  f5(kBias, kBias) = 1.0;
  // Jerk noise enters s through the door state of this step: s_k depends on x_k = f x + w.
  Eigen::Matrix<double, 5, 3> t = Eigen::Matrix<double, 5, 3>::Zero();
  t.topRows<3>().setIdentity();
  t.row(kLowPass) = a * dh;

  x_.head<3>() = door;
  x_(kLowPass) = (1.0 - a) * x_(kLowPass) + a * h;
  P_ = f5 * P_ * f5.transpose() + t * q * t.transpose();
  P_(kBias, kBias) += params_.accelerometer_bias_drift * dt;
}

void DoorEkf::UpdateEncoder(double encoder) {
  if (!encoder_offset_) {
    if (params_.encoder_referenced_to_potentiometer) {
      encoder_offset_ = x_(kAngle) - encoder;  // this reading only sets the zero
      return;
    }
    encoder_offset_ = 0.0;
  }
  Update(Vector5::Unit(kAngle), encoder + *encoder_offset_, encoder_variance_);
}

void DoorEkf::Update(const Vector5& h, double measured, double variance) {
  const Vector5 p = P_ * h;
  const double s = h.dot(p) + variance;
  const Vector5 k = p / s;
  x_ += k * (measured - h.dot(x_));
  const Matrix5 a = Matrix5::Identity() - k * h.transpose();
  P_ = a * P_ * a.transpose() + variance * k * k.transpose();
}

StepOutcome DoorEkf::Step(std::int64_t stamp_ns, const DoorMeasurement& z) {
  if (initialised_) {
    if (stamp_ns <= last_stamp_ns_) {
      ++counters_.rejected_stamps;
      return StepOutcome::kRejectedStamp;
    }
    const double dt = static_cast<double>(stamp_ns - last_stamp_ns_) * 1e-9;
    if (dt > params_.max_gap) {
      // Extrapolating a constant-acceleration model over a long gap gives nonsense velocity;
      // start again from the potentiometer.
      ++counters_.gap_resets;
      Reset();
    } else {
      Predict(dt, z.inclination);
      last_stamp_ns_ = stamp_ns;
      if (auto v = Usable(z.potentiometer, false)) {
        Update(Vector5::Unit(kAngle), *v, potentiometer_variance_);
      } else {
        ++counters_.skipped_potentiometer;
      }
      if (auto v = Usable(z.encoder, false)) {
        UpdateEncoder(*v);
      } else {
        ++counters_.skipped_encoder;
      }
      if (auto v = Usable(z.accelerometer, true)) {
        if (accelerometer_seeded_) {
          Update(Vector5::Unit(kLowPass) + Vector5::Unit(kBias), *v, accelerometer_variance_);
        } else {
          SeedAccelerometer(*v);
        }
      } else {
        ++counters_.skipped_accelerometer;
      }
      return StepOutcome::kUpdated;
    }
  }
  const std::optional<double> potentiometer = Usable(z.potentiometer, false);
  if (!potentiometer) return StepOutcome::kWaitingForPotentiometer;
  Initialise(stamp_ns, *potentiometer, z);
  return StepOutcome::kInitialised;
}

}  // namespace activedoor::state_estimation

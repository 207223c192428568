#include "activedoor/state_estimation/startup_inclination.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace activedoor::state_estimation {
namespace {

constexpr double kMaxInclination = 0.61;  // [rad] 35 deg, beyond any car that stands
constexpr int kIterations = 8;            // Gauss-Newton steps; 3 reach 1e-12 at 30 deg
constexpr double kStep = 1e-6;            // [rad] central differences

}  // namespace

std::string CheckParams(const StartupInclinationParams& p) {
  const auto bad = [](const char* name, double v, const char* rule) {
    return std::string("StartupInclinationParams.") + name + " = " + std::to_string(v) + ": " +
           rule;
  };
  if (!(p.settle >= 0.0) || !std::isfinite(p.settle))
    return bad("settle", p.settle, "must be >= 0");
  if (!(p.window > 0.0) || !std::isfinite(p.window)) return bad("window", p.window, "must be > 0");
  if (!(p.rest_speed > 0.0)) return bad("rest_speed", p.rest_speed, "must be > 0");
  if (!(p.rest_angle > 0.0)) return bad("rest_angle", p.rest_angle, "must be > 0");
  return {};
}

door_model::Inclination FitInclination(const door_model::SwingDoorModel& model, double phi,
                                       double tangential_gravity) {
  const auto g = [&](const Eigen::Vector2d& x) {
    return model.TangentialGravity(phi, {.pitch = x(0), .roll = x(1)});
  };
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int i = 0; i < kIterations; ++i) {
    const Eigen::Vector2d dp(kStep, 0.0);
    const Eigen::Vector2d dr(0.0, kStep);
    const Eigen::RowVector2d j((g(x + dp) - g(x - dp)) / (2.0 * kStep),
                               (g(x + dr) - g(x - dr)) / (2.0 * kStep));
    const double jj = j.squaredNorm();
    if (!(jj > 0.0)) break;
    // The smallest x with g(x_k) + j (x - x_k) = target: x = j^T c / |j|^2.
    const double c = tangential_gravity - g(x) + j.dot(x);
    x = (j.transpose() * (c / jj)).cwiseMax(-kMaxInclination).cwiseMin(kMaxInclination);
  }
  return {.pitch = x(0), .roll = x(1)};
}

StartupInclination::StartupInclination(const StartupInclinationParams& params,
                                       const door_model::SwingDoorModel& model)
    : params_(params), model_(model) {}

void StartupInclination::Reset() {
  Restart();
  value_.reset();
}

void StartupInclination::Restart() {
  standing_since_ns_.reset();
  sum_reading_ = 0.0;
  sum_phi_ = 0.0;
  samples_ = 0;
}

void StartupInclination::Update(std::int64_t stamp_ns, double phi, std::optional<double> velocity,
                                std::optional<double> accelerometer) {
  if (value_) return;
  const bool standing = velocity && std::abs(*velocity) < params_.rest_speed && accelerometer &&
                        std::isfinite(*accelerometer) && std::isfinite(phi);
  if (!standing || (standing_since_ns_ && std::abs(phi - rest_phi_) > params_.rest_angle)) {
    Restart();
    return;
  }
  if (!standing_since_ns_) {
    standing_since_ns_ = stamp_ns;
    rest_phi_ = phi;
  }
  const double stood = static_cast<double>(stamp_ns - *standing_since_ns_) * 1e-9;
  if (stood < params_.settle) return;
  sum_reading_ += *accelerometer;
  sum_phi_ += phi;
  ++samples_;
  if (stood < params_.settle + params_.window) return;
  const double mean_phi = sum_phi_ / samples_;
  // At rest y = -g.t(phi) (+ the unknown offset).
  value_ = FitInclination(model_, mean_phi, -sum_reading_ / samples_);
}

}  // namespace activedoor::state_estimation

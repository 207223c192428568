#include "activedoor/motion_control/tracking_error_monitor.h"

#include <algorithm>
#include <cmath>

namespace activedoor::motion_control {

std::string ValidateParams(const TrackingErrorMonitorParams& p) {
  if (!(p.threshold > 0.0) || !std::isfinite(p.threshold)) {
    return "threshold = " + std::to_string(p.threshold) + " rad: must be positive";
  }
  if (!(p.duration >= 0.0) || !std::isfinite(p.duration)) {
    return "duration = " + std::to_string(p.duration) + " s: must not be negative";
  }
  return {};
}

TrackingErrorMonitor::TrackingErrorMonitor(const TrackingErrorMonitorParams& params)
    : params_(params) {}

bool TrackingErrorMonitor::Update(double error, double time) {
  if (tripped_) return true;
  const double magnitude = std::abs(error);
  // A NaN error is no evidence of tracking: it counts as an excursion.
  if (magnitude <= params_.threshold) {
    above_ = false;
    return false;
  }
  if (!above_) {
    above_ = true;
    since_ = time;
    peak_error_ = 0.0;
  }
  if (!std::isnan(magnitude)) peak_error_ = std::max(peak_error_, magnitude);
  excursion_duration_ = time - since_;
  if (excursion_duration_ > params_.duration) tripped_ = true;
  return tripped_;
}

void TrackingErrorMonitor::Reset() {
  above_ = false;
  tripped_ = false;
  peak_error_ = 0.0;
  excursion_duration_ = 0.0;
}

}  // namespace activedoor::motion_control

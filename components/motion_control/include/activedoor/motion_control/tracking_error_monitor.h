// Tracking-error monitor of thesis 5.2.3.4: the motion-control error |phi_r - phi| reflects
// the disturbances the model does not know, a user or an obstacle holding the door among
// them. Above `threshold` without a break for longer than `duration` it trips, and stays
// tripped until Reset(); the caller then disables the actuator.
#pragma once

#include <string>

namespace activedoor::motion_control {

struct TrackingErrorMonitorParams {
  double threshold = 0.05;  // [rad]
  double duration = 0.1;    // [s]
};

std::string ValidateParams(const TrackingErrorMonitorParams& params);

class TrackingErrorMonitor {
 public:
  explicit TrackingErrorMonitor(const TrackingErrorMonitorParams& params = {});

  // One sample of the error [rad] at time [s] (the estimate's stamp); returns tripped().
  bool Update(double error, double time);
  void Reset();

  bool tripped() const { return tripped_; }
  // Of the excursion that tripped it (or of the one in progress): the largest |error| [rad]
  // and how long it had lasted when it tripped (or so far) [s].
  double peak_error() const { return peak_error_; }
  double excursion_duration() const { return excursion_duration_; }
  const TrackingErrorMonitorParams& params() const { return params_; }

 private:
  TrackingErrorMonitorParams params_;
  bool above_ = false;
  bool tripped_ = false;
  double since_ = 0.0;
  double peak_error_ = 0.0;
  double excursion_duration_ = 0.0;
};

}  // namespace activedoor::motion_control

#include "activedoor/impedance_control/synthetic_damping.h"

#include <cmath>

namespace activedoor::impedance_control {

double SyntheticDamping::Torque(double v, double damping) const {
  const double u = std::abs(v);
  const SyntheticDampingParams& p = params_;
  double h = 0.0;
  if (u < p.slope_speed) {
    h = u / p.slope_speed;
  } else if (u < p.threshold_speed) {
    h = (p.threshold_speed - u) / (p.threshold_speed - p.slope_speed);
  }
  return -damping * v - std::copysign(p.stiction_torque * h, v);
}

}  // namespace activedoor::impedance_control

// Synthetic damping of the virtual door impedance (thesis 5.2.4.3, after Eq. (5.15)):
//   tau_dmp(v) = -d v - sign(v) tau_s h(|v|)                                       [N m]
//   h(u) = u / v_s                      for u < v_s      (finite slope through zero)
//        = (v_th - u) / (v_th - v_s)    for v_s <= u < v_th
//        = 0                            for u >= v_th
// d is the profile's damping (Tab. 5.5). Below the threshold speed v_th a synthesized static
// friction of at most tau_s helps the user position the door at low speed and overcome the
// breakaway smoothly; it rises with a finite slope from zero speed (no chatter on a noisy
// velocity estimate around 0) and fades out continuously up to v_th. Above v_th only the
// viscous -d v remains. The result is continuous in v everywhere.
#pragma once

namespace activedoor::impedance_control {

struct SyntheticDampingParams {
  double stiction_torque = 1.5;   // [N m] tau_s, >= 0
  double slope_speed = 0.01;      // [rad/s] v_s, > 0
  double threshold_speed = 0.08;  // [rad/s] v_th, > v_s
};

class SyntheticDamping {
 public:
  explicit SyntheticDamping(const SyntheticDampingParams& params) : params_(params) {}

  double Torque(double velocity, double damping) const;

  const SyntheticDampingParams& params() const { return params_; }

 private:
  SyntheticDampingParams params_;
};

}  // namespace activedoor::impedance_control

#include "activedoor/motion_control/bound_rate_estimator.h"

#include <cmath>

namespace activedoor::motion_control {

void BoundRateEstimator::Reset() {
  have_value_ = false;
  first_ = 0;
  count_ = 0;
  rate_ = 0.0;
  interval_ = 0.0;
}

void BoundRateEstimator::Update(double time, double bound) {
  if (!std::isfinite(bound) || !std::isfinite(time)) {
    Reset();
    return;
  }
  if (have_value_ && bound != value_) {
    if (count_ == kCapacity) {  // a bound that changes every cycle: keep the newest
      first_ = (first_ + 1) % kCapacity;
      --count_;
    }
    steps_[(first_ + count_) % kCapacity] = {.time = time, .bound = bound};
    ++count_;
  }
  have_value_ = true;
  value_ = bound;
  while (count_ > 0 && At(0).time < time - window_) {
    first_ = (first_ + 1) % kCapacity;
    --count_;
  }
  Recompute();
}

void BoundRateEstimator::Recompute() {
  rate_ = 0.0;
  interval_ = 0.0;
  if (count_ < kMinSteps) return;
  const Step& first = At(0);
  const Step& last = At(count_ - 1);
  const double span = last.time - first.time;
  if (!(span > 0.0)) return;
  rate_ = (last.bound - first.bound) / span;
  interval_ = span / static_cast<double>(count_ - 1);
}

}  // namespace activedoor::motion_control

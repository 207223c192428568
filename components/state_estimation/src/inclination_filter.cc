#include "activedoor/state_estimation/inclination_filter.h"

#include <cmath>

namespace activedoor::state_estimation {

void InclinationFilter::Update(std::int64_t stamp_ns, const door_model::Inclination& reading) {
  if (!std::isfinite(reading.pitch) || !std::isfinite(reading.roll)) return;
  if (!stamp_ns_ || time_constant_ <= 0.0) {
    value_ = reading;
  } else if (stamp_ns > *stamp_ns_) {
    const double dt = static_cast<double>(stamp_ns - *stamp_ns_) * 1e-9;
    const double alpha = 1.0 - std::exp(-dt / time_constant_);
    value_.pitch += alpha * (reading.pitch - value_.pitch);
    value_.roll += alpha * (reading.roll - value_.roll);
  } else {
    return;  // repeated or reordered stamp
  }
  stamp_ns_ = stamp_ns;
}

}  // namespace activedoor::state_estimation

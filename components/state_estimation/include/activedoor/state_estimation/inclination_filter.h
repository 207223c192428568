// Low-pass of the vehicle inclination for the door's gravity model. The car stands while a door
// moves, so its attitude changes slowly (a passenger getting in) while the 2-axis inclination
// sensor reads with ~0.1 deg noise at 10 Hz (5.2.2.1); 0.1 deg of error is 0.017 m/s^2 of
// tangential gravity at the handle accelerometer. A first-order low-pass of time constant T
// takes most of that out; the first reading is taken as it is.
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/door_model/swing_door_model.h"

namespace activedoor::state_estimation {

class InclinationFilter {
 public:
  explicit InclinationFilter(double time_constant) : time_constant_(time_constant) {}

  // A reading taken at `stamp_ns` [rad]; non-finite readings and repeated stamps are ignored.
  void Update(std::int64_t stamp_ns, const door_model::Inclination& reading);
  void Reset() {
    stamp_ns_.reset();
    value_ = {};
  }

  // Whether any reading has come since construction or Reset().
  bool has_value() const { return stamp_ns_.has_value(); }
  // The filtered inclination; zero before the first reading.
  const door_model::Inclination& value() const { return value_; }

 private:
  double time_constant_;  // [s]; 0: no filtering
  std::optional<std::int64_t> stamp_ns_;
  door_model::Inclination value_;
};

}  // namespace activedoor::state_estimation

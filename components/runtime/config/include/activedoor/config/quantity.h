// The unit and admissible range of a number read from a configuration file. Every numeric
// field declares one, so a value outside what is physically possible (a door of 1e308 kg m^2,
// a negative mass, NaN) is refused where it is read, naming the bound.
#pragma once

#include <string>
#include <string_view>

namespace activedoor::config {

struct Quantity {
  std::string_view unit;       // SI unit as the file writes it; "1" or "" for dimensionless
  double min = 0.0;            // both bounds are finite: a field without a bound has not been
  double max = 0.0;            // thought through
  bool min_exclusive = false;  // value must be > min rather than >= min

  // (0, max] unit: a strictly positive quantity.
  static constexpr Quantity Positive(std::string_view unit, double max) {
    return {unit, 0.0, max, true};
  }
  // [min, max] unit.
  static constexpr Quantity In(std::string_view unit, double min, double max) {
    return {unit, min, max, false};
  }

  // False for NaN and infinities.
  bool Contains(double v) const;
  // "(0, 200] kg*m^2", "[1, 4]".
  std::string Describe() const;
};

// A number as short as it reads: 0.001, 86400, 1e-05 -> "1e-05", 1e+15 -> "1e15".
std::string FormatNumber(double v);

}  // namespace activedoor::config

#include "activedoor/config/quantity.h"

#include <cmath>
#include <sstream>

namespace activedoor::config {

bool Quantity::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool low_ok = min_exclusive ? v > min : v >= min;
  return low_ok && v <= max;
}

std::string Quantity::Describe() const {
  std::string s = (min_exclusive ? "(" : "[") + FormatNumber(min) + ", " + FormatNumber(max) + "]";
  if (!unit.empty() && unit != "1") s += " " + std::string(unit);
  return s;
}

std::string FormatNumber(double v) {
  std::ostringstream out;
  out << v;
  std::string s = out.str();
  // ostream writes 1e+15; the plus sign and leading zeros of the exponent say nothing.
  if (const auto e = s.find("e+"); e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e + 1) + s.substr(digits);
  }
  return s;
}

}  // namespace activedoor::config

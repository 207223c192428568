#include "activedoor/runtime/parameter.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace activedoor::runtime {
namespace {

template <class T>
std::optional<T> ParseNumber(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string TypeName(const ParameterValue& v) {
  switch (v.index()) {
    case 0:
      return "bool";
    case 1:
      return "integer";
    case 2:
      return "double";
    default:
      return "string";
  }
}

std::string ToString(const ParameterValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&v)) return FormatNumber(*d);
  return std::get<std::string>(v);
}

Expected<ParameterValue> ParseParameterValue(const ParameterSpec& spec, const std::string& text) {
  ParameterValue value;
  double numeric = 0;
  switch (spec.default_value.index()) {
    case 0:
      if (text != "true" && text != "false") return Error{"expected true or false"};
      return ParameterValue{text == "true"};
    case 1: {
      auto i = ParseNumber<std::int64_t>(text);
      if (!i) return Error{"expected an integer"};
      value = *i;
      numeric = static_cast<double>(*i);
      break;
    }
    case 2: {
      auto d = ParseNumber<double>(text);
      if (!d || !std::isfinite(*d)) return Error{"expected a finite number"};
      value = *d;
      numeric = *d;
      break;
    }
    default:
      return ParameterValue{text};
  }
  if ((spec.min && numeric < *spec.min) || (spec.max && numeric > *spec.max)) {
    std::string range = "[" + (spec.min ? FormatNumber(*spec.min) : "-inf") + ", " +
                        (spec.max ? FormatNumber(*spec.max) : "inf") + "]";
    return Error{"out of range " + range + (spec.unit.empty() ? "" : " " + spec.unit)};
  }
  return value;
}

Expected<ParameterValue> ParseParameter(const ParameterSpec& spec, const std::string& text) {
  auto value = ParseParameterValue(spec, text);
  if (!value) return Error{"parameter '" + spec.name + "' = '" + text + "': " + value.message()};
  return value;
}

}  // namespace activedoor::runtime

// Parameters with a schema: type, unit, default, range and description in one declaration,
// validated when the component is configured.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "activedoor/runtime/result.h"

namespace activedoor::runtime {

using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParameterSpec {
  std::string name;
  std::string unit = "";  // "" for dimensionless
  ParameterValue default_value = 0.0;
  std::optional<double> min = std::nullopt;  // inclusive, numeric parameters only
  std::optional<double> max = std::nullopt;
  std::string description = "";
};

std::string TypeName(const ParameterValue& v);
std::string ToString(const ParameterValue& v);

// Parses `text` as a value of the spec's type and checks its range. The error names the
// parameter, the value and the rule it broke.
Expected<ParameterValue> ParseParameter(const ParameterSpec& spec, const std::string& text);
// The same with only the rule in the error ("out of range [0, 1.4] rad"), for readers that
// name the parameter and the value themselves.
Expected<ParameterValue> ParseParameterValue(const ParameterSpec& spec, const std::string& text);

}  // namespace activedoor::runtime

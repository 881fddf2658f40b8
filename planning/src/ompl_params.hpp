#pragma once
// OMPL parameters as rbso keys: types inferred from OMPL's range suggestions ("0,1" boolean,
// "lo:hi" or "lo:step:hi" numbers, "a,b,c" choices), values checked strictly before OMPL sees them.
// Internal to planning/.

#include <string>
#include <vector>

namespace rbso::planning_detail {

struct OmplParamType {
  std::string type = "string";
  std::vector<std::string> choices;
  bool hasLo = false;
  double lo = 0.0;
};

/// The type of an OMPL parameter from its range suggestion and current value.
OmplParamType inferType(const std::string& range, const std::string& value);
/// A value as listings show it (booleans as true/false).
std::string displayValue(const OmplParamType& t, const std::string& value);
/// Checks `value` against the type and writes what OMPL is given; false with `why` when refused.
bool normalise(const OmplParamType& t, const std::string& value, std::string& out, std::string& why);
/// The range as listings show it ("[1, 100] suggested", "a | b").
std::string rangeText(const OmplParamType& t, const std::string& range);

}  // namespace rbso::planning_detail

#include "ompl_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rbso::planning_detail {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* begin = s.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end == begin + s.size() && std::isfinite(out);
}

}  // namespace

OmplParamType inferType(const std::string& range, const std::string& value) {
  OmplParamType t;
  if (range == "0,1") {
    t.type = "boolean";
  } else if (range.find(':') != std::string::npos) {
    const std::vector<std::string> parts = split(range, ':');
    double lo = 0.0;
    if (!parts.empty() && parseNumber(parts.front(), lo)) {
      t.hasLo = true;
      t.lo = lo;
    }
    t.type =
        (range.find('.') == std::string::npos && value.find('.') == std::string::npos) ? "integer" : "real";
  } else if (range.find(',') != std::string::npos) {
    t.choices = split(range, ',');
  } else {
    double v = 0.0;
    if (parseNumber(value, v)) t.type = "real";
  }
  return t;
}

std::string displayValue(const OmplParamType& t, const std::string& value) {
  if (t.type == "boolean") return value == "0" ? "false" : (value == "1" ? "true" : value);
  return value;
}

// The value as OMPL should get it, or an error message.
bool normalise(const OmplParamType& t, const std::string& value, std::string& out, std::string& why) {
  if (t.type == "boolean") {
    if (value == "true" || value == "1")
      out = "1";
    else if (value == "false" || value == "0")
      out = "0";
    else {
      why = "expected true or false, got '" + value + "'";
      return false;
    }
    return true;
  }
  if (t.type == "integer" || t.type == "real") {
    double v = 0.0;
    if (!parseNumber(value, v)) {
      why = "expected a number, got '" + value + "'";
      return false;
    }
    if (t.type == "integer") {
      if (v != std::floor(v) || std::abs(v) > 2e9) {
        why = "expected an integer, got '" + value + "'";
        return false;
      }
      out = std::to_string(static_cast<long long>(v));
    } else {
      out = value;
    }
    if (t.hasLo && v < t.lo) {
      std::ostringstream s;
      s << "must be >= " << t.lo << " (OMPL's suggested range), got " << value;
      why = s.str();
      return false;
    }
    return true;
  }
  if (!t.choices.empty() && std::find(t.choices.begin(), t.choices.end(), value) == t.choices.end()) {
    std::string list;
    for (const std::string& c : t.choices) list += (list.empty() ? "" : " | ") + c;
    why = "expected one of " + list + ", got '" + value + "'";
    return false;
  }
  out = value;
  return true;
}

std::string rangeText(const OmplParamType& t, const std::string& range) {
  if (t.type == "boolean" || range.empty()) return "";
  if (!t.choices.empty()) {
    std::string list;
    for (const std::string& c : t.choices) list += (list.empty() ? "" : " | ") + c;
    return list;
  }
  const std::vector<std::string> parts = split(range, ':');
  if (parts.size() >= 2) return "[" + parts.front() + ", " + parts.back() + "] suggested";
  return range;
}

}  // namespace rbso::planning_detail

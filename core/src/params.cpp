#include "rbso/core/params.hpp"

#include "rbso/core/format.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace rbso {
namespace {

std::string fmt(double v) { return shortestText(v); }

std::string fmt(const Vec2& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + "]"; }

[[noreturn]] void fail(const ParamEntry& e, const std::string& key, const std::string& what) {
  throw ConfigError(e.where, key, what);
}

double parseReal(const ParamEntry& e, const std::string& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v)) {
    fail(e, key, "expected a finite real number, got '" + text + "'");
  }
  return v;
}

// A value in flow form, as scenario files and --set give lists: "[1, 2]", "[[1, 2], [3, 4]]".
// Parsed here (lists of scalars, nested a few deep) so that the core needs no YAML library.
struct FlowValue {
  bool isList = false;
  std::string scalar;
  std::vector<FlowValue> items;
};

void skipSpace(const std::string& s, std::size_t& i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
}

bool parseFlow(const std::string& s, std::size_t& i, FlowValue& out, int depth) {
  skipSpace(s, i);
  if (i < s.size() && s[i] == '[') {
    if (depth > 8) return false;
    out.isList = true;
    ++i;
    skipSpace(s, i);
    if (i < s.size() && s[i] == ']') return ++i, true;
    for (;;) {
      out.items.emplace_back();
      if (!parseFlow(s, i, out.items.back(), depth + 1)) return false;
      skipSpace(s, i);
      if (i >= s.size()) return false;
      if (s[i] == ']') return ++i, true;
      if (s[i] != ',') return false;
      ++i;
    }
  }
  const std::size_t begin = i;
  while (i < s.size() && s[i] != ',' && s[i] != '[' && s[i] != ']') ++i;
  std::size_t end = i;
  while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\t')) --end;
  out.scalar = s.substr(begin, end - begin);
  const std::size_t n = out.scalar.size();
  if (n >= 2 && (out.scalar[0] == '"' || out.scalar[0] == '\'') && out.scalar[n - 1] == out.scalar[0]) {
    out.scalar = out.scalar.substr(1, n - 2);
  }
  return true;
}

FlowValue loadFlow(const ParamEntry& e, const std::string& key) {
  FlowValue value;
  std::size_t i = 0;
  const bool ok = parseFlow(e.value, i, value, 0);
  skipSpace(e.value, i);
  if (!ok || i != e.value.size()) fail(e, key, "cannot parse '" + e.value + "'");
  return value;
}

Vec2 parsePoint(const ParamEntry& e, const std::string& key, const FlowValue& node) {
  if (!node.isList || node.items.size() != 2) fail(e, key, "expected a point [x, y]");
  Vec2 p;
  for (int i = 0; i < 2; ++i) {
    const FlowValue& c = node.items[static_cast<std::size_t>(i)];
    if (c.isList) fail(e, key, "expected a point [x, y]");
    p[i] = parseReal(e, key, c.scalar);
  }
  return p;
}

}  // namespace

bool Interval::contains(double v) const {
  const bool aboveLo = loOpen ? v > lo : v >= lo;
  const bool belowHi = hiOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Interval::str() const {
  auto bound = [](double b) {
    if (std::abs(b) >= 1e299) return std::string(b < 0 ? "-inf" : "inf");
    if (b == std::floor(b) && std::abs(b) < 1e15) return std::to_string(static_cast<long long>(b));
    return fmt(b);
  };
  if (lo <= -1e299 && hi >= 1e299) return "";
  return std::string(loOpen || lo <= -1e299 ? "(" : "[") + bound(lo) + ", " + bound(hi) +
         (hiOpen || hi >= 1e299 ? ")" : "]");
}

ParamSet::ParamSet(std::string section) : section_(std::move(section)) {}

ParamSet& ParamSet::addSlot(Slot slot) {
  slots_.push_back(std::move(slot));
  return *this;
}

ParamSet& ParamSet::add(const std::string& key, double& ref, Interval range, std::string doc) {
  return addSlot({{key, "real", range.str(), "", std::move(doc)},
                  [&ref, range](const ParamEntry& e, const std::string& full) {
                    const double v = parseReal(e, full, e.value);
                    if (!range.contains(v)) fail(e, full, "value " + e.value + " is outside " + range.str());
                    ref = v;
                  },
                  [&ref] { return fmt(ref); }});
}

ParamSet& ParamSet::add(const std::string& key, int& ref, Interval range, std::string doc) {
  return addSlot({{key, "integer", range.str(), "", std::move(doc)},
                  [&ref, range](const ParamEntry& e, const std::string& full) {
                    const char* begin = e.value.c_str();
                    char* end = nullptr;
                    errno = 0;
                    const long long v = std::strtoll(begin, &end, 10);
                    if (e.value.empty() || end != begin + e.value.size() || errno == ERANGE ||
                        v < -2147483647LL || v > 2147483647LL) {
                      fail(e, full, "expected an integer, got '" + e.value + "'");
                    }
                    if (!range.contains(static_cast<double>(v))) {
                      fail(e, full, "value " + e.value + " is outside " + range.str());
                    }
                    ref = static_cast<int>(v);
                  },
                  [&ref] { return std::to_string(ref); }});
}

ParamSet& ParamSet::add(const std::string& key, bool& ref, std::string doc) {
  return addSlot({{key, "boolean", "true|false", "", std::move(doc)},
                  [&ref](const ParamEntry& e, const std::string& full) {
                    if (e.value == "true" || e.value == "True")
                      ref = true;
                    else if (e.value == "false" || e.value == "False")
                      ref = false;
                    else
                      fail(e, full, "expected true or false, got '" + e.value + "'");
                  },
                  [&ref] { return std::string(ref ? "true" : "false"); }});
}

ParamSet& ParamSet::add(const std::string& key, std::string& ref, std::vector<std::string> choices,
                        std::string doc) {
  std::string range;
  for (const std::string& c : choices) range += (range.empty() ? "" : "|") + c;
  return addSlot({{key, "string", range, "", std::move(doc)},
                  [&ref, choices, range](const ParamEntry& e, const std::string& full) {
                    if (!choices.empty() &&
                        std::find(choices.begin(), choices.end(), e.value) == choices.end()) {
                      fail(e, full, "unknown value '" + e.value + "' (expected one of: " + range + ")");
                    }
                    ref = e.value;
                  },
                  [&ref] { return ref; }});
}

ParamSet& ParamSet::add(const std::string& key, Vec2& ref, std::string doc) {
  return addSlot(
      {{key, "point", "", "", std::move(doc)},
       [&ref](const ParamEntry& e, const std::string& full) { ref = parsePoint(e, full, loadFlow(e, full)); },
       [&ref] { return fmt(ref); }});
}

ParamSet& ParamSet::add(const std::string& key, std::vector<Vec2>& ref, std::string doc) {
  return addSlot({{key, "points", "", "", std::move(doc)},
                  [&ref](const ParamEntry& e, const std::string& full) {
                    const FlowValue node = loadFlow(e, full);
                    if (!node.isList) fail(e, full, "expected a list of points [[x, y], ...]");
                    std::vector<Vec2> points;
                    for (const FlowValue& p : node.items) points.push_back(parsePoint(e, full, p));
                    ref = std::move(points);
                  },
                  [&ref] {
                    std::string s = "[";
                    for (std::size_t i = 0; i < ref.size(); ++i) s += (i ? ", " : "") + fmt(ref[i]);
                    return s + "]";
                  }});
}

std::vector<std::string> ParamSet::bind(const ParamEntries& entries) const {
  std::vector<std::string> set;
  for (const ParamEntry& e : entries) {
    const std::string full = section_.empty() ? e.key : section_ + "." + e.key;
    auto slot =
        std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.info.key == e.key; });
    if (slot == slots_.end()) {
      std::string known;
      for (const Slot& s : slots_) known += (known.empty() ? "" : ", ") + s.info.key;
      throw ConfigError(e.where, full,
                        "unknown key (known: " + (known.empty() ? std::string("none") : known) + ")");
    }
    slot->set(e, full);
    set.push_back(e.key);
  }
  return set;
}

bool ParamSet::has(const std::string& key) const {
  return std::any_of(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.info.key == key; });
}

std::vector<ParamInfo> ParamSet::describe() const {
  std::vector<ParamInfo> out;
  for (const Slot& s : slots_) {
    ParamInfo info = s.info;
    info.value = s.get();
    out.push_back(std::move(info));
  }
  return out;
}

ParamEntry parseAssignment(const std::string& text, const SourceLocation& where) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(where, text, "expected key=value");
  }
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  if (!isValidUtf8(text)) throw ConfigError(where, "--set", "'" + toValidUtf8(text) + "' is not valid UTF-8");
  return {trim(text.substr(0, eq)), trim(text.substr(eq + 1)), where};
}

ParamEntries entriesUnder(const ParamEntries& entries, const std::string& section) {
  ParamEntries out;
  const std::string prefix = section + ".";
  for (const ParamEntry& e : entries) {
    if (e.key.compare(0, prefix.size(), prefix) == 0)
      out.push_back({e.key.substr(prefix.size()), e.value, e.where});
  }
  return out;
}

}  // namespace rbso

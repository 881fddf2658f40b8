#pragma once
/// @file
/// String-keyed parameters with types, ranges and docs (in the manner of OMPL's ParamSet): one
/// binder serves YAML files, `--set key=value` overrides, the resolved configuration written into
/// results, and the listing of a component's parameters.

#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rbso {

/// One raw parameter value with where it came from. `value` is YAML text: a scalar ("0.4",
/// "true", "rrtstar") or a flow sequence ("[10, 20]", "[[1, 2], [3, 4]]").
struct ParamEntry {
  std::string key;  ///< relative to its section; nested maps are dotted ("start.spread")
  std::string value;
  SourceLocation where;
};
using ParamEntries = std::vector<ParamEntry>;

/// A numeric interval; open ends exclude the bound.
struct Interval {
  double lo = -1e300;
  double hi = 1e300;
  bool loOpen = false;
  bool hiOpen = false;
  static Interval any() { return {}; }
  static Interval positive() { return {0.0, 1e300, true, false}; }
  static Interval nonNegative() { return {0.0, 1e300, false, false}; }
  static Interval unit() { return {0.0, 1.0, false, false}; }
  static Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
  std::string str() const;  ///< "(0, inf)", "[0, 1]", ...
};

/// What a parameter is, for listings (`rbso planners`) and documentation.
struct ParamInfo {
  std::string key;
  std::string type;   ///< "real", "integer", "boolean", "string", "point", "points"
  std::string range;  ///< interval or the list of choices; empty when unrestricted
  std::string value;  ///< current value as YAML text
  std::string doc;
};

/// The declared parameters of one section (a component or a scenario part), bound to fields of a
/// params struct by reference. The struct must outlive the ParamSet.
class ParamSet {
 public:
  /// @param section the dotted prefix used in messages and in resolved listings ("strategy").
  explicit ParamSet(std::string section);

  ParamSet& add(const std::string& key, double& ref, Interval range, std::string doc);
  ParamSet& add(const std::string& key, int& ref, Interval range, std::string doc);
  ParamSet& add(const std::string& key, bool& ref, std::string doc);
  ParamSet& add(const std::string& key, std::string& ref, std::vector<std::string> choices, std::string doc);
  ParamSet& add(const std::string& key, Vec2& ref, std::string doc);
  ParamSet& add(const std::string& key, std::vector<Vec2>& ref, std::string doc);

  /// Assigns every entry to its field, in order (a later entry overrides an earlier one).
  /// @return the keys that were set.
  /// @throws ConfigError naming file, line and "<section>.<key>" on an unknown key (listing the
  /// known ones) or a value of the wrong type or out of range.
  std::vector<std::string> bind(const ParamEntries& entries) const;

  /// True when `key` is declared.
  bool has(const std::string& key) const;
  /// The declared parameters with their current values, in declaration order.
  std::vector<ParamInfo> describe() const;
  const std::string& section() const { return section_; }

 private:
  struct Slot {
    ParamInfo info;
    std::function<void(const ParamEntry&, const std::string& fullKey)> set;
    std::function<std::string()> get;
  };
  ParamSet& addSlot(Slot slot);
  std::string section_;
  std::vector<Slot> slots_;
};

/// Splits "a.b.c=value" into a ParamEntry {"a.b.c", "value"} located at `where`.
/// @throws ConfigError when there is no '=' or the key is empty.
ParamEntry parseAssignment(const std::string& text, const SourceLocation& where);

/// The entries of `entries` whose key starts with "<section>.", with that prefix removed.
ParamEntries entriesUnder(const ParamEntries& entries, const std::string& section);

}  // namespace rbso

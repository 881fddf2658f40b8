#pragma once
// Private helpers for reading YAML with located errors. Every reader in core/ goes through these,
// so that every message has the same "<file>:<line>: <key>: <what>" shape.

#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/params.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>
#include <string>
#include <vector>

namespace rbso::detail {

inline int lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

template <class E>
[[noreturn]] void raise(const std::string& file, const YAML::Node& node, const std::string& key,
                        const std::string& what) {
  throw E(SourceLocation{file, lineOf(node)}, key, what);
}

inline std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// What a YAML document may expand to. Aliases make a small file a huge tree ("billion laughs"),
/// and the readers walk the tree: nodes are counted as the readers see them (an alias again at each
/// use), up to kMaxYamlNodes (about 180,000 rectangle obstacles), nested up to kMaxYamlDepth; and
/// the text is at most kMaxYamlBytes, checked before parsing (yaml-cpp reads about 1 MB/s).
inline constexpr std::size_t kMaxYamlNodes = 2000000;
inline constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;
inline constexpr int kMaxYamlDepth = 64;

template <class E>
void checkExpansion(const YAML::Node& root, const std::string& file) {
  std::size_t count = 0;
  std::vector<std::pair<YAML::Node, int>> stack{{root, 0}};
  while (!stack.empty()) {
    const YAML::Node node = stack.back().first;
    const int depth = stack.back().second;
    stack.pop_back();
    if (++count > kMaxYamlNodes) {
      throw E(SourceLocation{file, 0}, "yaml",
              "the document expands to more than 2,000,000 YAML nodes (aliases?); rbso reads at most that");
    }
    if (depth > kMaxYamlDepth) raise<E>(file, node, "yaml", "nested deeper than 64 levels");
    if (node.IsScalar() && !isValidUtf8(node.Scalar()))
      raise<E>(file, node, "yaml", "text is not valid UTF-8");
    if (node.IsSequence()) {
      for (const YAML::Node& child : node) stack.emplace_back(child, depth + 1);
    } else if (node.IsMap()) {
      for (const auto& kv : node) {
        stack.emplace_back(kv.first, depth + 1);
        stack.emplace_back(kv.second, depth + 1);
      }
    }
  }
}

/// Parses a YAML document; an empty one or a syntax error is reported with its line, one that
/// expands beyond the bounds above at line 0.
template <class E>
YAML::Node parseDocument(const std::string& text, const std::string& file) {
  if (text.size() > kMaxYamlBytes) {
    throw E(SourceLocation{file, 0}, "yaml",
            "the document is larger than 16 MiB; rbso reads YAML up to that (use a grid map format for "
            "bigger maps)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw E(SourceLocation{file, ex.mark.is_null() ? 0 : ex.mark.line + 1}, "yaml",
            "not valid YAML: " + ex.msg);
  }
  if (!root || root.IsNull()) throw E(SourceLocation{file, 0}, "yaml", "the file is empty");
  if (!root.IsMap()) raise<E>(file, root, "yaml", "expected a mapping of keys at the top level");
  checkExpansion<E>(root, file);
  return root;
}

/// Every key of `map` must be a scalar in `allowed` and appear once.
template <class E>
void checkKeys(const YAML::Node& map, const std::string& file, const std::string& prefix,
               const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar())
      raise<E>(file, kv.first, prefix.empty() ? "yaml" : prefix, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string known;
      for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
      raise<E>(file, kv.first, join(prefix, key), "unknown key (known: " + known + ")");
    }
    if (!seen.insert(key).second) raise<E>(file, kv.first, join(prefix, key), "duplicate key");
  }
}

template <class E>
const YAML::Node& requireMap(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsMap()) raise<E>(file, node, key, "expected a mapping");
  return node;
}

template <class E>
double real(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) raise<E>(file, node, key, "expected a number");
  const std::string& text = node.Scalar();
  static const std::set<std::string> kYamlNonFinite = {".nan",  ".NaN",  ".NAN",  ".inf",  ".Inf",  ".INF",
                                                       "-.inf", "-.Inf", "-.INF", "+.inf", "+.Inf", "+.INF"};
  if (kYamlNonFinite.count(text)) raise<E>(file, node, key, "number is not finite: '" + text + "'");
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE) {
    raise<E>(file, node, key, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(v)) raise<E>(file, node, key, "number is not finite: '" + text + "'");
  return v;
}

template <class E>
Vec2 point(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence() || node.size() != 2) raise<E>(file, node, key, "expected a point [x, y]");
  return {real<E>(node[0], file, key), real<E>(node[1], file, key)};
}

template <class E>
std::vector<Vec2> points(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence()) raise<E>(file, node, key, "expected a list of points [[x, y], ...]");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(point<E>(node[i], file, key + "[" + std::to_string(i) + "]"));
  }
  return out;
}

/// A node as one-line YAML flow text ("0.4", "[1, 2]", "[[1, 2], [3, 4]]").
inline std::string flowText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

/// The leaves of a mapping as ParamEntries with dotted keys; sequences stay whole values.
/// `skip` names top-level keys to leave out (e.g. "name" of a component).
template <class E>
void flatten(const YAML::Node& map, const std::string& file, const std::string& prefix, ParamEntries& out,
             const std::string& skip = "") {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar())
      raise<E>(file, kv.first, prefix.empty() ? "yaml" : prefix, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) raise<E>(file, kv.first, key, "duplicate key");
    if (prefix.empty() && key == skip) continue;
    const std::string full = join(prefix, key);
    if (kv.second.IsMap()) {
      flatten<E>(kv.second, file, full, out);
    } else if (kv.second.IsNull()) {
      raise<E>(file, kv.first, full, "has no value");
    } else {
      out.push_back({full, flowText(kv.second), {file, lineOf(kv.second)}});
    }
  }
}

}  // namespace rbso::detail

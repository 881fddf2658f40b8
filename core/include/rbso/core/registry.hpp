#pragma once
/// @file
/// Name -> factory registries for the pluggable components (planners, cost models, assigners,
/// strategies). Implementations register themselves in their own folder; users may add their own.

#include "rbso/core/error.hpp"

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rbso {

/// A registry of factories `std::unique_ptr<T>(const Context&)` by lowercase name. Thread-safe:
/// bench jobs and Python threads build components while others may register theirs.
template <class T, class Context>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(const Context&)>;

  /// Registers (or replaces) a factory under `name`.
  void add(const std::string& name, Factory factory, std::string summary = "") {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_[name] = {std::move(factory), std::move(summary)};
  }
  bool has(const std::string& name) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return entries_.count(name) != 0;
  }
  /// Registered names in alphabetical order.
  std::vector<std::string> names() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& kv : entries_) out.push_back(kv.first);
    return out;
  }
  std::string summary(const std::string& name) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return entries_.at(name).summary;
  }
  /// Builds the component registered under `name` (the factory runs outside the lock, so that it
  /// may create components itself).
  /// @throws UnknownNameError at `where` with `key`, listing the registered names.
  std::unique_ptr<T> create(const std::string& name, const Context& context, const SourceLocation& where,
                            const std::string& key) const {
    Factory factory;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(name);
      if (it == entries_.end()) {
        std::string known;
        for (const auto& kv : entries_) known += (known.empty() ? "" : ", ") + kv.first;
        throw UnknownNameError(where, key, "unknown name '" + name + "' (known: " + known + ")");
      }
      factory = it->second.factory;
    }
    return factory(context);
  }

 private:
  struct Entry {
    Factory factory;
    std::string summary;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace rbso

#pragma once
/// @file
/// The exception types of rbso. Libraries throw them for misuse and bad input; apps/ maps them to
/// exit codes (2 for every one of them). Outcomes (a plan not found, a target not reached) are values,
/// never exceptions.

#include <stdexcept>
#include <string>

namespace rbso {

/// Where a piece of input came from: a file and a 1-based line. Line 0 means the file as a whole
/// (it is missing, empty, not text, ...). The file may be a pseudo-name such as "--set".
struct SourceLocation {
  std::string file;
  int line = 0;
};

/// Base of every rbso exception.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad input with a location: the message reads "<file>:<line>: <key>: <what>", on one line.
class InputError : public Error {
 public:
  InputError(SourceLocation where, std::string key, std::string what);
  const SourceLocation& where() const noexcept { return where_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& what_only() const noexcept { return what_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string what_;
};

/// A map file (any format) that cannot be read or describes an invalid world.
class MapFormatError : public InputError {
 public:
  using InputError::InputError;
};

/// A scenario, experiment or parameter that is malformed, out of range or unknown.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// A registry lookup for a name nobody registered; the message lists the known names.
class UnknownNameError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// Geometry that violates an invariant (a polygon with fewer than 3 vertices, self-intersecting,
/// non-finite, ...). Carries no location; readers catch it and rethrow with one.
class GeometryError : public Error {
 public:
  using Error::Error;
};

/// A run stopped by its cancel flag (SIGINT, an embedding application's stop button) before it
/// ended: nothing of it is published.
class Interrupted : public Error {
 public:
  using Error::Error;
};

}  // namespace rbso

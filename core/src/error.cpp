#include "rbso/core/error.hpp"

namespace rbso {
namespace {

std::string format(const SourceLocation& where, const std::string& key, const std::string& what) {
  std::string message = where.file + ":" + std::to_string(where.line) + ": ";
  if (!key.empty()) message += key + ": ";
  message += what;
  // One line, always: a message quoting file content must not break the line-based contract.
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

}  // namespace

InputError::InputError(SourceLocation where, std::string key, std::string what)
    : Error(format(where, key, what)),
      where_(std::move(where)),
      key_(std::move(key)),
      what_(std::move(what)) {}

}  // namespace rbso

#pragma once
/// @file
/// Whole-file reading with located errors, and atomic writing.

#include <string>

namespace rbso {

/// Reads a whole text file. `key` names what referred to the file (for messages).
/// @throws InputError-derived MapFormatError or ConfigError (per `asMap`) at line 0 when the file
/// is missing, a directory, unreadable, empty or not text (contains NUL bytes).
std::string readTextFile(const std::string& path, const std::string& key, bool asMap);

/// Writes `content` to `path` atomically: a temporary file in the same folder, flushed to disk,
/// then renamed over `path`, so a reader never sees a torn file.
/// @throws Error when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Flushes a folder's entries (new or renamed files) to disk; best effort, never throws.
void syncDirectory(const std::string& dir);

}  // namespace rbso

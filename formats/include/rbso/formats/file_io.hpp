#pragma once
/// @file
/// Whole-file reading with located errors, and atomic writing.

#include <cstdint>
#include <string>

namespace rbso {

/// The most bytes a text input (map, scenario, experiment, .scen) may have: 256 MiB.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256} << 20;
/// The most bytes an image input (PGM, PPM) may have: 2 GiB.
inline constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{2} << 30;

/// The bytes of a REGULAR file of at most `maxBytes`. A FIFO, a device (/dev/zero), a socket or a
/// directory is refused before it is opened, so nothing blocks or reads without end. On failure
/// returns "" and sets `why` ("file not found", "is a FIFO, not a regular file", "is larger than
/// 256 MiB", ...); `why` is empty on success.
std::string readRegularFile(const std::string& path, std::uintmax_t maxBytes, std::string& why);

/// Reads a whole text file. `key` names what referred to the file (for messages).
/// @throws InputError-derived MapFormatError or ConfigError (per `asMap`) at line 0 when the file
/// is missing, not a regular file, larger than kMaxTextFileBytes, unreadable, empty or not text
/// (contains NUL bytes).
std::string readTextFile(const std::string& path, const std::string& key, bool asMap);

/// Writes `content` to `path` atomically: a temporary file in the same folder, flushed to disk,
/// then renamed over `path`, so a reader never sees a torn file.
/// @throws Error when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Flushes a folder's entries (new or renamed files) to disk; best effort, never throws.
void syncDirectory(const std::string& dir);

}  // namespace rbso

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

/// An exclusive lock on a folder (flock on DIR/.lock) held for the object's life, so that two rbso
/// processes never write into one folder. Released by the kernel if the process dies.
class FolderLock {
 public:
  /// @throws ConfigError at `dir` / `key` when another process holds the lock; Error when the lock
  ///         file cannot be opened.
  FolderLock(const std::string& dir, const std::string& key);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The output folder of one `rbso run`, published as a whole. The folder is locked; leftovers of
/// killed runs (DIR/.staging.* folders, DIR/.*.tmp.* files) are removed; the run writes its files
/// into a private staging folder (stagePath()); publish() then removes every file an earlier run
/// left (results.json first) and moves the new files in with results.json LAST. So a folder with
/// results.json holds the files of exactly one complete run, and a run that fails (or is killed
/// before publishing) leaves the previous run's files as they were.
class RunFolder {
 public:
  /// Creates `dir` when needed. @throws ConfigError (key "--out") when it cannot be created or is busy.
  explicit RunFolder(const std::string& dir);
  /// Removes the staging folder unless published.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Where to write the file `name` now.
  std::string stagePath(const std::string& name) const;
  /// The staging folder itself.
  const std::string& staging() const { return staging_; }
  /// Publishes the staged files (see the class comment). @throws Error when a move fails.
  void publish();

  /// True for the file names a run writes (results.json, trajectory.csv, iterations.jsonl,
  /// progress.svg, snapshot-*.svg, iteration-*.svg): what publish() removes of an earlier run.
  static bool isRunFile(const std::string& name);

 private:
  std::string dir_;
  std::string staging_;
  FolderLock lock_;
  bool published_ = false;
};

}  // namespace rbso

#include "rbso/formats/file_io.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace rbso {

namespace {

std::string sizeText(std::uintmax_t bytes) {
  return bytes >= (std::uintmax_t{1} << 30) ? std::to_string(bytes >> 30) + " GiB"
                                            : std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

std::string readRegularFile(const std::string& path, std::uintmax_t maxBytes, std::string& why) {
  namespace fs = std::filesystem;
  why.clear();
  const auto fail = [&](std::string what) {
    why = std::move(what);
    return std::string();
  };
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows links: what would be opened
  if (ec || !fs::exists(status)) return fail("file not found");
  switch (status.type()) {
    case fs::file_type::regular:
      break;
    case fs::file_type::directory:
      return fail("is a directory, not a file");
    case fs::file_type::fifo:
      return fail("is a FIFO, not a regular file");
    case fs::file_type::character:
    case fs::file_type::block:
      return fail("is a device, not a regular file");
    case fs::file_type::socket:
      return fail("is a socket, not a regular file");
    default:
      return fail("is not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return fail("cannot read its size: " + ec.message());
  if (size > maxBytes) return fail("is larger than " + sizeText(maxBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(std::string("cannot open: ") + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.bad()) return fail("read error");
  bytes.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank meanwhile
  return bytes;
}

std::string readTextFile(const std::string& path, const std::string& key, bool asMap) {
  auto fail = [&](const std::string& what) -> std::string {
    if (asMap) throw MapFormatError({path, 0}, key, what);
    throw ConfigError({path, 0}, key, what);
  };
  std::string why;
  std::string text = readRegularFile(path, kMaxTextFileBytes, why);
  if (!why.empty()) return fail(why);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return fail("the file is empty");
  if (text.find('\0') != std::string::npos) return fail("not a text file (contains NUL bytes)");
  return text;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp =
      target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw Error(path + ": cannot write: " + reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot write: " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot write: " + reason);
  }
  syncDirectory(target.parent_path().empty() ? std::string(".") : target.parent_path().string());
}

void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the data itself is already on disk
  ::fsync(fd);
  ::close(fd);
}

FolderLock::FolderLock(const std::string& dir, const std::string& key) {
  const std::string path = (std::filesystem::path(dir) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw ConfigError({dir, 0}, key, "another rbso process is writing to this folder");
  }
}

FolderLock::~FolderLock() { ::close(fd_); }  // closing releases the lock

namespace {

std::string createdFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError({dir, 0}, "--out", "cannot create the output folder: " + ec.message());
  return dir;
}

bool hasPrefix(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The entries of `dir` whose file name `keep` accepts, listed before any is touched (removing
// entries while a directory is being read may skip or repeat others).
template <class Keep>
std::vector<std::filesystem::path> entriesOf(const std::string& dir, Keep keep) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(dir, ec)) {
    if (keep(e)) out.push_back(e.path());
  }
  return out;
}

bool hasSuffix(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RunFolder::RunFolder(const std::string& dir) : dir_(createdFolder(dir)), lock_(dir_, "--out") {
  namespace fs = std::filesystem;
  std::error_code ec;
  // Under the lock, anything staged or half-written belongs to a run that died.
  const auto leftovers = entriesOf(dir_, [](const fs::directory_entry& e) {
    const std::string name = e.path().filename().string();
    return hasPrefix(name, ".staging.") || (hasPrefix(name, ".") && name.find(".tmp.") != std::string::npos);
  });
  for (const fs::path& p : leftovers) fs::remove_all(p, ec);
  staging_ = (fs::path(dir_) / (".staging." + std::to_string(::getpid()))).string();
  fs::create_directories(staging_, ec);
  if (ec) throw ConfigError({dir_, 0}, "--out", "cannot create a staging folder: " + ec.message());
}

RunFolder::~RunFolder() {
  if (published_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

std::string RunFolder::stagePath(const std::string& name) const {
  return (std::filesystem::path(staging_) / name).string();
}

bool RunFolder::isRunFile(const std::string& name) {
  return name == "results.json" || name == "trajectory.csv" || name == "iterations.jsonl" ||
         name == "progress.svg" || (hasPrefix(name, "snapshot-") && hasSuffix(name, ".svg")) ||
         (hasPrefix(name, "iteration-") && hasSuffix(name, ".svg"));
}

void RunFolder::publish() {
  namespace fs = std::filesystem;
  const fs::path dir(dir_);
  std::error_code ec;
  // 1. The earlier run's files, results.json first: from here the folder holds no complete run.
  fs::remove(dir / "results.json", ec);
  syncDirectory(dir_);
  const auto earlier = entriesOf(dir_, [](const fs::directory_entry& e) {
    return e.is_regular_file() && isRunFile(e.path().filename().string());
  });
  for (const fs::path& p : earlier) fs::remove(p, ec);
  // 2. The new files, results.json last.
  std::vector<fs::path> staged = entriesOf(staging_, [](const fs::directory_entry&) { return true; });
  std::sort(staged.begin(), staged.end(), [](const fs::path& a, const fs::path& b) {
    const bool ra = a.filename() == "results.json", rb = b.filename() == "results.json";
    return ra != rb ? rb : a < b;
  });
  for (const fs::path& p : staged) {
    if (std::rename(p.c_str(), (dir / p.filename()).c_str()) != 0) {
      throw Error(dir_ + ": cannot publish " + p.filename().string() + ": " + std::strerror(errno));
    }
  }
  syncDirectory(dir_);
  fs::remove(staging_, ec);
  published_ = true;
}

}  // namespace rbso

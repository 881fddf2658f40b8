#pragma once
// Running the rbso executable from tests as a user would: exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rbso::test {

struct CliOutcome {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The folder of this process under the system temp folder (created; kept as it is).
inline std::filesystem::path processScratch() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rbso_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// A fresh folder under the system temp folder, private to this process and `name`.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = processScratch() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `rbso ARGS` (ARGS as shell words) with stdin closed.
inline CliOutcome runRbso(const std::string& args) {
  const std::filesystem::path dir = processScratch();
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("'") + RBSO_BINARY + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliOutcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace rbso::test

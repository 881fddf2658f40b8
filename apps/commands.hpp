#pragma once
// The subcommands of the rbso CLI. Each add*() registers its CLI11 subcommands; the one the user
// selected is run by runSelected() after parsing.

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <functional>

namespace rbso::cli {

/// Registers `rbso map info|validate|convert|render|generate`.
void addMapCommands(CLI::App& app);

/// Registers `rbso plan` and `rbso planners`.
void addPlanCommands(CLI::App& app);

/// Registers `rbso bench` and `rbso bench merge`.
void addBenchCommand(CLI::App& app);

/// Registers `rbso run`.
void addRunCommand(CLI::App& app);

/// Sets the action run after a successful parse (each subcommand's callback calls it).
void select(std::function<int()> action);

/// Runs the selected subcommand's action; returns its exit code.
int runSelected();

/// SIGINT sets flag() for as long as the scope lives (the previous handler comes back after):
/// commands pass flag() as their cancel flag and exit 130, the shell's code for SIGINT.
class SigintScope {
 public:
  SigintScope();
  ~SigintScope();
  SigintScope(const SigintScope&) = delete;
  SigintScope& operator=(const SigintScope&) = delete;
  const std::atomic<bool>& flag() const;

 private:
  void (*previous_)(int) = SIG_DFL;
};

}  // namespace rbso::cli

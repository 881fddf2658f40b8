#pragma once
// The subcommands of the rbso CLI. Each add*() registers its CLI11 subcommands; the one the user
// selected is run by runSelected() after parsing.

#include <CLI/CLI.hpp>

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

}  // namespace rbso::cli

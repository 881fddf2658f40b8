// The rbso command line. Composes the library from configuration; maps every rbso exception to an
// exit code: 0 success, 1 the run itself failed, 2 bad input (one line "<file>:<line>: <key>: <what>").

#include "commands.hpp"

#include "rbso/core/error.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{
      "rbso: multi-target search by robot swarms (Robotic Brain Storm Optimization) with "
      "pluggable motion planners"};
  app.set_version_flag("--version", std::string("rbso ") + RBSO_VERSION);
  app.require_subcommand(1);
  rbso::cli::addRunCommand(app);
  rbso::cli::addPlanCommands(app);
  rbso::cli::addBenchCommand(app);
  rbso::cli::addMapCommands(app);
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      // CLI11's own codes vary by error; bad arguments are bad input, exit 2 on one line.
      std::cerr << "rbso: " << e.what() << " (see rbso --help)\n";
      return 2;
    }
    return rbso::cli::runSelected();
  } catch (const rbso::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const rbso::Error& e) {
    std::cerr << "rbso: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rbso: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "rbso: internal error\n";
    return 1;
  }
}

#include "commands.hpp"

#include "rbso/reports/json.hpp"

#include "rbso/core/error.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/reports/run_output.hpp"
#include "rbso/reports/run_render.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace rbso::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::optional<std::string> planner;
  std::optional<std::string> seed;  // parsed by the scenario: digits only, located errors
  std::vector<std::string> sets;
  std::string out = "out/run";
  bool render = false;
  std::vector<int> renderSteps{1, 400, 1000, 2500, 4000, 5000, 6000, 8000};
  bool trace = false;
  std::vector<int> renderIterations{0, 1, 2};
  bool noTrajectory = false;
};

/// One line of iterations.jsonl (docs/algorithm.md §8).
std::string traceLine(const IterationRecord& it) { return nlohmann::json(it).dump() + "\n"; }

std::string stepText(const std::optional<int>& s) { return s ? std::to_string(*s) : "-"; }

int run(const RunArgs& args) {
  const auto wallStart = std::chrono::steady_clock::now();
  std::vector<ParamEntry> overrides;
  const SourceLocation cli{"--set", 0};
  for (const std::string& s : args.sets) overrides.push_back(parseAssignment(s, cli));
  if (args.planner) overrides.push_back({"planner.name", *args.planner, {"--planner", 0}});
  if (args.seed) overrides.push_back({"seed", *args.seed, {"--seed", 0}});
  Scenario scenario = loadScenarioOrMap(args.scenario, overrides);
  MissionSetup setup(std::move(scenario));
  const Scenario& sc = setup.scenario();

  // Locked for this run; every file is staged and published together at the end, results.json
  // last (see RunFolder): a failed or killed run leaves the folder's previous run as it was.
  RunFolder folder(args.out);

  MissionOptions options;
  // The trajectory goes to disk as the mission runs; it is kept in memory only to draw pictures.
  options.recordTrajectory = args.render;
  std::unique_ptr<std::ofstream> trajectory;
  std::string rows;
  const bool streamTrajectory = !args.noTrajectory && !args.render;
  if (streamTrajectory) {
    trajectory = std::make_unique<std::ofstream>(folder.stagePath("trajectory.csv"), std::ios::binary);
    if (!*trajectory) throw Error(args.out + ": cannot write trajectory.csv");
    *trajectory << trajectoryCsvHeader();
    options.onPositions = [&](int step, const std::vector<Vec2>& positions) {
      appendTrajectoryCsvRows(rows, step, positions);
      if (rows.size() > (1u << 20)) {
        *trajectory << rows;
        rows.clear();
      }
    };
  }
  std::unique_ptr<std::ofstream> trace;
  const std::string tracePath = folder.stagePath("iterations.jsonl");
  std::vector<IterationRecord> toDraw;  // iterations to render (with --render --trace)
  if (args.trace) {
    trace = std::make_unique<std::ofstream>(tracePath, std::ios::trunc);
    if (!*trace) throw ConfigError({tracePath, 0}, "--trace", "cannot write the trace file");
    options.onIteration = [&](const IterationRecord& it) {
      *trace << traceLine(it);
      trace->flush();  // a long or interrupted mission still leaves a readable log
      if (args.render &&
          std::count(args.renderIterations.begin(), args.renderIterations.end(), it.iteration)) {
        toDraw.push_back(it);
      }
    };
  }

  const SigintScope sigint;  // SIGINT stops the mission at its next step; nothing is published
  options.cancel = &sigint.flag();
  RunRecord record;
  try {
    record = setup.run(options);
  } catch (const Interrupted&) {
    std::cerr << "rbso run: interrupted (nothing written: " << args.out << " keeps its previous run)\n";
    return 130;  // the shell's code for SIGINT
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

  RunInfo info{RBSO_VERSION, wall, setup.resolvedConfig()};
  if (trajectory) {
    *trajectory << rows;
    trajectory->close();
    if (!*trajectory) throw Error(args.out + ": cannot write trajectory.csv");
  }
  writeRunFiles(folder.staging(), sc, record, info, !args.noTrajectory && !streamTrajectory);
  std::vector<std::string> written{"results.json"};
  if (!args.noTrajectory) written.push_back("trajectory.csv");
  if (args.trace) written.push_back("iterations.jsonl");
  if (args.render) {
    std::vector<int> steps = args.renderSteps;
    steps.push_back(record.steps);  // the last step too, drawn once when it was asked for as well
    std::sort(steps.begin(), steps.end());
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
    for (int s : steps) {
      if (s > record.steps) continue;
      const std::string name = "snapshot-" + std::to_string(s) + ".svg";
      writeFileAtomically(folder.stagePath(name),
                          renderSnapshotSvg(sc.world, record, sc.swarm.robots, s, sc.swarm.radius));
      written.push_back(name);
    }
    for (const IterationRecord& it : toDraw) {
      std::vector<bool> found(record.targets.size(), false);
      for (const CaptureEvent& c : record.captures) found[c.target] = found[c.target] || c.step < it.step;
      const std::string name = "iteration-" + std::to_string(it.iteration) + ".svg";
      writeFileAtomically(folder.stagePath(name),
                          renderIterationSvg(sc.world, it, record.targets, found, sc.swarm.radius));
      written.push_back(name);
    }
    writeFileAtomically(
        folder.stagePath("progress.svg"),
        renderProgressSvg(record, sc.mission.dt, sc.world.name + ", seed " + std::to_string(sc.seed)));
    written.push_back("progress.svg");
  }
  if (trace) trace->close();
  folder.publish();

  // The one-screen summary.
  const int total = static_cast<int>(record.targets.size());
  const double simulated = record.steps * sc.mission.dt;
  std::ostringstream o;
  o << std::fixed;
  o << "rbso run " << args.scenario << "  (seed " << sc.seed << ", " << sc.swarm.robots << " robots, planner "
    << sc.planner.name << ", strategy " << sc.strategy.name << ")\n";
  o << "  targets found  " << record.targetsFound() << " / " << total << "   first at step "
    << stepText(record.stepOfCapture(1)) << ", half at " << stepText(record.stepOfCapture((total + 1) / 2))
    << ", all at " << stepText(record.stepOfCapture(total)) << "\n";
  o << "  found by step ";
  for (int frac = 1; frac <= 8; ++frac) {
    const int s = static_cast<int>(static_cast<long long>(record.steps) * frac / 8);
    const auto found = std::count_if(record.captures.begin(), record.captures.end(),
                                     [&](const CaptureEvent& c) { return c.step <= s; });
    o << " " << s << ":" << found;
  }
  o << "\n";
  o << std::setprecision(1) << "  steps          " << record.steps << "  (" << simulated << " s simulated), "
    << record.iterations << " iterations\n";
  o << "  path length    " << record.pathLengthTotal << " units driven in all\n";
  o << "  collisions     " << record.robotRobotCollisions << " robot-robot, "
    << record.robotObstacleCollisions << " robot-obstacle; " << record.stuckEvents
    << " stuck robot-iterations\n";
  o << std::setprecision(3) << "  planning       " << record.planningQueries << " queries, "
    << record.planningFailures << " not solved, " << record.planningTime << " s\n";
  o << "  wall time      " << wall << " s  (real-time factor " << std::setprecision(0)
    << (wall > 0 ? simulated / wall : 0.0) << "x)\n";
  o << "  wrote          " << args.out << "/{";
  for (std::size_t i = 0; i < written.size(); ++i) o << (i ? "," : "") << written[i];
  o << "}\n";
  std::cout << o.str();
  return 0;
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one RBSO mission of a scenario");
  cmd->add_option("SCENARIO", args->scenario, "scenario file, or a map file (run with the default scenario)")
      ->required();
  cmd->add_option("--planner", args->planner, "planner name (overrides planner.name)");
  cmd->add_option("--seed", args->seed, "random seed (overrides seed)");
  cmd->add_option("--set", args->sets, "override a setting, e.g. --set strategy.p_one=0.3 (repeatable)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--render", args->render, "write SVG snapshots (paper Fig. 3 style) and a progress plot");
  cmd->add_option("--render-steps", args->renderSteps, "steps to draw snapshots at")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_flag("--trace", args->trace,
                "write iterations.jsonl: every iteration's groups, goals, costs, assignment");
  cmd->add_option("--render-iterations", args->renderIterations,
                  "with --render --trace: iterations to draw (groups, centres, goals, assignment)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_flag("--no-trajectory", args->noTrajectory, "do not write trajectory.csv");
  cmd->callback([args] { select([args] { return run(*args); }); });
}

}  // namespace rbso::cli

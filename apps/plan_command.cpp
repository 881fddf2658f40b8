#include "commands.hpp"

#include "rbso/reports/json.hpp"

#include "rbso/core/format.hpp"

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/setup/mission_setup.hpp"
#include "rbso/setup/query_planner.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace rbso::cli {
namespace {

struct PlanArgs {
  std::string map;
  std::vector<double> start;
  std::vector<double> goal;
  std::string planner = "bug";
  double radius = 5.0;
  double timeLimit = 1.0;
  std::vector<std::string> params;
  std::string seed = "1";  // parseSeedText: digits only
  bool json = false;
};

struct PlannersArgs {
  bool json = false;
};

int plan(const PlanArgs& args) {
  registerBuiltins();
  const Scenario scenario = loadScenarioOrMap(args.map);
  const World& world = scenario.world;
  const CollisionWorld collision(world);
  const SourceLocation cli{"command line", 0};
  if (!(args.radius >= 0.0) || !std::isfinite(args.radius))
    throw ConfigError(cli, "--radius", "must be >= 0");
  if (!(args.timeLimit > 0.0) || !std::isfinite(args.timeLimit))
    throw ConfigError(cli, "--time-limit", "must be > 0");
  const Vec2 start(args.start[0], args.start[1]), goal(args.goal[0], args.goal[1]);
  for (const auto& [key, p] : {std::pair<const char*, Vec2>{"--start", start}, {"--goal", goal}}) {
    if (!p.allFinite()) throw ConfigError(cli, key, "is not a finite point");
    if (!collision.discFree(p, args.radius)) {
      std::ostringstream what;
      what << "a robot of radius " << args.radius << " at (" << p.x() << ", " << p.y()
           << ") overlaps an obstacle or leaves the map bounds";
      throw ConfigError({args.map, 0}, key, what.str());
    }
  }
  ParamEntries entries;
  for (const std::string& s : args.params) {
    ParamEntry e = parseAssignment(s, {"--param", 0});
    if (e.key.rfind("planner.", 0) == 0) e.key = e.key.substr(8);
    entries.push_back(e);
  }
  std::unique_ptr<Planner> planner = makeQueryPlanner(args.planner, collision, entries, args.timeLimit,
                                                      parseSeedText(args.seed, {"--seed", 0}, "seed"));
  const auto begin = std::chrono::steady_clock::now();
  PlanResult result;
  StopCondition stop = StopCondition::after(args.timeLimit);
  {
    const SigintScope sigint;  // SIGINT stops the query at its next poll
    stop.cancel = &sigint.flag();
    try {
      result = planner->plan({start, goal, args.radius}, stop);
    } catch (const GeometryError& e) {
      // Every built-in planner plans for a point robot; one that refuses radius 0 (a plug-in) makes
      // it bad input, located at the option.
      if (args.radius > 0.0) throw;
      throw ConfigError(cli, "--radius", std::string("0 is not accepted by this planner (") + e.what() + ")");
    }
    if (sigint.flag().load()) {
      std::cerr << "rbso plan: interrupted\n";
      return 130;  // the shell's code for SIGINT
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (args.json) {
    nlohmann::json j;
    j["solved"] = result.solved();
    j["status"] = toString(result.status);
    j["length"] = result.length;
    // What lazy allocation prices the pair at before planning it (the straight line unless the
    // planner knows a tighter bound: Bug2).
    j["length_bound"] = planner->lengthBounds({{start, goal, args.radius}}).front();
    j["time_s"] = seconds;
    j["planner"] = args.planner;
    j["path"] = result.path;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << args.planner << ": " << toString(result.status) << ", length " << result.length << ", "
              << result.path.size() << " waypoints, " << std::setprecision(3) << seconds * 1000.0 << " ms\n";
  }
  // As OMPL's demos: a query that is not solved exactly is a failed run (its answer is printed).
  return result.solved() ? 0 : 1;
}

int planners(const PlannersArgs& args) {
  registerBuiltins();
  World world;
  world.bounds = Rect{{0, 0}, {1000, 1000}};
  const CollisionWorld collision(world);
  nlohmann::json all = nlohmann::json::array();
  std::ostringstream text;
  for (const std::string& name : plannerRegistry().names()) {
    const std::unique_ptr<Planner> planner =
        plannerRegistry().create(name, {&collision, {}, 1}, {"planners", 0}, name);
    const PlannerCaps caps = planner->caps();
    nlohmann::json j;
    j["name"] = name;
    j["summary"] = plannerRegistry().summary(name);
    j.update(nlohmann::json(caps));
    const std::vector<ParamInfo> params = planner->params();
    text << name << "  " << plannerRegistry().summary(name) << "\n";
    for (const ParamInfo& info : params) {
      text << "    " << std::left << std::setw(26) << info.key << std::setw(9) << info.type << std::setw(22)
           << (info.range.empty() ? "-" : info.range) << " default " << info.value << "\n";
    }
    j["params"] = params;
    all.push_back(j);
  }
  std::cout << (args.json ? all.dump(2) + "\n" : text.str());
  return 0;
}

}  // namespace

void addPlanCommands(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one path for a disc robot on a map");
  cmd->add_option("--map", args->map, "map file (or a scenario: its map)")->required();
  cmd->add_option("--start", args->start, "start X,Y")->required()->expected(2)->delimiter(',');
  cmd->add_option("--goal", args->goal, "goal X,Y")->required()->expected(2)->delimiter(',');
  cmd->add_option("--planner", args->planner, "planner name (see rbso planners)")->capture_default_str();
  cmd->add_option("--radius", args->radius, "robot radius, units")->capture_default_str();
  cmd->add_option("--time-limit", args->timeLimit, "seconds for the query")->capture_default_str();
  cmd->add_option("--param", args->params, "planner parameter key=value (repeatable), e.g. --param range=50");
  cmd->add_option("--seed", args->seed, "seed for randomised planners")->capture_default_str();
  cmd->add_flag("--json", args->json, "print {solved, status, length, time_s, path} as JSON");
  cmd->footer(
      "Exit: 0 solved exactly; 1 not solved (approximate, trapped, timeout: the answer is still "
      "printed); 2 bad input; 130 interrupted.");
  cmd->callback([args] { select([args] { return plan(*args); }); });

  auto list = std::make_shared<PlannersArgs>();
  CLI::App* planners_ = app.add_subcommand("planners", "List every registered planner with its parameters");
  planners_->add_flag("--json", list->json, "print JSON");
  planners_->callback([list] { select([list] { return planners(*list); }); });
}

}  // namespace rbso::cli

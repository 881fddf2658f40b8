#include "commands.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/file_io.hpp"
#include "rbso/core/map_io.hpp"
#include "rbso/core/scenario.hpp"
#include "rbso/core/svg.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>
#include <memory>

namespace rbso::cli {
namespace {

std::function<int()> g_action;

struct MapArgs {
  std::string file;
  bool json = false;
  std::string out;
};

/// A map file, or a scenario file (then its map with its listed targets and robot starts).
struct LoadedMap {
  World world;
  bool fromScenario = false;
  double robotRadius = 5.0;
};

LoadedMap loadMapOrScenario(const std::string& path) {
  LoadedMap m;
  if (looksLikeScenario(path)) {
    const Scenario s = loadScenario(path);
    m.world = s.world;
    m.world.targets = s.targets.listed;
    m.world.robotStarts = s.swarm.start.positions;
    m.fromScenario = true;
    m.robotRadius = s.swarm.radius;
  } else {
    m.world = loadMap(path);
  }
  return m;
}

nlohmann::json pointJson(const Vec2& p) { return {p.x(), p.y()}; }

int info(const MapArgs& args) {
  const LoadedMap m = loadMapOrScenario(args.file);
  const World& w = m.world;
  std::map<std::string, int> kinds{{"rect", 0}, {"circle", 0}, {"polygon", 0}};
  for (const Shape& s : w.obstacles) {
    kinds[s.index() == 0 ? "rect" : s.index() == 1 ? "circle" : "polygon"]++;
  }
  const double freeArea = w.freeArea();
  if (args.json) {
    nlohmann::json j;
    j["file"] = args.file;
    j["kind"] = m.fromScenario ? "scenario" : "map";
    j["format"] = "native";
    j["name"] = w.name;
    j["bounds"] = {{"min", pointJson(w.bounds.min)}, {"max", pointJson(w.bounds.max)}};
    j["obstacles"] = w.obstacles.size();
    j["obstacle_kinds"] = kinds;
    j["free_area"] = freeArea;
    j["free_fraction"] = freeArea / (w.bounds.width() * w.bounds.height());
    j["targets"] = w.targets.size();
    j["robot_starts"] = w.robotStarts.size();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << args.file << " (" << (m.fromScenario ? "scenario" : "map") << ", native)\n"
              << "  name:        " << w.name << "\n"
              << "  bounds:      [" << w.bounds.min.x() << ", " << w.bounds.min.y() << "] - ["
              << w.bounds.max.x() << ", " << w.bounds.max.y() << "]  (" << w.bounds.width() << " x "
              << w.bounds.height() << ")\n"
              << "  obstacles:   " << w.obstacles.size() << "  (" << kinds["rect"] << " rect, "
              << kinds["circle"] << " circle, " << kinds["polygon"] << " polygon)\n"
              << "  free area:   " << freeArea << "  ("
              << 100.0 * freeArea / (w.bounds.width() * w.bounds.height()) << "% of the bounds)\n"
              << "  targets:     " << w.targets.size() << "\n"
              << "  robot starts: " << w.robotStarts.size() << "\n";
  }
  return 0;
}

int validateMap(const MapArgs& args) {
  const LoadedMap m = loadMapOrScenario(args.file);
  std::cout << args.file << ": ok (" << (m.fromScenario ? "scenario, " : "") << m.world.obstacles.size()
            << " obstacles, " << m.world.targets.size() << " targets)\n";
  return 0;
}

int render(const MapArgs& args) {
  const LoadedMap m = loadMapOrScenario(args.file);
  WorldPictureOptions options;
  options.robotRadius = m.robotRadius;
  options.title = m.world.name;
  writeFileAtomically(args.out, renderWorldSvg(m.world, options));
  std::cout << "wrote " << args.out << "\n";
  return 0;
}

}  // namespace

void select(std::function<int()> action) { g_action = std::move(action); }

int runSelected() { return g_action ? g_action() : 0; }

void addMapCommands(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Inspect, validate and draw maps (or a scenario's map)");
  map->require_subcommand(1);
  auto args = std::make_shared<MapArgs>();
  auto addFile = [&](CLI::App* sub) {
    sub->add_option("MAP", args->file, "map file, or a scenario file (its map, targets, starts)")->required();
  };

  CLI::App* infoCmd = map->add_subcommand("info", "Bounds, obstacle count and free area of a map");
  addFile(infoCmd);
  infoCmd->add_flag("--json", args->json, "print JSON instead of text");
  infoCmd->callback([args] { select([args] { return info(*args); }); });

  CLI::App* validateCmd = map->add_subcommand("validate", "Check a map file; exit 2 with the first error");
  addFile(validateCmd);
  validateCmd->callback([args] { select([args] { return validateMap(*args); }); });

  CLI::App* renderCmd = map->add_subcommand("render", "Draw a map as SVG (y up)");
  addFile(renderCmd);
  renderCmd->add_option("--out", args->out, "output SVG file")->required();
  renderCmd->callback([args] { select([args] { return render(*args); }); });
}

}  // namespace rbso::cli

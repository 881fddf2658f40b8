#include "commands.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/file_io.hpp"
#include "rbso/core/map_generator.hpp"
#include "rbso/core/map_io.hpp"
#include "rbso/core/placement.hpp"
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

struct GenerateArgs {
  std::string out;
  std::string name = "random-rects";
  std::uint64_t seed = 1;
  std::vector<double> size{1000.0, 1000.0};
  RectMapSpec spec;
  int targets = 0;
  double clearance = 5.0;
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
    const Placement placed = placeEntities(s);  // the mission's own placement for this seed
    m.world = s.world;
    m.world.targets = placed.targets;
    m.world.robotStarts = placed.robotStarts;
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

int generate(GenerateArgs args) {
  args.spec.bounds = Rect{{0.0, 0.0}, {args.size[0], args.size[1]}};
  Rng rng(args.seed);
  World world;
  try {
    validate(args.spec.bounds);
    world = generateRectMap(args.spec, rng);
    world.targets = sampleFreePoints(world, args.targets, args.clearance, 2.0 * args.clearance, rng);
  } catch (const GeometryError& ex) {
    throw ConfigError({"command line", 0}, "map generate", ex.what());
  }
  world.name = args.name;
  saveMap(world, args.out);
  std::cout << "wrote " << args.out << " (" << world.obstacles.size() << " rectangles, "
            << world.targets.size() << " targets, seed " << args.seed << ")\n";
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

  auto gen = std::make_shared<GenerateArgs>();
  CLI::App* genCmd = map->add_subcommand("generate", "Write a seeded paper-style map: random rectangles");
  genCmd->add_option("--out", gen->out, "output map file (native YAML)")->required();
  genCmd->add_option("--name", gen->name, "map name")->capture_default_str();
  genCmd->add_option("--seed", gen->seed, "random seed")->capture_default_str();
  genCmd->add_option("--size", gen->size, "bounds width and height, units")->expected(2)->capture_default_str();
  genCmd->add_option("--count", gen->spec.count, "number of rectangles")->capture_default_str();
  genCmd->add_option("--min-size", gen->spec.minSize, "smallest rectangle side, units")->capture_default_str();
  genCmd->add_option("--max-size", gen->spec.maxSize, "largest rectangle side, units")->capture_default_str();
  genCmd->add_option("--min-gap", gen->spec.minGap, "clearance between rectangles and to the edge, units")
      ->capture_default_str();
  genCmd->add_option("--targets", gen->targets, "targets to list in the map, placed in free space")
      ->capture_default_str();
  genCmd->add_option("--clearance", gen->clearance, "free radius around each target, units")->capture_default_str();
  genCmd->callback([gen] { select([gen] { return generate(*gen); }); });
}

}  // namespace rbso::cli

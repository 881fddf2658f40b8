#include "commands.hpp"

#include "rbso/reports/json.hpp"

#include "rbso/core/error.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/engine/placement.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/reports/svg.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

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

struct ConvertArgs {
  std::string in;
  std::string out;
  std::string to;                  // native | movingai | ros | ppm; "" = from the output's extension
  double resolution = 0.0;         // cell side for rasterising; 0 = the input grid's own (1 for native maps)
  std::string raster = "overlap";  // which cells an obstacle blocks: overlap | centre
};

/// A map file, or a scenario file (then its map with its listed targets and robot starts).
struct LoadedMap {
  World world;
  bool fromScenario = false;
  double robotRadius = 5.0;
  std::optional<GridFile> grid;  ///< the grid, when the map is a grid format
  double loadSeconds = 0.0;      ///< time to read the map (and merge a grid's cells)
};

LoadedMap loadMapOrScenario(const std::string& path) {
  LoadedMap m;
  const auto t0 = std::chrono::steady_clock::now();
  if (looksLikeScenario(path)) {
    const Scenario s = loadScenario(path);
    const Placement placed = placeEntities(s);  // the mission's own placement for this seed
    m.world = s.world;
    m.world.targets = placed.targets;
    m.world.robotStarts = placed.robotStarts;
    m.fromScenario = true;
    m.robotRadius = s.swarm.radius;
    if (!s.mapFile.empty()) {  // a map file (not embedded): keep its grid, if it is one
      const std::string mapPath = (std::filesystem::path(path).parent_path() / s.mapFile).string();
      if (gridFormatOf(mapPath)) m.grid = loadGridFile(mapPath);
    }
  } else if (gridFormatOf(path)) {
    m.grid = loadGridFile(path);
    m.world = gridWorld(*m.grid, path);
  } else {
    m.world = loadMap(path);
  }
  m.loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

int info(const MapArgs& args) {
  const LoadedMap m = loadMapOrScenario(args.file);
  const World& w = m.world;
  std::map<std::string, int> kinds{{"rect", 0}, {"circle", 0}, {"polygon", 0}};
  for (const Shape& s : w.obstacles) {
    kinds[s.index() == 0 ? "rect" : s.index() == 1 ? "circle" : "polygon"]++;
  }
  const GridMap* g = m.grid ? &m.grid->grid : nullptr;
  // A grid's free area is exact: its free cells; otherwise sampled.
  const double freeArea =
      g ? static_cast<double>(g->freeCells()) * g->resolution() * g->resolution() : w.freeArea();
  const std::string format = m.grid ? formatName(m.grid->format) : "native";
  if (args.json) {
    nlohmann::json j;
    j["file"] = args.file;
    j["kind"] = m.fromScenario ? "scenario" : "map";
    j["format"] = format;
    j["name"] = w.name;
    j["bounds"] = w.bounds;
    j["obstacles"] = w.obstacles.size();
    j["obstacle_kinds"] = kinds;
    j["free_area"] = freeArea;
    j["free_fraction"] = freeArea / (w.bounds.width() * w.bounds.height());
    j["targets"] = w.targets.size();
    j["robot_starts"] = w.robotStarts.size();
    if (g) {
      j["width"] = g->width();
      j["height"] = g->height();
      j["resolution"] = g->resolution();
      j["origin"] = g->origin();
      j["cells"] = static_cast<std::int64_t>(g->width()) * g->height();
      j["free_cells"] = g->freeCells();
      j["occupied_cells"] = g->count(CellState::Occupied);
      j["unknown_cells"] = g->count(CellState::Unknown);
      j["unknown_as"] = g->unknownFree() ? "free" : "occupied";
      if (!m.grid->image.empty()) j["image"] = m.grid->image;
    }
    j["load_time_s"] = m.loadSeconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << args.file << " (" << (m.fromScenario ? "scenario" : "map") << ", " << format << ")\n"
              << "  name:        " << w.name << "\n";
    if (g) {
      std::cout << "  grid:        " << g->width() << " x " << g->height() << " cells of " << g->resolution()
                << ", origin [" << g->origin().x() << ", " << g->origin().y() << "]\n"
                << "  cells:       " << g->freeCells() << " free, " << g->count(CellState::Occupied)
                << " occupied, " << g->count(CellState::Unknown) << " unknown ("
                << (g->unknownFree() ? "free" : "blocked") << ")\n";
    }
    std::cout << "  bounds:      [" << w.bounds.min.x() << ", " << w.bounds.min.y() << "] - ["
              << w.bounds.max.x() << ", " << w.bounds.max.y() << "]  (" << w.bounds.width() << " x "
              << w.bounds.height() << ")\n"
              << "  obstacles:   " << w.obstacles.size() << "  (" << kinds["rect"] << " rect, "
              << kinds["circle"] << " circle, " << kinds["polygon"] << " polygon)\n"
              << "  free area:   " << freeArea << "  ("
              << 100.0 * freeArea / (w.bounds.width() * w.bounds.height()) << "% of the bounds)\n"
              << "  targets:     " << w.targets.size() << "\n"
              << "  robot starts: " << w.robotStarts.size() << "\n"
              << "  load time:   " << m.loadSeconds << " s\n";
  }
  return 0;
}

int validateMap(const MapArgs& args) {
  const LoadedMap m = loadMapOrScenario(args.file);
  std::cout << args.file << ": ok (" << (m.fromScenario ? "scenario, " : "");
  if (m.grid) {
    std::cout << formatName(m.grid->format) << ", " << m.grid->grid.width() << " x " << m.grid->grid.height()
              << " cells, " << m.grid->grid.freeCells() << " free, ";
  }
  std::cout << m.world.obstacles.size() << " obstacles, " << m.world.targets.size() << " targets)\n";
  return 0;
}

int convert(const ConvertArgs& args) {
  const SourceLocation cli{"command line", 0};
  static const std::map<std::string, std::string> kByExtension{
      {".yaml", "native"}, {".yml", "native"}, {".map", "movingai"}, {".ppm", "ppm"}};
  static const std::map<std::string, GridFormat> kGridFormats{
      {"movingai", GridFormat::MovingAi}, {"ros", GridFormat::RosMapServer}, {"ppm", GridFormat::OmplPpm}};
  std::string to = args.to;
  if (to.empty()) {
    std::string ext = std::filesystem::path(args.out).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto it = kByExtension.find(ext);
    if (it == kByExtension.end()) {
      throw ConfigError(cli, "OUT",
                        "cannot tell the format from '" + ext +
                            "': end OUT in .yaml (native), .map (MovingAI) or .ppm, or give --to "
                            "(ROS: --to ros OUT.yaml)");
    }
    to = it->second;
  }
  if (to != "native" && !kGridFormats.count(to)) {
    throw ConfigError(cli, "--to", "unknown format '" + to + "' (known: native, movingai, ros, ppm)");
  }
  if (args.resolution < 0.0 || !std::isfinite(args.resolution)) {
    throw ConfigError(cli, "--resolution", "must be a finite number > 0");
  }
  const LoadedMap m = loadMapOrScenario(args.in);
  const bool sameGrid = m.grid && (args.resolution == 0.0 || args.resolution == m.grid->grid.resolution());
  auto grid = [&]() -> GridMap {
    if (sameGrid) return m.grid->grid;
    try {
      return rasterize(m.world, args.resolution > 0.0 ? args.resolution : 1.0,
                       args.raster == "centre" ? RasterRule::Centre : RasterRule::Overlap);
    } catch (const GeometryError& ex) {
      throw ConfigError(cli, "--resolution", ex.what());
    }
  };
  std::ostringstream note;
  if (to == "native") {
    std::string header = "# converted by rbso from " + args.in;
    World world = m.world;
    if (m.grid || args.resolution > 0.0) {  // through the grid: exactly its blocked cells
      const GridMap g = grid();
      world = g.toWorld(m.world.name);
      std::ostringstream h;
      h.precision(17);
      h << " (" << (m.grid ? formatName(m.grid->format) : std::string("native")) << "): " << g.width()
        << " x " << g.height() << " cells of " << g.resolution() << ", origin [" << g.origin().x() << ", "
        << g.origin().y() << "]; back to a grid: rbso map convert THIS OUT.map --resolution "
        << g.resolution();
      header += h.str();
      note << g.width() << " x " << g.height() << " cells, ";
    }
    writeFileAtomically(args.out, header + "\n" + mapToYaml(world));
    note << world.obstacles.size() << " obstacles";
  } else {
    const GridMap g = grid();
    saveGridMap(g, kGridFormats.at(to), args.out);
    note << to << ", " << g.width() << " x " << g.height() << " cells, " << g.freeCells() << " free";
    if (!m.world.targets.empty() || !m.world.robotStarts.empty()) {
      note << "; targets and robot starts are not kept";
    }
  }
  std::cout << "wrote " << args.out << " (" << note.str() << ")\n";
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

namespace {
std::atomic<bool> g_sigint{false};
extern "C" void onSigint(int) { g_sigint.store(true); }
}  // namespace

SigintScope::SigintScope() {
  g_sigint.store(false);
  previous_ = std::signal(SIGINT, onSigint);
}

SigintScope::~SigintScope() { std::signal(SIGINT, previous_); }

const std::atomic<bool>& SigintScope::flag() const { return g_sigint; }

void addMapCommands(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Inspect, validate, convert and draw maps (or a scenario's map)");
  map->require_subcommand(1);
  auto args = std::make_shared<MapArgs>();
  auto addFile = [&](CLI::App* sub) {
    sub->add_option("MAP", args->file, "map file, or a scenario file (its map, targets, starts)")->required();
  };

  CLI::App* infoCmd =
      map->add_subcommand("info", "Bounds, obstacles and free area of a map (and a grid map's cells)");
  addFile(infoCmd);
  infoCmd->add_flag("--json", args->json, "print JSON instead of text");
  infoCmd->callback([args] { select([args] { return info(*args); }); });

  CLI::App* validateCmd = map->add_subcommand("validate", "Check a map file; exit 2 with the first error");
  addFile(validateCmd);
  validateCmd->callback([args] { select([args] { return validateMap(*args); }); });

  auto conv = std::make_shared<ConvertArgs>();
  CLI::App* convertCmd = map->add_subcommand(
      "convert",
      "Write a map in another format: native YAML (rectangles), MovingAI .map, ROS .yaml + .pgm, PPM");
  convertCmd->add_option("IN", conv->in, "map file of any format (or a scenario: its map)")->required();
  convertCmd->add_option("OUT", conv->out, "output file; its extension picks the format unless --to is given")
      ->required();
  convertCmd->add_option("--to", conv->to,
                         "native, movingai, ros (OUT is the .yaml; the .pgm goes beside it) or ppm");
  convertCmd->add_option(
      "--resolution", conv->resolution,
      "cell side, units, for turning a native map into a grid (default: the input grid's, or 1)");
  convertCmd
      ->add_option("--raster", conv->raster,
                   "cells an obstacle blocks in a grid: overlap (every cell it overlaps, nothing is lost) or "
                   "centre (cells whose centre it contains: thin walls may vanish)")
      ->check(CLI::IsMember({"overlap", "centre"}))
      ->capture_default_str();
  convertCmd->callback([conv] { select([conv] { return convert(*conv); }); });

  CLI::App* renderCmd = map->add_subcommand("render", "Draw a map as SVG (y up)");
  addFile(renderCmd);
  renderCmd->add_option("--out", args->out, "output SVG file")->required();
  renderCmd->callback([args] { select([args] { return render(*args); }); });

  auto gen = std::make_shared<GenerateArgs>();
  CLI::App* genCmd = map->add_subcommand("generate", "Write a seeded paper-style map: random rectangles");
  genCmd->add_option("--out", gen->out, "output map file (native YAML)")->required();
  genCmd->add_option("--name", gen->name, "map name")->capture_default_str();
  genCmd->add_option("--seed", gen->seed, "random seed")->capture_default_str();
  genCmd->add_option("--size", gen->size, "bounds width and height, units")
      ->expected(2)
      ->capture_default_str();
  genCmd->add_option("--count", gen->spec.count, "number of rectangles")->capture_default_str();
  genCmd->add_option("--min-size", gen->spec.minSize, "smallest rectangle side, units")
      ->capture_default_str();
  genCmd->add_option("--max-size", gen->spec.maxSize, "largest rectangle side, units")->capture_default_str();
  genCmd->add_option("--min-gap", gen->spec.minGap, "clearance between rectangles and to the edge, units")
      ->capture_default_str();
  genCmd->add_option("--targets", gen->targets, "targets to list in the map, placed in free space")
      ->capture_default_str();
  genCmd->add_option("--clearance", gen->clearance, "free radius around each target, units")
      ->capture_default_str();
  genCmd->callback([gen] { select([gen] { return generate(*gen); }); });
}

}  // namespace rbso::cli

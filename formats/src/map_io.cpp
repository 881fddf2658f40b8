#include "rbso/formats/map_io.hpp"

#include "map_io_detail.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"
#include "rbso/formats/file_io.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "yaml_util.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

namespace rbso {
namespace {

using detail::checkKeys;
using detail::lineOf;
using detail::raise;
using E = MapFormatError;

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string pt(const Vec2& v) { return "[" + num(v.x()) + ", " + num(v.y()) + "]"; }

Rect parseBox(const YAML::Node& node, const std::string& file, const std::string& key) {
  detail::requireMap<E>(node, file, key);
  checkKeys<E>(node, file, key, {"min", "max"});
  if (!node["min"]) raise<E>(file, node, key + ".min", "missing");
  if (!node["max"]) raise<E>(file, node, key + ".max", "missing");
  const Rect box{detail::point<E>(node["min"], file, key + ".min"),
                 detail::point<E>(node["max"], file, key + ".max")};
  try {
    validate(box);
  } catch (const GeometryError& ex) {
    raise<E>(file, node, key, ex.what());
  }
  return box;
}

Shape parseObstacle(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsMap() || node.size() != 1) {
    raise<E>(file, node, key, "expected exactly one of rect: {...}, polygon: [...], circle: {...}");
  }
  const auto kv = *node.begin();
  const std::string kind = kv.first.as<std::string>();
  const std::string sub = key + "." + kind;
  if (kind == "rect") return parseBox(kv.second, file, sub);
  if (kind == "circle") {
    detail::requireMap<E>(kv.second, file, sub);
    checkKeys<E>(kv.second, file, sub, {"center", "radius"});
    if (!kv.second["center"]) raise<E>(file, kv.second, sub + ".center", "missing");
    if (!kv.second["radius"]) raise<E>(file, kv.second, sub + ".radius", "missing");
    const Circle c{detail::point<E>(kv.second["center"], file, sub + ".center"),
                   detail::real<E>(kv.second["radius"], file, sub + ".radius")};
    try {
      validate(c);
    } catch (const GeometryError& ex) {
      raise<E>(file, kv.second["radius"], sub + ".radius", ex.what());
    }
    return c;
  }
  if (kind == "polygon") {
    std::vector<Vec2> vertices = detail::points<E>(kv.second, file, sub);
    try {
      return Polygon(std::move(vertices));
    } catch (const GeometryError& ex) {
      raise<E>(file, kv.second, sub, ex.what());
    }
  }
  raise<E>(file, kv.first, sub, "unknown obstacle kind (known: rect, polygon, circle)");
}

}  // namespace

namespace detail {

void checkPlacement(const World& world, const std::vector<Vec2>& points, const YAML::Node& list,
                    const std::string& file, const std::string& key, bool asMap) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const YAML::Node at = list && list.IsSequence() && i < list.size() ? list[i] : list;
    const std::string k = key + "[" + std::to_string(i) + "]";
    std::string what;
    if (!contains(Shape{world.bounds}, points[i])) {
      what = "point " + pt(points[i]) + " lies outside the map bounds";
    } else {
      for (std::size_t o = 0; o < world.obstacles.size() && what.empty(); ++o) {
        if (contains(world.obstacles[o], points[i])) {
          what = "point " + pt(points[i]) + " lies inside obstacle " + std::to_string(o);
        }
      }
    }
    if (what.empty()) continue;
    if (asMap) throw MapFormatError({file, lineOf(at)}, k, what);
    throw ConfigError({file, lineOf(at)}, k, what);
  }
}

World parseMapNode(const YAML::Node& root, const std::string& file, const std::string& prefix,
                   const std::string& defaultName) {
  auto key = [&](const std::string& k) { return prefix.empty() ? k : prefix + "." + k; };
  detail::requireMap<E>(root, file, prefix.empty() ? "yaml" : prefix);
  checkKeys<E>(root, file, prefix, {"name", "bounds", "obstacles", "targets", "robot_starts"});
  World world;
  world.name = defaultName;
  if (const YAML::Node n = root["name"]) {
    if (!n.IsScalar()) raise<E>(file, n, key("name"), "expected a string");
    world.name = n.Scalar();
  }
  // No default: a map without bounds used to become [0, 0]-[1000, 1000] without a word.
  if (!root["bounds"])
    raise<E>(file, root, key("bounds"), "missing (e.g. bounds: {min: [0, 0], max: [1000, 1000]})");
  world.bounds = parseBox(root["bounds"], file, key("bounds"));
  if (const YAML::Node n = root["obstacles"]) {
    if (!n.IsSequence()) raise<E>(file, n, key("obstacles"), "expected a list of obstacles");
    if (n.size() > kMaxObstacles) {
      raise<E>(file, n, key("obstacles"),
               std::to_string(n.size()) + " obstacles, more than 20,000, the most rbso plans among");
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = key("obstacles") + "[" + std::to_string(i) + "]";
      world.obstacles.push_back(parseObstacle(n[i], file, k));
      const Rect box = boundingBox(world.obstacles.back());
      const Rect& b = world.bounds;
      if (box.max.x() < b.min.x() || box.min.x() > b.max.x() || box.max.y() < b.min.y() ||
          box.min.y() > b.max.y()) {
        raise<E>(file, n[i], k, "lies wholly outside the map bounds");
      }
    }
  }
  if (const YAML::Node n = root["targets"]) {
    world.targets = detail::points<E>(n, file, key("targets"));
    checkPlacement(world, world.targets, n, file, key("targets"), true);
  }
  if (const YAML::Node n = root["robot_starts"]) {
    world.robotStarts = detail::points<E>(n, file, key("robot_starts"));
    checkPlacement(world, world.robotStarts, n, file, key("robot_starts"), true);
  }
  return world;
}

}  // namespace detail

World parseMap(const std::string& yamlText, const std::string& file) {
  const YAML::Node root = detail::parseDocument<E>(yamlText, file);
  return detail::parseMapNode(root, file, "", toValidUtf8(std::filesystem::path(file).stem().string()));
}

World gridWorld(const GridFile& file, const std::string& path) {
  World world = file.grid.toWorld(file.name);
  if (world.obstacles.size() > kMaxObstacles) {
    throw MapFormatError({path, 0}, "obstacles",
                         "the grid's blocked cells merge into " + std::to_string(world.obstacles.size()) +
                             " rectangles, more than 20,000, the most rbso plans among");
  }
  return world;
}

World loadMap(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) readTextFile(path, "map", true);  // says why not
  if (gridFormatOf(path)) {
    const GridFile f = loadGridFile(path);
    return gridWorld(f, path);
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".scen") {
    throw MapFormatError(
        {path, 0}, "format",
        "a MovingAI scenario (.scen) lists queries, it is not a map: load the .map it names");
  }
  if (ext == ".pgm") {
    throw MapFormatError({path, 0}, "format",
                         "a PGM image alone is not a map: load the ROS map_server .yaml that names it");
  }
  if (ext != ".yaml" && ext != ".yml") {
    throw MapFormatError(
        {path, 0}, "format",
        "unsupported map format '" + ext +
            "' (supported: native .yaml, ROS map_server .yaml + .pgm, MovingAI .map, OMPL .ppm)");
  }
  return parseMap(readTextFile(path, "map", true), path);
}

std::string mapToYaml(const World& world) {
  std::ostringstream os;
  YAML::Emitter name;  // quotes a name that YAML would otherwise misread
  name << (world.name.empty() ? std::string("map") : world.name);
  os << "name: " << name.c_str() << "\n";
  os << "bounds: {min: " << pt(world.bounds.min) << ", max: " << pt(world.bounds.max) << "}\n";
  os << "obstacles:" << (world.obstacles.empty() ? " []" : "") << "\n";
  for (const Shape& s : world.obstacles) {
    std::visit(
        [&](const auto& o) {
          using T = std::decay_t<decltype(o)>;
          if constexpr (std::is_same_v<T, Rect>) {
            os << "  - rect: {min: " << pt(o.min) << ", max: " << pt(o.max) << "}\n";
          } else if constexpr (std::is_same_v<T, Circle>) {
            os << "  - circle: {center: " << pt(o.center) << ", radius: " << num(o.radius) << "}\n";
          } else {
            os << "  - polygon: [";
            for (std::size_t i = 0; i < o.vertices().size(); ++i)
              os << (i ? ", " : "") << pt(o.vertices()[i]);
            os << "]\n";
          }
        },
        s);
  }
  auto list = [&](const char* name, const std::vector<Vec2>& v) {
    if (v.empty()) return;
    os << name << ": [";
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << pt(v[i]);
    os << "]\n";
  };
  list("targets", world.targets);
  list("robot_starts", world.robotStarts);
  return os.str();
}

void saveMap(const World& world, const std::string& path) { writeFileAtomically(path, mapToYaml(world)); }

}  // namespace rbso

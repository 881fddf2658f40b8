#pragma once
/// @file
/// Reading and writing maps. The native format is YAML (README "Map and scenario files"):
///   name: paper-1000
///   bounds: {min: [0, 0], max: [1000, 1000]}
///   obstacles:
///     - rect: {min: [120, 340], max: [210, 410]}
///     - polygon: [[500, 500], [560, 520], [540, 600]]
///     - circle: {center: [800, 200], radius: 40}
///   targets: [[x, y], ...]        # optional
///   robot_starts: [[x, y], ...]   # optional
/// Every key but `obstacles` entries' shape has a default (name: file stem, bounds: 1000 x 1000,
/// no obstacles, no targets). Errors name file, line and key.

#include "rbso/core/world.hpp"

#include <cstddef>

#include <string>

namespace rbso {

/// The most obstacles a map may have (after a grid's blocked cells are merged into rectangles).
/// Planning structures grow faster than linearly: on this machine a first Bug query took 4.5 s
/// among 5,000 rectangles and 66 s among 20,000. The largest shipped real map has 5,715.
inline constexpr std::size_t kMaxObstacles = 20000;

struct GridFile;
/// The world of a loaded grid file: its merged rectangles. @throws MapFormatError at `path` when
/// they are more than kMaxObstacles.
World gridWorld(const GridFile& file, const std::string& path);

/// Reads a map file of any supported format: native YAML; a ROS map_server YAML (a top-level
/// `image` key) with its PGM; a MovingAI `.map`; an OMPL `.ppm` maze (grid_formats.hpp). A grid map
/// becomes its exact World (GridMap::toWorld): bounds = the grid's extent, obstacles = merged
/// rectangles covering exactly the blocked cells.
/// @throws MapFormatError "<file>:<line>: <key>: <what>" for anything unreadable or invalid:
/// missing file, directory, empty or binary file, bad YAML, unknown key, wrong type, non-finite
/// number, empty or inverted box, degenerate or self-intersecting polygon, target or robot start
/// inside an obstacle or outside the bounds.
World loadMap(const std::string& path);

/// Parses native map YAML text; `file` names it in messages.
World parseMap(const std::string& yamlText, const std::string& file);

/// The world as native map YAML; parseMap(mapToYaml(w)) == w (numbers keep full precision).
std::string mapToYaml(const World& world);

/// Writes mapToYaml(world) to `path` atomically (temporary file + rename).
void saveMap(const World& world, const std::string& path);

}  // namespace rbso

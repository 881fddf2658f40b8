#pragma once
// The map every planning benchmark runs on: maps/paper-map.yaml (1000 x 1000, 20 rectangles), else a
// map of the same kind generated with a fixed seed (when the benchmarks run outside the tree).

#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"

#include <filesystem>
#include <string>

namespace rbso::bench {

inline const World& paperWorld() {
  static const World world = [] {
    const std::string path = std::string(RBSO_SOURCE_DIR) + "/maps/paper-map.yaml";
    if (std::filesystem::exists(path)) return loadMap(path);
    Rng rng(2021);
    return generateRectMap(RectMapSpec{}, rng);
  }();
  return world;
}

}  // namespace rbso::bench

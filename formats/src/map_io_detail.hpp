#pragma once
// Shared between the map and scenario readers (private).

#include "rbso/core/world.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace rbso::detail {

/// The native map under `root`; keys in messages are prefixed with `prefix` ("" or "map").
World parseMapNode(const YAML::Node& root, const std::string& file, const std::string& prefix,
                   const std::string& defaultName);

/// Refuses points outside the bounds or inside an obstacle, naming `key[i]` at the point's line.
void checkPlacement(const World& world, const std::vector<Vec2>& points, const YAML::Node& list,
                    const std::string& file, const std::string& key, bool asMap);

}  // namespace rbso::detail

#include "rbso/engine/placement.hpp"

#include "rbso/core/error.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/rng.hpp"

#include <cmath>
#include <sstream>

namespace rbso {
namespace {

// Stream identifiers: each random part of placement draws from its own generator.
constexpr std::uint64_t kTargetStream = 0x7461726765747301ULL;
constexpr std::uint64_t kRobotStream = 0x726f626f74730002ULL;

constexpr std::uint64_t kProbeStream = 0x70726f6265000003ULL;

// Called when placement failed: if not even one robot disc fits anywhere, say that (a radius meant
// for metres on a map in cells is the usual cause) instead of counting what did fit.
void requireRoomForOneRobot(const Scenario& s) {
  Rng probe(mixSeed(s.seed, kProbeStream));
  try {
    sampleFreePoints(s.world, 1, s.swarm.radius, 0.0, probe);
  } catch (const GeometryError&) {
    std::ostringstream r;
    r << s.swarm.radius;
    throw ConfigError(
        s.where("swarm.radius"), "swarm.radius",
        "a robot disc of radius " + r.str() + " fits nowhere in the free space of map '" + s.world.name +
            "' (radius and speed are in map units: cells for MovingAI and PPM maps, metres for ROS "
            "maps; set a smaller swarm.radius)");
  }
}

std::vector<Vec2> aroundPoint(const World& world, const SwarmConfig& swarm, Rng& rng) {
  std::vector<Vec2> starts;
  const double minSep2 = 4.0 * swarm.radius * swarm.radius;
  const long long maxDraws = 1000LL * swarm.robots + 10000;
  for (long long draw = 0; draw < maxDraws && static_cast<int>(starts.size()) < swarm.robots; ++draw) {
    // Uniform in the disc of radius `spread` around the deployment point.
    const double rho = swarm.start.spread * std::sqrt(rng.uniform());
    const double phi = rng.uniform(0.0, 2.0 * M_PI);
    const Vec2 p = swarm.start.around + rho * Vec2(std::cos(phi), std::sin(phi));
    if (!world.discFree(p, swarm.radius)) continue;
    bool apart = true;
    for (const Vec2& q : starts) apart = apart && (p - q).squaredNorm() >= minSep2;
    if (apart) starts.push_back(p);
  }
  return starts;
}

}  // namespace

Placement placeEntities(const Scenario& s) {
  Placement placement;

  if (!s.targets.listed.empty()) {
    placement.targets = s.targets.listed;
  } else {
    Rng rng(mixSeed(s.seed, kTargetStream));
    try {
      placement.targets =
          sampleFreePoints(s.world, s.targets.random, s.swarm.radius, 2.0 * s.signal.captureDistance, rng);
    } catch (const GeometryError& ex) {
      requireRoomForOneRobot(s);
      throw ConfigError(s.where("targets.random"), "targets.random",
                        std::string("targets do not fit: ") + ex.what());
    }
  }

  const SwarmConfig& swarm = s.swarm;
  if (!swarm.start.positions.empty()) {
    placement.robotStarts = swarm.start.positions;
    for (std::size_t i = 0; i < placement.robotStarts.size(); ++i) {
      if (!s.world.discFree(placement.robotStarts[i], swarm.radius)) {
        throw ConfigError(s.where("swarm.start.positions"),
                          "swarm.start.positions[" + std::to_string(i) + "]",
                          "robot disc of radius " + std::to_string(swarm.radius) +
                              " overlaps an obstacle or the bounds there");
      }
      for (std::size_t j = 0; j < i; ++j) {
        if ((placement.robotStarts[i] - placement.robotStarts[j]).norm() < 2.0 * swarm.radius) {
          throw ConfigError(s.where("swarm.start.positions"),
                            "swarm.start.positions[" + std::to_string(i) + "]",
                            "overlaps robot " + std::to_string(j));
        }
      }
    }
    return placement;
  }

  // A quick capacity check first, so that an impossible swarm gets a clear message at once. The
  // free area is sampled (200 x 200 points, each against every obstacle: 0.6 s on the 1,000-robot
  // map) only when the swarm needs more than half of what the obstacles' total area surely leaves.
  const double needed = swarm.robots * M_PI * swarm.radius * swarm.radius;
  double surelyFree = s.world.bounds.width() * s.world.bounds.height();
  for (const Shape& obstacle : s.world.obstacles) surelyFree -= area(obstacle);
  const double region = swarm.start.aroundSet        ? M_PI * std::pow(swarm.start.spread + swarm.radius, 2)
                        : needed <= 0.5 * surelyFree ? surelyFree
                                                     : s.world.freeArea(200);
  if (needed > 0.9 * region) {
    requireRoomForOneRobot(s);
    throw ConfigError(s.where("swarm.robots"), "swarm.robots",
                      std::to_string(swarm.robots) + " robots of radius " + std::to_string(swarm.radius) +
                          " cannot fit in the free space they may start in");
  }
  Rng rng(mixSeed(s.seed, kRobotStream));
  if (swarm.start.aroundSet) {
    placement.robotStarts = aroundPoint(s.world, swarm, rng);
  } else {
    placement.robotStarts =
        sampleFreePointsUpTo(s.world, swarm.robots, swarm.radius, 2.0 * swarm.radius, rng);
  }
  if (static_cast<int>(placement.robotStarts.size()) < swarm.robots) {
    if (placement.robotStarts.empty()) requireRoomForOneRobot(s);
    throw ConfigError(s.where("swarm.robots"), "swarm.robots",
                      "only " + std::to_string(placement.robotStarts.size()) + " of " +
                          std::to_string(swarm.robots) + " robots fit without overlapping" +
                          (swarm.start.aroundSet ? " within swarm.start.spread of swarm.start.around" : ""));
  }
  return placement;
}

}  // namespace rbso

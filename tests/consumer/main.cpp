// Uses the installed library through its umbrella header only: loads a map, queries the FCL
// collision world, and runs a small mission built from the registries.
#include <rbso/rbso.hpp>

#include <cmath>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: rbso_consumer MAP.yaml SCENARIO.yaml\n";
    return 2;
  }
  try {
    const rbso::World world = rbso::loadMap(argv[1]);
    const rbso::CollisionWorld collision(world);
    int blocked = 0;
    for (const rbso::Shape& s : world.obstacles) {
      const rbso::Rect box = rbso::boundingBox(s);
      const rbso::Vec2 centre = 0.5 * (box.min + box.max);
      blocked += rbso::contains(s, centre) && !collision.discFree(centre, 1.0);
    }
    // The README's allocation lines: lazy and full give the same optimal total.
    rbso::BugPlanner bug({&collision, {}, 1});
    rbso::PathLengthCostModel lengths({&bug, &collision, {}});
    std::vector<rbso::Vec2> robots, goals;
    for (int i = 0; i < 6; ++i) {
      robots.emplace_back(rbso::Vec2(20.0 + 150.0 * i, 20.0));
      goals.emplace_back(rbso::Vec2(980.0 - 150.0 * i, 980.0));
    }
    rbso::LazyAllocator allocator(lengths);
    const rbso::Allocation a = allocator.allocate(robots, goals, 5.0);
    rbso::HungarianAssigner hungarian;
    const rbso::Allocation f = rbso::FullAllocator(lengths, hungarian).allocate(robots, goals, 5.0);
    const double lazyTotal = rbso::assignmentCost(f.costs, a.assignment);
    const double fullTotal = rbso::assignmentCost(f.costs, f.assignment);
    if (std::abs(lazyTotal - fullTotal) > 1e-9 * fullTotal || a.queries > f.queries) {
      std::cerr << "lazy allocation: total " << lazyTotal << " vs " << fullTotal << ", " << a.queries
                << " vs " << f.queries << " queries\n";
      return 1;
    }
    rbso::MissionSetup mission(rbso::loadScenario(argv[2], {{"mission.max_steps", "2000", {"consumer", 0}}}));
    const rbso::RunRecord run = mission.run();
    std::cout << world.name << ": " << world.obstacles.size() << " obstacles, " << blocked
              << " blocked at their centre; mission: " << run.targetsFound() << " targets in " << run.steps
              << " steps\n";
    return blocked > 0 && run.steps > 0 ? 0 : 1;
  } catch (const rbso::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

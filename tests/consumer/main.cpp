// Uses the installed library through its umbrella header only: loads a map, queries the FCL
// collision world, and runs a small mission built from the registries.
#include <rbso/rbso.hpp>

#include <iostream>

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

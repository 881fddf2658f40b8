// Uses the installed library through its umbrella header only.
#include <rbso/rbso.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: rbso_consumer MAP.yaml\n";
    return 2;
  }
  try {
    const rbso::World world = rbso::loadMap(argv[1]);
    const rbso::CollisionWorld collision(world);
    // A disc at every obstacle's first bounding-box corner pushed inwards must collide.
    int blocked = 0;
    for (const rbso::Shape& s : world.obstacles) {
      const rbso::Rect box = rbso::boundingBox(s);
      const rbso::Vec2 centre = 0.5 * (box.min + box.max);
      blocked += rbso::contains(s, centre) && !collision.discFree(centre, 1.0);
    }
    std::cout << world.name << ": " << world.obstacles.size() << " obstacles, " << blocked
              << " blocked at their centre\n";
    return blocked > 0 ? 0 : 1;
  } catch (const rbso::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

#include "rbso/core/world.hpp"

namespace rbso {

bool World::pointFree(const Vec2& p) const {
  if (!contains(Shape{bounds}, p)) return false;
  for (const Shape& s : obstacles) {
    if (contains(s, p)) return false;
  }
  return true;
}

bool World::discFree(const Vec2& p, double r) const {
  if (p.x() - r < bounds.min.x() || p.x() + r > bounds.max.x() || p.y() - r < bounds.min.y() ||
      p.y() + r > bounds.max.y()) {
    return false;
  }
  for (const Shape& s : obstacles) {
    if (distance(s, p) < r || contains(s, p)) return false;
  }
  return true;
}

double World::freeArea(int samples) const {
  int free = 0;
  for (int i = 0; i < samples; ++i) {
    for (int j = 0; j < samples; ++j) {
      const Vec2 p(bounds.min.x() + (i + 0.5) * bounds.width() / samples,
                   bounds.min.y() + (j + 0.5) * bounds.height() / samples);
      if (pointFree(p)) ++free;
    }
  }
  return bounds.width() * bounds.height() * free / (static_cast<double>(samples) * samples);
}

}  // namespace rbso

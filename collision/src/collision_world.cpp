#include "rbso/collision/collision_world.hpp"

#include "rbso/core/error.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

namespace rbso {
namespace {

// Shapes that FCL 0.7 meets a sphere with in closed form (sphere_box, sphere_sphere and, for the
// triangles of a mesh, sphere_triangle), so disc queries and distances are exact:
//   Rect    -> fcl::Box, extruded over z in [-1, 1];
//   Circle  -> fcl::Sphere rather than a cylinder: a sphere meets both the query sphere and the
//              query capsule in closed form, a cylinder only the sphere;
//   Polygon -> a flat BVHModel of its ear-clipped triangles at z = 0. fcl::TriangleP is no
//              option: FCL 0.7 has no shape-shape function for it and silently reports "no
//              collision". The sheet is not a closed mesh, so fcl#418 (a shape wholly inside a
//              closed mesh touches no triangle) cannot happen: a sphere centred at z = 0 over the
//              polygon always meets the triangle beneath its centre.
// A capsule (swept disc) against a sphere is closed form too; against a box or a triangle it goes
// through libccd's MPR, which decides right up to its tolerance (set below far under the slack).
constexpr double kPrismHeight = 2.0;

// FCL counts touching as collision; rbso counts it as free. Query shapes are therefore shrunk by
// a slack, relative to the map's largest coordinate (1e-10 on a 1000-unit map): far below any map
// feature, far above the rounding of such coordinates.
constexpr double kRelativeSlack = 1e-13;
// libccd's MPR stops refining when the portal is this close (relative, as above) to the boundary,
// and answers "no collision" then; it has no iteration cap, so this must stay above the rounding
// of the coordinates (~1e-16 relative).
constexpr double kRelativeMprTolerance = 1e-15;

using fcl::CollisionObjectd;

// Applies `f(obstacleObject)` to each tree object whose AABB overlaps the query's, until f
// returns true. FCL wants a plain function pointer and a void*; this keeps the cast in one place.
template <class F>
void forEachCandidate(const fcl::DynamicAABBTreeCollisionManagerd& tree, CollisionObjectd& query, F&& f) {
  using Fn = std::remove_reference_t<F>;
  struct Data {
    Fn* f;
    const CollisionObjectd* query;
  } data{&f, &query};
  tree.collide(&query, &data, [](CollisionObjectd* a, CollisionObjectd* b, void* d) {
    const auto& self = *static_cast<Data*>(d);
    return (*self.f)(a == self.query ? b : a);
  });
}

// As forEachCandidate() for distance traversal: f(object) returns the distance to it, which
// lets the tree prune everything farther than the best so far.
template <class F>
void forEachNear(const fcl::DynamicAABBTreeCollisionManagerd& tree, CollisionObjectd& query, F&& f) {
  using Fn = std::remove_reference_t<F>;
  struct Data {
    Fn* f;
    const CollisionObjectd* query;
  } data{&f, &query};
  tree.distance(&query, &data, [](CollisionObjectd* a, CollisionObjectd* b, void* d, double& best) {
    const auto& self = *static_cast<Data*>(d);
    best = std::min(best, (*self.f)(a == self.query ? b : a));
    return false;
  });
}

int indexOf(const CollisionObjectd* object) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(object->getUserData()));
}

void tagWithIndex(CollisionObjectd& object, int index) {
  object.setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(index)));
}

// A per-call query object. CollisionObject bounds a rotated shape by a cube around its bounding
// sphere, which for a long capsule covers much of the map; the tight box is set here instead.
// The geometry lives on the caller's stack (aliasing shared_ptr: no allocation per query).
class QueryObject : public CollisionObjectd {
 public:
  QueryObject(fcl::CollisionGeometryd& geometry, const fcl::Transform3d& tf, const fcl::AABBd& box)
      : CollisionObjectd(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &geometry), tf) {
    aabb = box;
  }
};

fcl::Transform3d translation(const Vec2& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
  return tf;
}

fcl::AABBd planarBox(const Vec2& lo, const Vec2& hi, double r) {
  return fcl::AABBd(fcl::Vector3d(lo.x() - r, lo.y() - r, -r), fcl::Vector3d(hi.x() + r, hi.y() + r, r));
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void checkRadius(double r, const char* query) {
  if (!std::isfinite(r) || r < 0.0) {
    throw GeometryError(std::string(query) + ": radius must be finite and >= 0, got " + std::to_string(r));
  }
}

void checkPoint(const Vec2& p, const char* query) {
  if (!finite(p)) throw GeometryError(std::string(query) + ": point is not finite");
}

std::unique_ptr<CollisionObjectd> makeObstacle(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> std::unique_ptr<CollisionObjectd> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          validate(s);
          auto box = std::make_shared<fcl::Boxd>(s.width(), s.height(), kPrismHeight);
          return std::make_unique<CollisionObjectd>(box, translation(0.5 * (s.min + s.max)));
        } else if constexpr (std::is_same_v<T, Circle>) {
          validate(s);
          auto sphere = std::make_shared<fcl::Sphered>(s.radius);
          return std::make_unique<CollisionObjectd>(sphere, translation(s.center));
        } else {
          auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
          mesh->beginModel();
          for (const auto& t : triangulate(s)) {
            mesh->addTriangle(fcl::Vector3d(t[0].x(), t[0].y(), 0.0), fcl::Vector3d(t[1].x(), t[1].y(), 0.0),
                              fcl::Vector3d(t[2].x(), t[2].y(), 0.0));
          }
          mesh->endModel();
          return std::make_unique<CollisionObjectd>(mesh, fcl::Transform3d::Identity());
        }
      },
      shape);
}

}  // namespace

struct CollisionWorld::Impl {
  World world;
  double slack = 0.0;  // see kRelativeSlack
  fcl::CollisionRequestd collisionRequest;
  fcl::DistanceRequestd distanceRequest;

  std::vector<std::unique_ptr<CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd obstacleTree;

  std::vector<Vec2> robotCenters;
  double robotRadius = 0.0;
  std::shared_ptr<fcl::Sphered> robotShape;
  std::vector<std::unique_ptr<CollisionObjectd>> robots;
  fcl::DynamicAABBTreeCollisionManagerd robotTree;

  // The radius FCL is given for a query of radius r: shrunk so touching reads as free, and never
  // below the slack, so a point on a seam between two triangles cannot slip through.
  double queryRadius(double r) const { return std::max(r - slack, slack); }

  bool withinBounds(const Vec2& p, double r) const {
    const Rect& b = world.bounds;
    return !(p.x() - r < b.min.x() || p.x() + r > b.max.x() || p.y() - r < b.min.y() ||
             p.y() + r > b.max.y());
  }

  bool hitsObstacle(QueryObject& query) const {
    bool hit = false;
    forEachCandidate(obstacleTree, query, [&](const CollisionObjectd* o) {
      fcl::CollisionResultd result;
      fcl::collide(&query, o, collisionRequest, result);
      hit = result.isCollision();
      return hit;
    });
    return hit;
  }

  bool sphereHits(const Vec2& c, double radius) const {
    fcl::Sphered sphere(radius);
    QueryObject query(sphere, translation(c), planarBox(c, c, radius));
    return hitsObstacle(query);
  }
};

CollisionWorld::CollisionWorld(const World& world) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.world = world;
  validate(m.world.bounds);
  double scale = 1.0;
  auto widen = [&](const Rect& r) {
    scale = std::max({scale, r.min.cwiseAbs().maxCoeff(), r.max.cwiseAbs().maxCoeff()});
  };
  widen(m.world.bounds);
  for (const Shape& s : m.world.obstacles) widen(boundingBox(s));
  m.slack = kRelativeSlack * scale;

  m.collisionRequest.num_max_contacts = 1;
  m.collisionRequest.enable_contact = false;
  m.collisionRequest.gjk_tolerance = kRelativeMprTolerance * scale;
  // Unused by the closed-form sphere distances this world needs; tight in case that changes.
  m.distanceRequest.distance_tolerance = kRelativeMprTolerance * scale;

  std::vector<CollisionObjectd*> raw;
  for (std::size_t i = 0; i < m.world.obstacles.size(); ++i) {
    m.obstacles.push_back(makeObstacle(m.world.obstacles[i]));
    tagWithIndex(*m.obstacles.back(), static_cast<int>(i));
    raw.push_back(m.obstacles.back().get());
  }
  m.obstacleTree.registerObjects(raw);
  m.obstacleTree.setup();
}

CollisionWorld::~CollisionWorld() = default;

const World& CollisionWorld::world() const { return impl_->world; }

bool CollisionWorld::discFree(const Vec2& center, double r) const {
  checkPoint(center, "discFree");
  checkRadius(r, "discFree");
  const Impl& m = *impl_;
  if (!m.withinBounds(center, r)) return false;
  return !m.sphereHits(center, m.queryRadius(r));
}

bool CollisionWorld::sweptDiscFree(const Vec2& a, const Vec2& b, double r) const {
  checkPoint(a, "sweptDiscFree");
  checkPoint(b, "sweptDiscFree");
  checkRadius(r, "sweptDiscFree");
  const Impl& m = *impl_;
  // The bounds are convex, so the capsule is inside iff both end discs are.
  if (!m.withinBounds(a, r) || !m.withinBounds(b, r)) return false;
  const Vec2 d = b - a;
  const double length = d.norm();
  const double radius = m.queryRadius(r);
  if (length == 0.0) return !m.sphereHits(a, radius);

  // fcl::Capsule's axis is its local z: turn it into the segment direction.
  fcl::Capsuled capsule(radius, length);
  fcl::Transform3d tf = translation(0.5 * (a + b));
  tf.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(),
                                                 fcl::Vector3d(d.x() / length, d.y() / length, 0.0))
                    .toRotationMatrix();
  QueryObject query(capsule, tf, planarBox(a.cwiseMin(b), a.cwiseMax(b), radius));
  return !m.hitsObstacle(query);
}

double CollisionWorld::obstacleDistance(const Vec2& p) const {
  checkPoint(p, "obstacleDistance");
  const Impl& m = *impl_;
  if (m.obstacles.empty()) return std::numeric_limits<double>::infinity();
  // FCL's sphere distances are undefined (-1 or a depth) for overlapping shapes: test first, as
  // discFree(p, 0) does, so that the two agree.
  if (m.sphereHits(p, m.queryRadius(0.0))) return 0.0;
  fcl::Sphered point(0.0);
  QueryObject query(point, translation(p), planarBox(p, p, 0.0));
  double best = std::numeric_limits<double>::infinity();
  forEachNear(m.obstacleTree, query, [&](const CollisionObjectd* o) {
    fcl::DistanceResultd result;
    fcl::distance(&query, o, m.distanceRequest, result);
    best = std::min(best, std::max(result.min_distance, 0.0));
    return best;
  });
  return best;
}

std::optional<RayHit> CollisionWorld::rayCast(const Vec2& origin, const Vec2& direction, double range) const {
  checkPoint(origin, "rayCast");
  if (!finite(direction) || direction.norm() == 0.0) {
    throw GeometryError("rayCast: direction must be finite and non-zero");
  }
  if (std::isnan(range) || range < 0.0) throw GeometryError("rayCast: range must be >= 0");
  const Impl& m = *impl_;
  const Rect& b = m.world.bounds;
  if (!contains(Shape{b}, origin)) return RayHit{0.0, origin, -1};
  const Vec2 u = direction.normalized();

  // Distance to the bounds' edge along u (the origin is inside the closed bounds).
  double toEdge = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    if (u[i] > 0.0) toEdge = std::min(toEdge, (b.max[i] - origin[i]) / u[i]);
    if (u[i] < 0.0) toEdge = std::min(toEdge, (b.min[i] - origin[i]) / u[i]);
  }
  const double reach = std::min(range, toEdge);

  // FCL 0.7 has no ray queries: its tree only yields the obstacles whose boxes meet the box of the
  // ray's segment, and core's exact rayHit() measures the hit on each of them.
  const Vec2 end = origin + reach * u;
  fcl::Sphered probe(0.0);  // never tested, only its box is used
  QueryObject query(probe, translation(origin), planarBox(origin.cwiseMin(end), origin.cwiseMax(end), 0.0));
  std::optional<RayHit> best;
  forEachCandidate(m.obstacleTree, query, [&](const CollisionObjectd* o) {
    const int i = indexOf(o);
    const double limit = best ? best->distance : reach;
    const std::optional<double> t = rayHit(m.world.obstacles[static_cast<std::size_t>(i)], origin, u, limit);
    if (t && (!best || *t < best->distance || (*t == best->distance && i < best->obstacle))) {
      best = RayHit{*t, origin + *t * u, i};
    }
    return false;
  });
  if (best) return best;
  if (toEdge <= range) return RayHit{toEdge, origin + toEdge * u, -1};
  return std::nullopt;
}

void CollisionWorld::setRobots(const std::vector<Vec2>& centers, double r) {
  if (!std::isfinite(r) || !(r > 0.0)) {
    throw GeometryError("setRobots: radius must be finite and > 0, got " + std::to_string(r));
  }
  for (const Vec2& c : centers) checkPoint(c, "setRobots");
  Impl& m = *impl_;
  m.robotTree.clear();
  m.robots.clear();
  m.robotCenters = centers;
  m.robotRadius = r;
  m.robotShape = std::make_shared<fcl::Sphered>(r);
  std::vector<CollisionObjectd*> raw;
  for (std::size_t i = 0; i < centers.size(); ++i) {
    m.robots.push_back(std::make_unique<CollisionObjectd>(m.robotShape, translation(centers[i])));
    tagWithIndex(*m.robots.back(), static_cast<int>(i));
    raw.push_back(m.robots.back().get());
  }
  m.robotTree.registerObjects(raw);
  m.robotTree.setup();
}

std::vector<int> CollisionWorld::robotsOverlapping(const Vec2& center, double r, int ignore) const {
  checkPoint(center, "robotsOverlapping");
  checkRadius(r, "robotsOverlapping");
  const Impl& m = *impl_;
  std::vector<int> found;
  if (m.robots.empty()) return found;
  // The tree yields every robot whose box meets the disc's box; the strict test is applied here
  // on the centres, exactly (discs overlap iff their centres are closer than the radii's sum).
  fcl::Sphered disc(r);
  QueryObject query(disc, translation(center), planarBox(center, center, r));
  forEachCandidate(m.robotTree, query, [&](const CollisionObjectd* o) {
    const int i = indexOf(o);
    if (i != ignore && (m.robotCenters[static_cast<std::size_t>(i)] - center).norm() < r + m.robotRadius) {
      found.push_back(i);
    }
    return false;
  });
  std::sort(found.begin(), found.end());
  return found;
}

std::size_t CollisionWorld::objectCount() const { return impl_->obstacles.size(); }

}  // namespace rbso

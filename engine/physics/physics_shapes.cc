// Bullet shapes from the engine's shape descriptions. Margins: Bullet keeps boxes, cylinders and
// hulls 4 cm inside a margin by default, more than a small body's half size, so each margin is
// set to at most a quarter of the smallest half extent (a box's outer size stays as given).
#include <algorithm>

#include "physics/world_impl.h"

namespace shaker::physics {

namespace {

constexpr double kMaxMargin = 0.01;  // m
constexpr double kHullMargin = 0.002;

double margin_for(double smallest_half) { return std::min(kMaxMargin, 0.25 * smallest_half); }

std::unique_ptr<btCollisionShape> box(const Vec3& full) {
  const Vec3 half = 0.5 * full;
  auto s = std::make_unique<btBoxShape>(to_bt(half));
  s->setMargin(margin_for(std::min({half.x, half.y, half.z})));
  return s;
}

// A capsule along `axis` (0 x, 1 y, 2 z) of the given radius and full length (caps included).
std::unique_ptr<btCollisionShape> capsule(int axis, double radius, double length) {
  const double between = std::max(0.0, length - 2.0 * radius);
  if (between <= 0.0) return std::make_unique<btSphereShape>(radius);
  if (axis == 0) return std::make_unique<btCapsuleShapeX>(radius, between);
  if (axis == 2) return std::make_unique<btCapsuleShapeZ>(radius, between);
  return std::make_unique<btCapsuleShape>(radius, between);
}

std::unique_ptr<btCollisionShape> hull(const std::vector<Vec3>& points) {
  auto s = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) s->addPoint(to_bt(p), false);
  s->recalcLocalAabb();
  s->setMargin(kHullMargin);
  return s;
}

}  // namespace

std::unique_ptr<btCollisionShape> body_shape(const ShapeDesc& s) {
  switch (s.kind) {
    case BodyShape::kSphere:
      return std::make_unique<btSphereShape>(0.5 * s.size.x);
    case BodyShape::kBox:
      return box(s.size);
    case BodyShape::kCapsule:
      return capsule(1, 0.5 * s.size.x, s.size.y);
    case BodyShape::kCylinder: {
      const Vec3 half(0.5 * s.size.x, 0.5 * s.size.y, 0.5 * s.size.x);
      auto c = std::make_unique<btCylinderShape>(to_bt(half));
      c->setMargin(margin_for(std::min(half.x, half.y)));
      return c;
    }
    case BodyShape::kConvexHull:
      return hull(s.points);
  }
  return box(s.size);
}

// A bodypart's solid: boxes stay boxes, capsules capsules, an ellipsoid becomes the capsule
// along its longest axis whose radius is the larger of its other two half extents.
std::unique_ptr<btCollisionShape> proxy_shape(const Shape& s) {
  if (s.kind == ShapeKind::kBox) return box(s.extent);
  if (s.kind == ShapeKind::kCapsule) return capsule(1, 0.5 * s.extent.x, s.extent.y);
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (s.extent[i] > s.extent[axis]) axis = i;
  double radius = 0.0;
  for (int i = 0; i < 3; ++i)
    if (i != axis) radius = std::max(radius, 0.5 * s.extent[i]);
  return capsule(axis, radius, s.extent[axis]);
}

double smallest_extent(const ShapeDesc& s) {
  if (s.kind == BodyShape::kConvexHull) {
    Vec3 lo(1e300), hi(-1e300);
    for (const Vec3& p : s.points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const Vec3 d = hi - lo;
    return std::min({d.x, d.y, d.z});
  }
  if (s.kind == BodyShape::kBox) return std::min({s.size.x, s.size.y, s.size.z});
  if (s.kind == BodyShape::kSphere) return s.size.x;
  return std::min(s.size.x, s.size.y);
}

}  // namespace shaker::physics

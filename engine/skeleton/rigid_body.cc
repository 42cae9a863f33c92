#include "skeleton/rigid_body.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

CharacterModel make_rigid_body(const std::string& name, const Shape& shape, double mass) {
  if (!(shape.extent.x > 0 && shape.extent.y > 0 && shape.extent.z > 0) ||
      !is_finite(shape.extent)) {
    throw Error("rigid body '" + name + "': extents must be positive");
  }
  Bodypart b;
  b.name = "Body";
  b.parent = -1;
  b.group = 0;
  b.joint.type = JointType::kRigidBody;
  b.mass = mass;
  b.shape = shape;
  b.shape.centre = Vec3(0.0);
  b.mirror = 0;
  return CharacterModel("rigid-body:" + name, {b}, {"Body"}, {{"Body.centre", 0, Vec3(0.0)}});
}

CharacterModel make_ball(const std::string& name, double radius, double mass) {
  return make_rigid_body(name, {ShapeKind::kEllipsoid, Vec3(2.0 * radius), Vec3(0.0)}, mass);
}

CharacterModel make_box(const std::string& name, const Vec3& extent, double mass) {
  return make_rigid_body(name, {ShapeKind::kBox, extent, Vec3(0.0)}, mass);
}

CharacterModel make_capsule(const std::string& name, double radius, double length, double mass) {
  return make_rigid_body(
      name, {ShapeKind::kCapsule, Vec3(2 * radius, length + 2 * radius, 2 * radius), Vec3(0.0)},
      mass);
}

}  // namespace shaker

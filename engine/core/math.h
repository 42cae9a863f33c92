// Vocabulary types of the engine: double-precision GLM vectors and quaternions (architecture.md:
// double everywhere, float only on the way to the GPU), plus the rotation helpers every module
// uses. Quaternions are glm::dquat (w, x, y, z); rotation vectors are angle * unit axis.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace shaker {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;
using Mat3 = glm::dmat3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline Quat identity_quat() { return Quat(1.0, 0.0, 0.0, 0.0); }

// A rigid transform: x_world = rotation * x_local + translation.
struct Transform {
  Vec3 translation{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  Transform operator*(const Transform& child) const {
    return {rotation * child.translation + translation, rotation * child.rotation};
  }
};

// Rotation by |v| radians about v / |v| (the exponential map of thesis 4.2.1).
Quat quat_exp(const Vec3& rotation_vector);
// Inverse of quat_exp on the hemisphere w >= 0: a rotation vector of length <= pi.
Vec3 quat_log(const Quat& q);
Quat axis_angle(const Vec3& unit_axis, double angle);
// q or -q, whichever has w >= 0 (same rotation).
Quat canonical(const Quat& q);
// Shortest-path spherical interpolation; exact at u = 0 and u = 1.
Quat slerp(const Quat& a, const Quat& b, double u);
// The rotation angle of q in [0, pi].
double rotation_angle(const Quat& q);
// Angle between two rotations in [0, pi].
double angle_between(const Quat& a, const Quat& b);
bool is_finite(const Vec3& v);
bool is_finite(const Quat& q);

}  // namespace shaker

// Joint types of thesis 4.1.1.1 with the angle conventions of humanoid.md. Every joint converts
// between a unit quaternion (its rotation relative to the parent frame) and its native DOFs, and
// reports and clamps to its limits. Angles are radians here; files use degrees.
#pragma once

#include <array>
#include <span>
#include <string>

#include "core/math.h"

namespace shaker {

enum class JointType {
  kRigidBody,   // rigid6: 3 translation + 3 rotation (exponential map); no limits
  kHinge,       // hinge1: one angle about axes[0]
  kPivot,       // pivot2: R(axes[0], a) * R(axes[1], b)
  kBallSocket,  // ball3: swing (sx, 0, sz) * twist about Y; DOFs (twist, sx, sz)
  kElbow,       // elbow2: bend about x then forearm twist about y (a pivot with axes x, y)
};

struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct Joint {
  JointType type = JointType::kRigidBody;
  // Axis indices 0 = x, 1 = y, 2 = z, in the parent's frame (hinge: axes[0] only).
  std::array<int, 2> axes{0, 1};
  // hinge: limits[0]; pivot/elbow: limits[0], limits[1] per axis;
  // ball: limits[0] = twist, limits[1] = sx, limits[2] = sz.
  std::array<Range, 3> limits{};
};

// Native DOFs of a joint: 6 for rigid6 (translation first), 1, 2, 3, 2 for the others.
int dof_count(JointType type);
// Number of rotational DOFs (3 for rigid6).
int rotation_dof_count(JointType type);
// "rigid6", "hinge1", "pivot2", "ball3", "elbow2".
const char* joint_type_name(JointType type);
// Names of the DOFs as a style file writes them: "twist", "sx", "sz" for a ball, the axis
// letters for hinges, pivots and elbows.
std::string dof_name(const Joint& joint, int dof);

// Rotation from the rotational DOFs (for rigid6: the exponential-map triple only).
Quat joint_to_quat(const Joint& joint, std::span<const double> rot_dofs);
// Native rotational DOFs of q. A rotation the joint cannot express exactly (a twist for a
// pivot, say) is projected onto the joint's own DOFs.
void joint_from_quat(const Joint& joint, const Quat& q, std::span<double> rot_dofs);

// True when the rotational DOFs lie inside the joint's limits (with a small tolerance).
bool joint_within_limits(const Joint& joint, std::span<const double> rot_dofs,
                         double tolerance = 1e-9);
// Moves the DOFs onto the nearest point inside the limits; returns true if anything moved.
bool joint_clamp(const Joint& joint, std::span<double> rot_dofs);
// The rotation clamped to the joint's limits (and projected onto its DOFs).
Quat joint_clamp_rotation(const Joint& joint, const Quat& q);

// Unit vector of an axis index.
Vec3 unit_axis(int axis);

}  // namespace shaker

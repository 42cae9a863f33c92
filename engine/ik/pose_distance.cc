#include "ik/pose_distance.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/shape.h"

namespace shaker::ik {

namespace {

void world(const CharacterModel& m, const Pose& p, Transform* out) {
  bool finite = is_finite(p.root);
  for (int i = 0; i < m.bodypart_count(); ++i) finite = finite && is_finite(p.rotations[i]);
  if (!finite) throw Error("pose distance: the pose has a non-finite root or rotation");
  world_transforms(m, p, std::span<Transform>(out, m.bodypart_count()));
}

Transform inverse(const Transform& t) {
  const Quat r = glm::conjugate(t.rotation);
  return {-(r * t.translation), r};
}

}  // namespace

double bodypart_displacement(const Bodypart& b, const Transform& a, const Transform& c) {
  // x − x̄ = (Ra − Rc) p + (ta − tc) for every body point p:
  // E = tr(ΔR τ ΔR^T) + 2 Δt · ΔR (m c) + m |Δt|².
  const Mat3 dr = glm::mat3_cast(a.rotation) - glm::mat3_cast(c.rotation);
  const Vec3 dt = a.translation - c.translation;
  const Mat3 tau = mass_tensor(b.shape, b.mass);
  const Mat3 q = dr * tau * glm::transpose(dr);
  const double e = q[0][0] + q[1][1] + q[2][2] +
                   2.0 * glm::dot(dt, dr * (b.mass * b.shape.centre)) + b.mass * glm::dot(dt, dt);
  return std::sqrt(std::max(0.0, b.mass * e));
}

double pose_distance(const CharacterModel& m, const Pose& a, const Pose& b) {
  Transform wa[kMaxBodyparts], wb[kMaxBodyparts];
  world(m, a, wa);
  world(m, b, wb);
  double d = 0.0;
  for (int i = 0; i < m.bodypart_count(); ++i)
    d += bodypart_displacement(m.bodypart(i), wa[i], wb[i]);
  return d;
}

void group_pose_distances(const CharacterModel& m, const Pose& a, const Pose& b,
                          std::span<double> out) {
  if (int(out.size()) < m.group_count()) {
    throw Error("group_pose_distances: output holds " + std::to_string(out.size()) +
                " values, the model has " + std::to_string(m.group_count()) + " groups");
  }
  Transform wa[kMaxBodyparts], wb[kMaxBodyparts];
  world(m, a, wa);
  world(m, b, wb);
  for (int g = 0; g < m.group_count(); ++g) {
    const std::vector<int>& members = m.group_members(g);
    double d = 0.0;
    if (!members.empty()) {
      // The frame the group's own muscles act from: its parent bodypart (the world for the
      // root's group).
      const int parent = m.bodypart(members[0]).parent;
      const Transform ia = parent < 0 ? Transform{} : inverse(wa[parent]);
      const Transform ib = parent < 0 ? Transform{} : inverse(wb[parent]);
      for (int i : members) d += bodypart_displacement(m.bodypart(i), ia * wa[i], ib * wb[i]);
    }
    out[g] = d;
  }
}

}  // namespace shaker::ik

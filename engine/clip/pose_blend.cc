#include "clip/pose_blend.h"

#include "core/hermite.h"

namespace shaker {

void blend_poses(const CharacterModel& m, GroupSet groups, const Pose& a, const Pose& b, double w,
                 Pose& out) {
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    for (int p : m.group_members(g)) {
      out.rotations[p] = w == 0.0   ? a.rotations[p]
                         : w == 1.0 ? b.rotations[p]
                                    : slerp(a.rotations[p], b.rotations[p], w);
    }
  }
  if (has_group(groups, m.bodypart(0).group)) {
    out.root = w == 0.0 ? a.root : w == 1.0 ? b.root : a.root + (b.root - a.root) * w;
  }
}

void add_pose_difference(const CharacterModel& m, GroupSet groups, const Pose& base,
                         const Pose& cur, const Pose& ref, double w, Pose& out) {
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    for (int p : m.group_members(g)) {
      const Quat d = cur.rotations[p] * glm::conjugate(ref.rotations[p]);
      const Quat dw = w == 1.0 ? d : quat_exp(quat_log(d) * w);
      out.rotations[p] = dw * base.rotations[p];
    }
  }
  if (has_group(groups, m.bodypart(0).group)) out.root = base.root + (cur.root - ref.root) * w;
}

double blend_weight(double s, double m0, double m1) {
  if (!(s > 0.0)) return 0.0;
  if (s >= 1.0) return 1.0;
  return hermite(0.0, 0.0, m0, 1.0, 1.0, m1, s);
}

}  // namespace shaker

namespace shaker {

void copy_groups(const CharacterModel& m, GroupSet groups, const Pose& src, Pose& out) {
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    for (int p : m.group_members(g)) out.rotations[p] = src.rotations[p];
  }
  if (has_group(groups, m.bodypart(0).group)) out.root = src.root;
}

}  // namespace shaker

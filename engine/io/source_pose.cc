#include "io/source_pose.h"

namespace shaker {

SourceFeet source_feet(const BvhMotion& m, const BoundJointMap& map, const std::array<Leg, 2>& legs,
                       const std::vector<Vec3>& rest) {
  SourceFeet feet;
  const int joints = int(m.joints.size());
  for (int s = 0; s < 2; ++s) {
    const int heel = map.source[legs[s].foot];
    int ball = legs[s].toes >= 0 ? map.source[legs[s].toes] : -1;
    for (int k = heel + 1; k < joints && ball < 0; ++k) {
      int p = k;
      while (p >= 0 && p != heel) p = m.joints[p].parent;
      if (p == heel && glm::length(rest[k] - rest[heel]) > 1e-9) ball = k;
    }
    feet.heel[s] = heel;
    feet.ball[s] = ball < 0 ? heel : ball;
  }
  return feet;
}

std::vector<int> joints_and_ancestors(const BvhMotion& m, const std::vector<int>& ends) {
  std::vector<char> mark(m.joints.size(), 0);
  for (int j : ends) {
    for (; j >= 0 && !mark[j]; j = m.joints[j].parent) mark[j] = 1;
  }
  std::vector<int> out;
  for (size_t j = 0; j < mark.size(); ++j)
    if (mark[j]) out.push_back(int(j));
  return out;
}

SourcePoser::SourcePoser(const BvhMotion& motion, int first, double scale)
    : global(motion.joints.size()),
      position(motion.joints.size()),
      motion_(motion),
      first_(first),
      scale_(scale),
      slot_(motion.joints.size(), -1) {}

void SourcePoser::keep(const std::vector<int>& joints, int frames) {
  for (int j : joints) slot_[j] = slots_++;
  kept_.resize(size_t(frames) * slots_);
}

void SourcePoser::pose(int f, const std::vector<int>& joints, bool first_pass) {
  const int src = f + first_;
  Quat* kept = kept_.data() + size_t(f) * slots_;
  for (const int j : joints) {
    const int p = motion_.joints[j].parent;
    Quat local;
    if (first_pass) {
      local = kept[slot_[j]] = bvh_local_rotation(motion_, j, src);
    } else if (slot_[j] >= 0) {
      local = kept[slot_[j]];
    } else {
      local = bvh_local_rotation(motion_, j, src);
    }
    const Vec3 t = scale_ * bvh_local_translation(motion_, j, src);
    global[j] = p < 0 ? level * local : global[p] * local;
    position[j] = p < 0 ? level * t + lift : position[p] + global[p] * t;
  }
}

}  // namespace shaker

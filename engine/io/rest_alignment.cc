#include "io/rest_alignment.h"

#include "io/retarget.h"

namespace shaker {

namespace {

// The mean direction of the nearest descendants of joint j that are not at j itself (End Sites
// included): where a leaf segment of the source points at rest.
Vec3 descendant_direction(const BvhMotion& m, const std::vector<Vec3>& rest, int j) {
  std::vector<int> level = {j};
  for (int depth = 0; depth < 8 && !level.empty(); ++depth) {
    std::vector<int> next;
    for (int p : level) {
      for (size_t k = 0; k < m.joints.size(); ++k) {
        if (m.joints[k].parent == p) next.push_back(int(k));
      }
    }
    Vec3 sum(0.0);
    int n = 0;
    for (int k : next) {
      const Vec3 d = rest[k] - rest[j];
      if (glm::length(d) > 1e-9) {
        sum += glm::normalize(d);
        ++n;
      }
    }
    if (n > 0 && glm::length(sum) > 1e-9) return glm::normalize(sum);
    level = std::move(next);
  }
  return Vec3(0.0);
}

int part_parent(const CharacterModel& t, int b) { return t.bodypart(b).parent; }

}  // namespace

std::vector<Quat> rest_alignment(const BvhMotion& m, const BoundJointMap& map,
                                 const CharacterModel& target) {
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  const int n = target.bodypart_count();
  std::vector<Quat> align(n, identity_quat());
  for (int b = 1; b < n; ++b) {
    const int s = map.source[b];
    if (s < 0) {
      align[b] = align[part_parent(target, b)];
      continue;
    }
    int child = -1, mapped_child = -1;
    for (int c = b + 1; c < n; ++c) {
      if (target.bodypart(c).parent != b) continue;
      if (child < 0) child = c;
      if (mapped_child < 0 && map.source[c] >= 0) mapped_child = c;
    }
    if (mapped_child >= 0) child = mapped_child;
    Vec3 ours = child >= 0 ? target.bodypart(child).offset : target.bodypart(b).shape.centre;
    Vec3 theirs(0.0);
    if (mapped_child >= 0) {
      // From the source joint, or from its nearest ancestor away from it when the joint is a
      // zero-length bone at the segment's far end (the CMU wrist driving our forearm).
      const Vec3 end = rest[map.source[mapped_child]];
      for (int a = s; a >= 0 && glm::length(theirs) < 1e-9; a = m.joints[a].parent)
        theirs = end - rest[a];
    } else {
      theirs = descendant_direction(m, rest, s);
    }
    // Start from the parent's alignment and add the smallest turn that points our segment
    // along theirs: a twist or roll the rest poses share stays (the CMU zero pose rolls the
    // whole leg, foot included, 20 degrees outwards; the foot's own direction cannot show it).
    const Quat base = align[part_parent(target, b)];
    align[b] = base;
    if (glm::length(ours) < 1e-9 || glm::length(theirs) < 1e-9) continue;
    align[b] = glm::normalize(
        rotation_between(glm::normalize(base * ours), glm::normalize(theirs)) * base);
  }
  return align;
}

}  // namespace shaker

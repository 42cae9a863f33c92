#include "io/rest_alignment.h"

#include <algorithm>
#include <cmath>

#include "io/legs.h"
#include "io/retarget.h"

namespace shaker {

namespace {

double degrees_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) *
         kRadToDeg;
}

// The mean direction of the nearest descendants of joint j that are not at j itself: joints
// (a hand's fingers, not the thumb's End Site beside them), or End Sites where no joint is
// there. Where a leaf segment of the source points at rest; zero without such descendants.
Vec3 descendant_direction(const BvhMotion& m, const std::vector<Vec3>& rest, int j) {
  std::vector<int> level = {j};
  for (int depth = 0; depth < 8 && !level.empty(); ++depth) {
    std::vector<int> next;
    for (int p : level) {
      for (size_t k = 0; k < m.joints.size(); ++k) {
        if (m.joints[k].parent == p) next.push_back(int(k));
      }
    }
    for (const bool end_sites : {false, true}) {
      Vec3 sum(0.0);
      for (int k : next) {
        const Vec3 d = rest[k] - rest[j];
        if (m.joints[k].end_site == end_sites && glm::length(d) > 1e-9) sum += glm::normalize(d);
      }
      if (glm::length(sum) > 1e-9) return glm::normalize(sum);
    }
    level = std::move(next);
  }
  return Vec3(0.0);
}

// From the source joint s to the joint `end`, or from s's nearest ancestor away from `end` when
// s is a zero-length bone at the segment's far end (the CMU wrist driving our forearm).
Vec3 chain_direction(const BvhMotion& m, const std::vector<Vec3>& rest, int s, int end) {
  Vec3 d(0.0);
  for (int a = s; a >= 0 && glm::length(d) < 1e-9; a = m.joints[a].parent) d = rest[end] - rest[a];
  return d;
}

// The root's turn about the vertical that puts our hip line (right hip to left) along the
// source's: for a rig that faces another way. Identity within a degree (a calibrated skeleton's
// hips are a little asymmetric; that is no heading).
Quat root_heading(const CharacterModel& target, const BoundJointMap& map,
                  const std::vector<Vec3>& rest) {
  const std::array<Leg, 2> legs = character_legs(target);
  const Vec3 ours = target.bodypart(legs[0].thigh).offset - target.bodypart(legs[1].thigh).offset;
  const Vec3 theirs = rest[map.source[legs[0].thigh]] - rest[map.source[legs[1].thigh]];
  const double turn = std::atan2(-theirs.z, theirs.x) - std::atan2(-ours.z, ours.x);
  const double wrapped = std::remainder(turn, 2.0 * kPi);
  if (std::abs(wrapped) < kDegToRad || std::hypot(theirs.x, theirs.z) < 1e-9)
    return identity_quat();
  return axis_angle(Vec3(0, 1, 0), wrapped);
}

struct Segment {
  Vec3 ours{0.0}, theirs{0.0};
  AlignedFrom from = AlignedFrom::kParent;
};

// Bodypart b's rest direction, ours and the source's.
Segment segment(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& target,
                const std::vector<Vec3>& rest, int b) {
  int child = -1, mapped_child = -1;
  for (int c = b + 1; c < target.bodypart_count(); ++c) {
    if (target.bodypart(c).parent != b) continue;
    if (child < 0) child = c;
    if (mapped_child < 0 && map.source[c] >= 0) mapped_child = c;
  }
  if (mapped_child >= 0) child = mapped_child;
  Segment seg;
  seg.ours = child >= 0 ? target.bodypart(child).offset : target.bodypart(b).shape.centre;
  const int s = map.source[b];
  if (mapped_child >= 0) {
    seg.theirs = chain_direction(m, rest, s, map.source[mapped_child]);
    seg.from = AlignedFrom::kChildJoint;
  } else {
    seg.theirs = descendant_direction(m, rest, s);
    seg.from = AlignedFrom::kDescendants;
  }
  if (glm::length(seg.ours) < 1e-9 || glm::length(seg.theirs) < 1e-9)
    seg.from = AlignedFrom::kParent;
  return seg;
}

}  // namespace

RestAlignment rest_alignment(const BvhMotion& m, const BoundJointMap& map,
                             const CharacterModel& target) {
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  const int n = target.bodypart_count();
  RestAlignment out{std::vector<Quat>(n, identity_quat()),
                    std::vector<AlignedFrom>(n, AlignedFrom::kParent),
                    std::vector<double>(n, -1.0)};
  out.rotation[0] = root_heading(target, map, rest);
  const Segment spine = segment(m, map, target, rest, 0);
  if (spine.from == AlignedFrom::kChildJoint) {
    out.from[0] = AlignedFrom::kChildJoint;
    out.residual_degrees[0] = degrees_between(out.rotation[0] * spine.ours, spine.theirs);
  }
  for (int b = 1; b < n; ++b) {
    const Quat base = out.rotation[target.bodypart(b).parent];
    out.rotation[b] = base;
    if (map.source[b] < 0) continue;
    const Segment seg = segment(m, map, target, rest, b);
    if (seg.from == AlignedFrom::kParent) continue;
    const Vec3 ours = glm::normalize(base * seg.ours), theirs = glm::normalize(seg.theirs);
    // A leaf's descendants that turn away from the segment are not its continuation.
    const double disagreement = degrees_between(ours, theirs);
    if (seg.from == AlignedFrom::kDescendants && disagreement > kLeafAgreementDegrees) {
      out.residual_degrees[b] = disagreement;
      continue;
    }
    // Start from the parent's alignment and add the smallest turn that points our segment
    // along theirs: a twist or roll the rest poses share stays (the CMU zero pose rolls the
    // whole leg, foot included, 20 degrees outwards; the foot's own direction cannot show it).
    out.rotation[b] = glm::normalize(rotation_between(ours, theirs) * base);
    out.from[b] = seg.from;
    out.residual_degrees[b] = degrees_between(out.rotation[b] * seg.ours, theirs);
  }
  return out;
}

}  // namespace shaker

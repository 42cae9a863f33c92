#include "clip/transition.h"

#include <cmath>

#include "clip/pose_blend.h"
#include "core/error.h"
#include "core/hermite.h"

namespace shaker {

namespace {

constexpr const char* kShapeNames[] = {"pose-to-pose", "blend", "warp"};

// The cubic p(u), u in [0, 1], with p(0) = 0, p'(0) = m0, p(1) = p1, p'(1) = m1, in the
// SphericalCubic form ((a u + b) u + c) u.
SphericalCubic hermite_rotation(const Quat& q0, const Vec3& m0, const Quat& q1, const Vec3& m1) {
  Quat rel = glm::conjugate(q0) * q1;
  if (rel.w < 0.0) rel = -rel;  // the short way round
  const Vec3 p1 = quat_log(rel);
  const Vec3 m1_phi = exp_map_rate(p1, m1);
  return {q0, -2.0 * p1 + m0 + m1_phi, 3.0 * p1 - 2.0 * m0 - m1_phi, m0};
}

// Body-frame angular velocity from the clip's parent-frame one: q exp(w_b dt) = exp(w_p dt) q.
Vec3 body_velocity(const Clip& clip, int bodypart, double t, const Quat& q) {
  return glm::conjugate(q) * clip.angular_velocity(bodypart, t);
}

void check_spec(const TransitionSpec& s) {
  if (!s.from || !s.to) throw Error("transition: an operand clip is null");
  if (&s.from->model() != &s.to->model())
    throw Error("transition: the operands are of different character models");
  const TimeInterval& i = s.interval;
  if (!std::isfinite(i.start) || !std::isfinite(i.end) || !(i.end > i.start))
    throw Error("transition: the interval must be finite and longer than zero");
  const CharacterModel& m = s.from->model();
  if (s.groups == kNoGroups || (s.groups & ~m.all_groups()) != 0)
    throw Error("transition: the group set must be non-empty and of the model's groups");
  if ((s.groups & ~s.from->defined_groups(i.start)) != 0)
    throw Error("transition: the predecessor lacks " + group_set_names(m, s.groups) +
                " at the transition's start");
  if ((s.groups & ~s.to->defined_groups(i.end)) != 0)
    throw Error("transition: the successor lacks " + group_set_names(m, s.groups) +
                " at the transition's end");
  if (s.from_source && !(s.from_source->end > s.from_source->start))
    throw Error("transition: the blended part of the predecessor is empty");
}

}  // namespace

const char* transition_shape_name(TransitionShape shape) { return kShapeNames[int(shape)]; }

ClipTransition::ClipTransition(TransitionSpec spec)
    : Clip(spec.from ? spec.from->model() : throw Error("transition: an operand clip is null")),
      spec_(std::move(spec)) {
  check_spec(spec_);
  const CharacterModel& m = model();
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(spec_.groups, g)) continue;
    GroupSet& set = spec_.shapes[g] == TransitionShape::kBlend  ? blend_
                    : spec_.shapes[g] == TransitionShape::kWarp ? warp_
                                                                : hermite_;
    set |= group_bit(g);
  }
  const TimeInterval& i = spec_.interval;
  const double d = i.duration();
  Pose a, b;
  spec_.from->evaluate(i.start, spec_.groups, a);
  spec_.to->evaluate(i.end, spec_.groups, b);
  rotations_.resize(m.bodypart_count());
  for (int p = 0; p < m.bodypart_count(); ++p) {
    if (!has_group(hermite_, m.bodypart(p).group)) continue;
    rotations_[p] =
        hermite_rotation(a.rotations[p], body_velocity(*spec_.from, p, i.start, a.rotations[p]) * d,
                         b.rotations[p], body_velocity(*spec_.to, p, i.end, b.rotations[p]) * d);
  }
  root_p0_ = a.root;
  root_p1_ = b.root;
  root_m0_ = spec_.from->translation_velocity(i.start) * d;
  root_m1_ = spec_.to->translation_velocity(i.end) * d;
  from_start_ = a;
  if (warp_ != kNoGroups) spec_.to->evaluate(i.start, warp_, to_start_);
  from_source_ = spec_.from_source.value_or(TimeInterval{i.start, spec_.from->interval().end});
  if (blend_ != kNoGroups && !(from_source_.end > from_source_.start))
    throw Error("transition: the predecessor ends at the transition's start; nothing to blend");
}

void ClipTransition::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels*) const {
  require_groups(groups, spec_.groups, t);
  // Outside its interval the transition holds its ends, as every clip does.
  const TimeInterval& i = spec_.interval;
  const double tc = i.clamp(t);
  const double s = (tc - i.start) / i.duration();
  if (groups & hermite_) evaluate_hermite(s, groups & hermite_, out);
  if (groups & blend_) evaluate_blend(tc, s, groups & blend_, out);
  if (groups & warp_) evaluate_warp(tc, s, groups & warp_, out);
}

void ClipTransition::evaluate_hermite(double s, GroupSet groups, Pose& out) const {
  const CharacterModel& m = model();
  for (int p = 0; p < m.bodypart_count(); ++p) {
    if (has_group(groups, m.bodypart(p).group)) out.rotations[p] = rotations_[p].at(s);
  }
  if (has_group(groups, root_group(m)))
    out.root = hermite(0.0, root_p0_, root_m0_, 1.0, root_p1_, root_m1_, s);
}

void ClipTransition::evaluate_blend(double t, double s, GroupSet groups, Pose& out) const {
  Pose a, b;
  spec_.from->evaluate(from_source_.start + s * from_source_.duration(), groups, a);
  spec_.to->evaluate(t, groups, b);
  blend_poses(model(), groups, a, b, blend_weight(s), out);
}

void ClipTransition::evaluate_warp(double t, double s, GroupSet groups, Pose& out) const {
  const CharacterModel& m = model();
  Pose b;
  spec_.to->evaluate(t, groups, b);
  // The start displacement eases out with zero slope at both ends, so the warped motion leaves
  // the predecessor's pose with the prototype's own velocity and arrives untouched.
  const double w = 1.0 - blend_weight(s);
  for (int p = 0; p < m.bodypart_count(); ++p) {
    if (!has_group(groups, m.bodypart(p).group)) continue;
    const Quat d = from_start_.rotations[p] * glm::conjugate(to_start_.rotations[p]);
    out.rotations[p] = slerp(identity_quat(), d, w) * b.rotations[p];
  }
  if (has_group(groups, root_group(m))) out.root = b.root + w * (from_start_.root - to_start_.root);
}

ClipPtr make_transition(TransitionSpec spec) {
  return std::make_shared<const ClipTransition>(std::move(spec));
}

}  // namespace shaker

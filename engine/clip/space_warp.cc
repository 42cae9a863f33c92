#include "clip/space_warp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/error.h"

namespace shaker {

namespace {

std::vector<RotationWarpKey>& curve(SpaceWarpKeys& k, int bodypart) {
  if (bodypart < 0 || bodypart >= kMaxBodyparts)
    throw Error("space-warp: bodypart index " + std::to_string(bodypart) + " is out of range");
  if (k.rotations.size() <= size_t(bodypart)) k.rotations.resize(bodypart + 1);
  return k.rotations[bodypart];
}

// Sorts keys by time and rejects non-finite times and two keys at one time.
template <typename K>
std::vector<K> sorted(std::vector<K> keys, const std::string& what) {
  for (const K& k : keys) {
    if (!std::isfinite(k.time)) throw Error("space-warp: non-finite key time on " + what);
  }
  std::stable_sort(keys.begin(), keys.end(),
                   [](const K& a, const K& b) { return a.time < b.time; });
  for (size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].time == keys[i - 1].time)
      throw Error("space-warp: two keys on " + what + " at t=" + format_number(keys[i].time) +
                  " s");
  }
  return keys;
}

// The operand's rotations at the desired rotation keys' times: one evaluation per key time
// of every group keyed then that the operand defines (a group is evaluated as it is alone, so
// these are the values of the per-bodypart reads), instead of one per keyed bodypart.
class OperandPoses {
 public:
  OperandPoses(const Clip& base, const SpaceWarpKeys& keys) : base_(&base) {
    const CharacterModel& m = base.model();
    std::map<double, GroupSet> wanted;
    for (size_t b = 0; b < keys.rotations.size() && b < size_t(m.bodypart_count()); ++b) {
      for (const RotationWarpKey& k : keys.rotations[b]) {
        if (k.kind == WarpKeyKind::kDesired && std::isfinite(k.time))
          wanted[k.time] |= group_bit(m.bodypart(int(b)).group);
      }
    }
    for (const auto& [t, groups] : wanted) {
      const GroupSet g = groups & base.defined_groups(t);
      if (g == kNoGroups) continue;
      Entry& e = entries_.emplace_back();
      e.time = t;
      e.groups = g;
      base.evaluate(t, g, e.pose);
    }
  }
  // As base.rotation(bodypart, t) (which throws for a group undefined at t).
  Quat rotation(int bodypart, double t) const {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), t,
                                     [](const Entry& e, double x) { return e.time < x; });
    if (it != entries_.end() && it->time == t &&
        has_group(it->groups, base_->model().bodypart(bodypart).group))
      return it->pose.rotations[bodypart];
    return base_->rotation(bodypart, t);
  }

 private:
  struct Entry {
    double time = 0.0;
    GroupSet groups = kNoGroups;
    Pose pose;
  };
  const Clip* base_;
  std::vector<Entry> entries_;
};

}  // namespace

SpaceWarpKeys& SpaceWarpKeys::rotation(int b, double t, const Quat& q, WarpTangents m) {
  curve(*this, b).push_back({t, q, WarpKeyKind::kDesired, m});
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::rotation_displacement(int b, double t, const Quat& d,
                                                    WarpTangents m) {
  curve(*this, b).push_back({t, d, WarpKeyKind::kDisplacement, m});
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::translation(double t, const Vec3& p, WarpTangents m) {
  root.push_back({t, p, WarpKeyKind::kDesired, m});
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::translation_displacement(double t, const Vec3& d, WarpTangents m) {
  root.push_back({t, d, WarpKeyKind::kDisplacement, m});
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::pose(const CharacterModel& model, double t, const Pose& desired,
                                   GroupSet groups, WarpTangents m) {
  for (int b = 0; b < model.bodypart_count(); ++b) {
    if (has_group(groups, model.bodypart(b).group)) rotation(b, t, desired.rotations[b], m);
  }
  if (has_group(groups, root_group(model))) translation(t, desired.root, m);
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::zero(const CharacterModel& model, double t, GroupSet groups,
                                   WarpTangents m) {
  for (int b = 0; b < model.bodypart_count(); ++b) {
    if (has_group(groups, model.bodypart(b).group)) zero_rotation(b, t, m);
  }
  if (has_group(groups, root_group(model))) zero_translation(t, m);
  return *this;
}
SpaceWarpKeys& SpaceWarpKeys::zero_rotation(int b, double t, WarpTangents m) {
  return rotation_displacement(b, t, identity_quat(), m);
}
SpaceWarpKeys& SpaceWarpKeys::zero_translation(double t, WarpTangents m) {
  return translation_displacement(t, Vec3(0.0), m);
}

SpaceWarpKeys& SpaceWarpKeys::remove_at(double t) {
  std::erase_if(root, [t](const TranslationWarpKey& k) { return k.time == t; });
  for (auto& c : rotations) std::erase_if(c, [t](const RotationWarpKey& k) { return k.time == t; });
  return *this;
}

bool SpaceWarpKeys::empty() const {
  if (!root.empty()) return false;
  for (const auto& c : rotations) {
    if (!c.empty()) return false;
  }
  return true;
}

ClipSpaceWarp::ClipSpaceWarp(ClipPtr base, const SpaceWarpKeys& keys, SpaceWarpOptions opt)
    : Clip(base ? base->model() : throw Error("space-warp: the operand clip is null")),
      base_(std::move(base)) {
  const CharacterModel& m = model();
  groups_ = opt.only_groups.value_or(m.all_groups());
  if ((groups_ & ~m.all_groups()) != 0)
    throw Error("space-warp: the group set names groups the model lacks");
  if (!(opt.fps > 0.0) || !std::isfinite(opt.fps))
    throw Error("space-warp: frame rate must be positive, found " + format_number(opt.fps));
  if (!(opt.g1_scale > 0.0 && opt.g1_scale <= 1.0))
    throw Error("space-warp: g1_scale must lie in (0, 1], found " + format_number(opt.g1_scale));
  const double linear_below = 3.0 / opt.fps;
  auto require_warped = [&](int group, const std::string& what) {
    if (!has_group(groups_, group))
      throw Error("space-warp: key on " + what + ", whose group " + m.group_name(group) +
                  " is not among the warped groups");
  };

  if (!keys.root.empty()) {
    require_warped(root_group(m), "the root translation");
    std::vector<DisplacementKey> d;
    for (const TranslationWarpKey& k : sorted(keys.root, "the root translation")) {
      if (!is_finite(k.value)) throw Error("space-warp: non-finite root translation key");
      const Vec3 v =
          k.kind == WarpKeyKind::kDesired ? k.value - base_->translation(k.time) : k.value;
      d.push_back({k.time, v, k.tangents});
    }
    root_ = DisplacementCurve(d, linear_below, opt.g1_scale);
  }

  if (keys.rotations.size() > size_t(m.bodypart_count())) {
    for (size_t b = m.bodypart_count(); b < keys.rotations.size(); ++b) {
      if (!keys.rotations[b].empty())
        throw Error("space-warp: key on bodypart index " + std::to_string(b) + ", but " +
                    m.class_name() + " has " + std::to_string(m.bodypart_count()) + " bodyparts");
    }
  }
  rotations_.resize(m.bodypart_count());
  const OperandPoses operand(*base_, keys);
  for (size_t b = 0; b < keys.rotations.size() && b < size_t(m.bodypart_count()); ++b) {
    if (keys.rotations[b].empty()) continue;
    const std::string& name = m.bodypart(int(b)).name;
    require_warped(m.bodypart(int(b)).group, name);
    std::vector<DisplacementKey> d;
    for (const RotationWarpKey& k : sorted(keys.rotations[b], name)) {
      if (!is_finite(k.value) || std::fabs(glm::length(k.value) - 1.0) > 1e-6)
        throw Error("space-warp: key on " + name + " at t=" + format_number(k.time) +
                    " s is not a unit quaternion");
      const Quat q = glm::normalize(k.value);
      const Quat disp = k.kind == WarpKeyKind::kDesired
                            ? q * glm::conjugate(operand.rotation(int(b), k.time))
                            : q;
      d.push_back({k.time, quat_log(disp), k.tangents});
    }
    rotations_[b] = DisplacementCurve(d, linear_below, opt.g1_scale);
    warped_parts_.push_back(int(b));
  }
}

Quat ClipSpaceWarp::rotation_displacement(int bodypart, double t) const {
  const DisplacementCurve& c = rotations_[bodypart];
  return c.empty() ? identity_quat() : quat_exp(c.at(t));
}

void ClipSpaceWarp::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  base_->evaluate(t, groups, out, below);
  const GroupSet g = groups & groups_;
  if (g == 0) return;
  for (int b : warped_parts_) {
    if (has_group(g, model().bodypart(b).group))
      out.rotations[b] = quat_exp(rotations_[b].at(t)) * out.rotations[b];
  }
  if (!root_.empty() && has_group(g, root_group(model()))) out.root += root_.at(t);
}

Quat ClipSpaceWarp::rotation(int bodypart, double t, const BelowLevels* below) const {
  const Quat q = base_->rotation(bodypart, t, below);
  if (!has_group(groups_, model().bodypart(bodypart).group)) return q;
  return rotation_displacement(bodypart, t) * q;
}

Vec3 ClipSpaceWarp::translation(double t, const BelowLevels* below) const {
  const Vec3 p = base_->translation(t, below);
  return has_group(groups_, root_group(model())) ? p + root_.at(t) : p;
}

ClipPtr make_space_warp(ClipPtr base, const SpaceWarpKeys& keys, SpaceWarpOptions options) {
  return std::make_shared<const ClipSpaceWarp>(std::move(base), keys, options);
}

}  // namespace shaker

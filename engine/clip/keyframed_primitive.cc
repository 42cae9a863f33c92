#include "clip/keyframed_primitive.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/hermite.h"

namespace shaker {

namespace {

void check_times(const std::vector<double>& times, const std::string& what) {
  for (size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) throw Error("keyframed clip: non-finite key time on " + what);
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw Error("keyframed clip: key times of " + what + " must increase strictly (" +
                  std::to_string(times[i - 1]) + " then " + std::to_string(times[i]) + ")");
    }
  }
}

}  // namespace

KeyframedPrimitive::KeyframedPrimitive(const CharacterModel& model, KeyframedCurves curves)
    : Clip(model), curves_(std::move(curves)) {
  const int n = model.bodypart_count();
  if (curves_.rotations.size() != size_t(n)) {
    throw Error("keyframed clip: expected rotation keys for " + std::to_string(n) + " bodyparts");
  }
  if ((curves_.groups & ~model.all_groups()) != 0 || curves_.groups == 0) {
    throw Error("keyframed clip: group set is empty or names groups the model lacks");
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto span_of = [&](const std::vector<double>& t) {
    if (t.empty()) return;
    lo = std::min(lo, t.front());
    hi = std::max(hi, t.back());
  };
  const TranslationKeys& r = curves_.root;
  if (r.times.size() != r.values.size())
    throw Error("keyframed clip: root times and values differ in count");
  check_times(r.times, "the root translation");
  for (const Vec3& v : r.values) {
    if (!is_finite(v)) throw Error("keyframed clip: non-finite root translation");
  }
  span_of(r.times);
  for (size_t i = 0; i < r.times.size(); ++i) {
    root_tangents_.push_back(clamped_tangent<Vec3>(r.times, r.values, i));
  }
  segments_.resize(n);
  for (int b = 0; b < n; ++b) {
    RotationKeys& k = curves_.rotations[b];
    const std::string& name = model.bodypart(b).name;
    if (k.times.size() != k.values.size())
      throw Error("keyframed clip: " + name + " times and values differ in count");
    check_times(k.times, name);
    for (const Quat& q : k.values) {
      if (!is_finite(q) || std::fabs(glm::length(q) - 1.0) > 1e-6) {
        throw Error("keyframed clip: " + name + " has a rotation that is not a unit quaternion");
      }
    }
    span_of(k.times);
    std::vector<Quat> aligned;
    segments_[b] = spherical_cubics(k.times, k.values, aligned);
    k.values = std::move(aligned);
  }
  if (!(lo <= hi)) throw Error("keyframed clip: has no keys");
  interval_ = {lo, hi};
}

Quat KeyframedPrimitive::eval_rotation(int b, double t) const {
  const RotationKeys& k = curves_.rotations[b];
  if (k.times.empty()) return identity_quat();
  if (k.times.size() == 1 || !(t > k.times.front())) return k.values.front();
  if (t >= k.times.back()) return k.values.back();
  const size_t s = find_segment(k.times, t);
  if (t == k.times[s]) return k.values[s];  // keys exactly, not to rounding
  return segments_[b][s].at((t - k.times[s]) / (k.times[s + 1] - k.times[s]));
}

Vec3 KeyframedPrimitive::eval_translation(double t) const {
  const TranslationKeys& r = curves_.root;
  if (r.times.empty()) return model().bodypart(0).offset;
  if (r.times.size() == 1 || !(t > r.times.front())) return r.values.front();
  if (t >= r.times.back()) return r.values.back();
  const size_t s = find_segment(r.times, t);
  return hermite(r.times[s], r.values[s], root_tangents_[s], r.times[s + 1], r.values[s + 1],
                 root_tangents_[s + 1], t);
}

void KeyframedPrimitive::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels*) const {
  require_groups(groups, curves_.groups, t);
  for (int b = 0; b < model().bodypart_count(); ++b) {
    if (has_group(groups, model().bodypart(b).group)) out.rotations[b] = eval_rotation(b, t);
  }
  if (has_group(groups, root_group(model()))) out.root = eval_translation(t);
}

Quat KeyframedPrimitive::rotation(int bodypart, double t, const BelowLevels*) const {
  require_groups(group_bit(model().bodypart(bodypart).group), curves_.groups, t);
  return eval_rotation(bodypart, t);
}

Vec3 KeyframedPrimitive::translation(double t, const BelowLevels*) const {
  require_groups(group_bit(root_group(model())), curves_.groups, t);
  return eval_translation(t);
}

}  // namespace shaker

#include "clip/sampled_primitive.h"

#include <cmath>

#include "core/error.h"

namespace shaker {

SampledPrimitive::SampledPrimitive(const CharacterModel& model, SampledFrames frames)
    : Clip(model), frames_(std::move(frames)) {
  const auto& f = frames_;
  if (!(f.fps > 0.0) || !std::isfinite(f.fps))
    throw Error("sampled clip: frame rate must be positive");
  if (!std::isfinite(f.start)) throw Error("sampled clip: start time must be finite");
  if (f.frame_count < 1) throw Error("sampled clip: needs at least one frame");
  if (f.root.size() != size_t(f.frame_count) ||
      f.rotations.size() != size_t(f.frame_count) * size_t(model.bodypart_count())) {
    throw Error("sampled clip: frame data does not match " + std::to_string(f.frame_count) +
                " frames of " + std::to_string(model.bodypart_count()) + " bodyparts");
  }
  if ((f.groups & ~model.all_groups()) != 0 || f.groups == 0) {
    throw Error("sampled clip: group set is empty or names groups the model lacks");
  }
  for (const Vec3& v : f.root) {
    if (!is_finite(v)) throw Error("sampled clip: non-finite root translation");
  }
  for (const Vec3& v : f.rotations) {
    if (!is_finite(v)) throw Error("sampled clip: non-finite rotation");
  }
  const size_t n = model.bodypart_count();
  quats_.resize(f.rotations.size());
  for (size_t i = 0; i < f.rotations.size(); ++i) {
    quats_[i] = quat_exp(f.rotations[i]);
    if (i >= n && glm::dot(quats_[i - n], quats_[i]) < 0.0) quats_[i] = -quats_[i];
  }
  arcs_.resize(f.rotations.size());
  for (size_t i = 0; i + n < quats_.size(); ++i) {
    const Quat& a = quats_[i];
    const Quat& b = quats_[i + n];
    const double c = glm::dot(a, b);
    const double s = glm::length(b - a * c);
    if (c <= 1.0 - 1e-12) arcs_[i] = {std::atan2(s, c), 1.0 / s};  // else nlerp (theta = 0)
  }
}

Quat SampledPrimitive::slerp_frames(size_t i, size_t n, int bodypart, double f) const {
  const size_t k = i * n + bodypart;
  const Quat& a = quats_[k];
  const Quat& b = quats_[k + n];
  const Arc& arc = arcs_[k];
  if (arc.theta == 0.0) return glm::normalize(a * (1.0 - f) + b * f);
  double su, cu;
  ::sincos(f * arc.theta, &su, &cu);
  return a * cu + (b - a * glm::dot(a, b)) * (su * arc.inv_sin);
}

TimeInterval SampledPrimitive::interval() const {
  return {frames_.start, frames_.start + (frames_.frame_count - 1) / frames_.fps};
}

void SampledPrimitive::locate(double t, int& i, double& f) const {
  const double u = (t - frames_.start) * frames_.fps;
  const int last = frames_.frame_count - 1;
  if (!(u > 0.0)) {  // also catches NaN
    i = 0;
    f = 0.0;
  } else if (u >= last) {
    i = last;
    f = 0.0;
  } else {
    i = int(std::floor(u));
    f = u - i;
  }
}

void SampledPrimitive::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels*) const {
  require_groups(groups, frames_.groups, t);
  int i;
  double f;
  locate(t, i, f);
  const int n = model().bodypart_count();
  const int j = f > 0.0 ? i + 1 : i;
  const Quat* a = &quats_[size_t(i) * n];
  for (int k = 0; k < n; ++k) {
    if (!has_group(groups, model().bodypart(k).group)) continue;
    out.rotations[k] = f > 0.0 ? slerp_frames(i, n, k, f) : a[k];
  }
  if (has_group(groups, root_group(model()))) {
    out.root = frames_.root[i] + (frames_.root[j] - frames_.root[i]) * f;
  }
}

Quat SampledPrimitive::rotation(int bodypart, double t, const BelowLevels*) const {
  require_groups(group_bit(model().bodypart(bodypart).group), frames_.groups, t);
  int i;
  double f;
  locate(t, i, f);
  const size_t n = model().bodypart_count();
  return f > 0.0 ? slerp_frames(i, n, bodypart, f) : quats_[i * n + bodypart];
}

Vec3 SampledPrimitive::translation(double t, const BelowLevels*) const {
  require_groups(group_bit(root_group(model())), frames_.groups, t);
  int i;
  double f;
  locate(t, i, f);
  const int j = f > 0.0 ? i + 1 : i;
  return frames_.root[i] + (frames_.root[j] - frames_.root[i]) * f;
}

}  // namespace shaker

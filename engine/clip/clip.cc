#include "clip/clip.h"

#include <string>

#include "core/error.h"

namespace shaker {

Quat Clip::rotation(int bodypart, double t, const BelowLevels* below) const {
  Pose p;
  evaluate(t, group_bit(model().bodypart(bodypart).group), p, below);
  return p.rotations[bodypart];
}

Vec3 Clip::translation(double t, const BelowLevels* below) const {
  Pose p;
  evaluate(t, group_bit(root_group(model())), p, below);
  return p.root;
}

namespace {

// The sample times of a finite difference kept inside [start, end].
void stencil(const TimeInterval& iv, double t, double h, double& a, double& b) {
  a = t - h;
  b = t + h;
  if (a < iv.start) a = std::min(iv.start, t);
  if (b > iv.end) b = std::max(iv.end, t);
  if (b - a < 1e-12) {
    a = t - h;
    b = t + h;
  }
}

}  // namespace

Vec3 Clip::angular_velocity(int bodypart, double t, double h) const {
  double a, b;
  stencil(interval(), t, h, a, b);
  const Quat qa = rotation(bodypart, a), qb = rotation(bodypart, b);
  // q(b) = exp(w dt) q(a) in the parent's frame.
  return quat_log(qb * glm::conjugate(qa)) / (b - a);
}

Vec3 Clip::translation_velocity(double t, double h) const {
  double a, b;
  stencil(interval(), t, h, a, b);
  return (translation(b) - translation(a)) / (b - a);
}

void Clip::require_groups(GroupSet groups, GroupSet defined, double t) const {
  const GroupSet missing = groups & ~defined;
  if (missing == 0) return;
  throw Error("clip does not define bodypart-group(s) " + group_set_names(model(), missing) +
              " at t=" + std::to_string(t) + " s");
}

std::string group_set_names(const CharacterModel& model, GroupSet groups) {
  std::string names;
  for (int g = 0; g < model.group_count(); ++g) {
    if (has_group(groups, g)) names += (names.empty() ? "" : ", ") + model.group_name(g);
  }
  return names;
}

}  // namespace shaker

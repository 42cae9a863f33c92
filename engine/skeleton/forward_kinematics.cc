#include "skeleton/forward_kinematics.h"

namespace shaker {

void world_transforms(const CharacterModel& model, const Pose& pose, std::span<Transform> out) {
  const int n = model.bodypart_count();
  out[0] = {pose.root, pose.rotations[0]};
  for (int i = 1; i < n; ++i) {
    const Bodypart& b = model.bodypart(i);
    out[i] = out[b.parent] * Transform{b.offset, pose.rotations[i]};
  }
}

Vec3 world_point(const CharacterModel& model, const Pose& pose, int bodypart, const Vec3& local) {
  Vec3 p = local;
  for (int i = bodypart; i > 0; i = model.bodypart(i).parent) {
    p = pose.rotations[i] * p + model.bodypart(i).offset;
  }
  return pose.rotations[0] * p + pose.root;
}

Vec3 handle_position(const CharacterModel& model, const Pose& pose, const Handle& handle) {
  return world_point(model, pose, handle.bodypart, handle.point);
}

Vec3 centre_of_mass(const CharacterModel& model, std::span<const Transform> world) {
  Vec3 sum(0.0);
  for (int i = 0; i < model.bodypart_count(); ++i) {
    const Bodypart& b = model.bodypart(i);
    sum += b.mass * world[i].apply(b.shape.centre);
  }
  return sum / model.total_mass();
}

Vec3 centre_of_mass(const CharacterModel& model, const Pose& pose) {
  Transform world[kMaxBodyparts];
  world_transforms(model, pose, std::span<Transform>(world, model.bodypart_count()));
  return centre_of_mass(model, std::span<const Transform>(world, model.bodypart_count()));
}

}  // namespace shaker

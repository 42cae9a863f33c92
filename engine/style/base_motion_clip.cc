#include "style/base_motion_clip.h"

#include "clip/keyframed_primitive.h"
#include "clip/sampled_primitive.h"
#include "core/error.h"

namespace shaker {

namespace {

void check_joint(const CharacterModel& m, const BaseMotion& b, int part, size_t n_values) {
  if (part < 0 || part >= m.bodypart_count()) {
    throw Error("base motion '" + b.name + "': bodypart index " + std::to_string(part) +
                " is not in the '" + m.class_name() + "' model");
  }
  const size_t n = size_t(dof_count(m.bodypart(part).joint.type));
  if (n_values != n) {
    throw Error("base motion '" + b.name + "': expected " + std::to_string(n) + " values for " +
                m.bodypart(part).name + ", found " + std::to_string(n_values));
  }
}

ClipPtr keyframed_clip(const BaseMotion& b, const CharacterModel& m) {
  KeyframedCurves c;
  c.groups = m.all_groups();
  c.rotations.resize(m.bodypart_count());
  for (const PoseKey& k : b.keys) {
    for (const JointValue& j : k.joints) {
      check_joint(m, b, j.bodypart, j.dofs.size());
      c.rotations[j.bodypart].times.push_back(k.time);
      c.rotations[j.bodypart].values.push_back(joint_value_rotation(m, j.bodypart, j.dofs));
      if (m.bodypart(j.bodypart).joint.type == JointType::kRigidBody) {
        c.root.times.push_back(k.time);
        c.root.values.push_back(Vec3(j.dofs[0], j.dofs[1], j.dofs[2]));
      }
    }
  }
  return std::make_shared<KeyframedPrimitive>(m, std::move(c));
}

ClipPtr sampled_clip(const BaseMotion& b, const CharacterModel& m) {
  const SampledCurves& s = b.sampled;
  const int n = m.bodypart_count();
  SampledFrames f;
  f.fps = b.fps;
  f.start = 0.0;
  f.frame_count = int(s.frames.size());
  f.groups = m.all_groups();
  f.root.assign(s.frames.size(), m.bodypart(0).offset);
  f.rotations.assign(s.frames.size() * size_t(n), Vec3(0.0));
  for (size_t i = 0; i < s.frames.size(); ++i) {
    size_t offset = 0;
    for (int part : s.channels) {
      if (part < 0 || part >= n) check_joint(m, b, part, 0);
      const size_t k = size_t(dof_count(m.bodypart(part).joint.type));
      if (offset + k > s.frames[i].size()) {
        throw Error("base motion '" + b.name + "': frame " + std::to_string(i + 1) +
                    " has fewer values than its channels need");
      }
      const std::span<const double> v(s.frames[i].data() + offset, k);
      f.rotations[i * n + part] = quat_log(joint_value_rotation(m, part, v));
      if (m.bodypart(part).joint.type == JointType::kRigidBody) f.root[i] = Vec3(v[0], v[1], v[2]);
      offset += k;
    }
    if (offset != s.frames[i].size()) {
      throw Error("base motion '" + b.name + "': frame " + std::to_string(i + 1) +
                  " has more values than its channels need");
    }
  }
  return std::make_shared<SampledPrimitive>(m, std::move(f));
}

}  // namespace

ClipPtr base_motion_clip(const BaseMotion& b, const CharacterModel& m) {
  if (b.is_sampled() == !b.keys.empty()) {
    throw Error("base motion '" + b.name + "': expected keys or frames (exactly one of them)");
  }
  if (b.has_goals()) {
    throw Error("base motion '" + b.name +
                "': expected joint values only, found key goals (resolve them first with "
                "ik::resolve_key_goals)");
  }
  return b.is_sampled() ? sampled_clip(b, m) : keyframed_clip(b, m);
}

Quat joint_value_rotation(const CharacterModel& m, int part, std::span<const double> dofs) {
  const Joint& j = m.bodypart(part).joint;
  const int n = rotation_dof_count(j.type);
  const size_t first = j.type == JointType::kRigidBody ? 3 : 0;
  if (dofs.size() != first + size_t(n)) {
    throw Error("expected " + std::to_string(first + n) + " values for " + m.bodypart(part).name +
                ", found " + std::to_string(dofs.size()));
  }
  double rad[3];
  for (int d = 0; d < n; ++d) rad[d] = dofs[first + d] * kDegToRad;
  return joint_to_quat(j, std::span<const double>(rad, n));
}

std::vector<int> all_channels(const CharacterModel& m) {
  std::vector<int> c(m.bodypart_count());
  for (int b = 0; b < m.bodypart_count(); ++b) c[b] = b;
  return c;
}

std::vector<double> frame_from_pose(const CharacterModel& m, const Pose& pose,
                                    std::span<const int> channels) {
  std::vector<double> f;
  for (int part : channels) {
    if (part < 0 || part >= m.bodypart_count()) {
      throw Error("frame_from_pose: bodypart index " + std::to_string(part) +
                  " is not in the model");
    }
    const Joint& j = m.bodypart(part).joint;
    double rad[3];
    joint_from_quat(j, pose.rotations[part], std::span<double>(rad, rotation_dof_count(j.type)));
    if (j.type == JointType::kRigidBody) {
      f.insert(f.end(), {pose.root.x, pose.root.y, pose.root.z});
    }
    for (int d = 0; d < rotation_dof_count(j.type); ++d) f.push_back(rad[d] * kRadToDeg);
  }
  return f;
}

}  // namespace shaker

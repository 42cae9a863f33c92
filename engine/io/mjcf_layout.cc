#include "io/mjcf_layout.h"

#include "io/mjcf.h"

namespace shaker {

namespace {

void depth_first(const CharacterModel& m, int b, std::vector<int>& out) {
  out.push_back(b);
  for (int c = b + 1; c < m.bodypart_count(); ++c) {
    if (m.bodypart(c).parent == b) depth_first(m, c, out);
  }
}

}  // namespace

const char* mjcf_joint_kind_name(MjcfJointKind kind) {
  switch (kind) {
    case MjcfJointKind::kFree:
      return "free";
    case MjcfJointKind::kBall:
      return "ball";
    case MjcfJointKind::kHinge:
      return "hinge";
  }
  return "";
}

int qpos_width(MjcfJointKind kind) {
  return kind == MjcfJointKind::kFree ? 7 : kind == MjcfJointKind::kBall ? 4 : 1;
}

int qvel_width(MjcfJointKind kind) {
  return kind == MjcfJointKind::kFree ? 6 : kind == MjcfJointKind::kBall ? 3 : 1;
}

std::vector<int> mjcf_body_order(const CharacterModel& model) {
  std::vector<int> order;
  order.reserve(model.bodypart_count());
  depth_first(model, 0, order);
  return order;
}

MjcfLayout mjcf_layout(const CharacterModel& model) {
  MjcfLayout layout;
  auto add = [&](int b, int dof, MjcfJointKind kind) {
    layout.joints.push_back({mjcf_joint_name(model, b, dof), kind, b, dof, layout.nq, layout.nv});
    layout.nq += qpos_width(kind);
    layout.nv += qvel_width(kind);
  };
  for (int b : mjcf_body_order(model)) {
    const JointType type = model.bodypart(b).joint.type;
    if (type == JointType::kRigidBody) {
      add(b, 0, MjcfJointKind::kFree);
    } else if (type == JointType::kBallSocket) {
      add(b, 0, MjcfJointKind::kBall);
    } else {
      for (int d = 0; d < dof_count(type); ++d) add(b, d, MjcfJointKind::kHinge);
    }
  }
  return layout;
}

std::vector<std::string> qpos_names(const MjcfLayout& layout) {
  static const char* const kFree[] = {".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"};
  std::vector<std::string> names;
  names.reserve(layout.nq);
  for (const MjcfJoint& j : layout.joints) {
    if (j.kind == MjcfJointKind::kHinge) {
      names.push_back(j.name);
      continue;
    }
    const int first = j.kind == MjcfJointKind::kFree ? 0 : 3;
    for (int k = first; k < 7; ++k) names.push_back(j.name + kFree[k]);
  }
  return names;
}

std::vector<std::string> qvel_names(const MjcfLayout& layout) {
  static const char* const kFree[] = {".vx", ".vy", ".vz", ".wx", ".wy", ".wz"};
  std::vector<std::string> names;
  names.reserve(layout.nv);
  for (const MjcfJoint& j : layout.joints) {
    if (j.kind == MjcfJointKind::kHinge) {
      names.push_back(j.name + ".v");
      continue;
    }
    const int first = j.kind == MjcfJointKind::kFree ? 0 : 3;
    for (int k = first; k < 6; ++k) names.push_back(j.name + kFree[k]);
  }
  return names;
}

}  // namespace shaker

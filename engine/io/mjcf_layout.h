// The generalised coordinates of the MJCF that io/mjcf.h writes, in MuJoCo's order: MuJoCo
// numbers joints as it meets them walking the XML's bodies depth first (children in bodypart
// order, as format_mjcf writes them), each body's joints in the order they are written. A free
// joint takes 7 qpos (position, then the quaternion w, x, y, z) and 6 qvel (linear velocity in
// the world frame, then angular velocity in the body's frame); a ball 4 qpos (w, x, y, z) and 3
// qvel (angular velocity in the body's frame); a hinge 1 and 1 (radians, radians per second).
#pragma once

#include <string>
#include <vector>

#include "skeleton/character_model.h"

namespace shaker {

enum class MjcfJointKind { kFree, kBall, kHinge };

// "free", "ball", "hinge": MuJoCo's names for the joint types.
const char* mjcf_joint_kind_name(MjcfJointKind kind);
int qpos_width(MjcfJointKind kind);  // 7, 4, 1
int qvel_width(MjcfJointKind kind);  // 6, 3, 1

struct MjcfJoint {
  std::string name;  // as in the MJCF (mjcf_joint_name)
  MjcfJointKind kind = MjcfJointKind::kHinge;
  int bodypart = 0;
  int dof = 0;           // a hinge's index among its bodypart's native DOFs; 0 otherwise
  int qpos_address = 0;  // MuJoCo's jnt_qposadr
  int qvel_address = 0;  // MuJoCo's jnt_dofadr
};

struct MjcfLayout {
  std::vector<MjcfJoint> joints;  // in MuJoCo's order
  int nq = 0;                     // qpos size
  int nv = 0;                     // qvel size
};

// Bodyparts in the order the MJCF's bodies are written: depth first, children in index order.
std::vector<int> mjcf_body_order(const CharacterModel& model);

MjcfLayout mjcf_layout(const CharacterModel& model);

// One name per qpos entry: "Waist.x" "Waist.y" "Waist.z" "Waist.qw" .. "Waist.qz" for the free
// root, "L_Thigh.qw" .. "L_Thigh.qz" for a ball, the joint's own name for a hinge ("L_Shin_x").
std::vector<std::string> qpos_names(const MjcfLayout& layout);
// One per qvel entry: "Waist.vx" .. "Waist.vz" "Waist.wx" .. "Waist.wz", "L_Thigh.wx" ..
// "L_Thigh.wz", "L_Shin_x.v".
std::vector<std::string> qvel_names(const MjcfLayout& layout);

}  // namespace shaker

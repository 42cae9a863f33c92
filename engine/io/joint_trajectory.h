// Sampled frames as MuJoCo generalised coordinates of the model io/mjcf.h writes (layout in
// io/mjcf_layout.h): per frame the qpos vector and, when asked, the qvel vector, for robotics
// tools that take motion as joint trajectories.
#pragma once

#include <span>
#include <vector>

#include "clip/sampled_primitive.h"
#include "io/mjcf_layout.h"

namespace shaker {

struct JointTrajectory {
  MjcfLayout layout;
  double fps = 30.0;
  double start = 0.0;  // time of frame 0, seconds
  int frame_count = 0;
  std::vector<double> qpos;  // frame_count * layout.nq, frame-major
  std::vector<double> qvel;  // frame_count * layout.nv, frame-major; empty unless asked

  std::span<const double> qpos_row(int frame) const;
  std::span<const double> qvel_row(int frame) const;
};

// One pose's qpos: the root's world position and rotation, each ball's rotation relative to its
// parent (MuJoCo's w, x, y, z), each hinge's native DOF (joint_from_quat: a rotation a pivot
// cannot express is projected onto its axes). out holds layout.nq values.
void pose_to_qpos(const CharacterModel& model, const MjcfLayout& layout, const Pose& pose,
                  std::span<double> out);

// What MuJoCo's mj_differentiatePos gives for qpos a then b, dt apart: per joint the position
// difference over dt, and for a quaternion the rotation vector of a^-1 b (the shortest way
// round) over dt, in the body's frame. out holds layout.nv values.
void qpos_velocity(const MjcfLayout& layout, std::span<const double> a, std::span<const double> b,
                   double dt, std::span<double> out);

// Every frame's qpos, the quaternions kept on one hemisphere from frame to frame (the first
// with w >= 0) so that a sequence never jumps between q and -q. With `velocities`, each
// frame's qvel by central differences (one-sided at the ends; zero for a single frame).
JointTrajectory joint_trajectory(const CharacterModel& model, const SampledFrames& frames,
                                 bool velocities);

}  // namespace shaker

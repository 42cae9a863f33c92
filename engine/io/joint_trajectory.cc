#include "io/joint_trajectory.h"

#include <algorithm>

#include "core/error.h"
#include "io/footsteps.h"

namespace shaker {

namespace {

Quat quat_at(std::span<const double> q) { return Quat(q[0], q[1], q[2], q[3]); }

void put_quat(const Quat& r, double* q) { q[0] = r.w, q[1] = r.x, q[2] = r.y, q[3] = r.z; }

// The quaternion at q (4 values) moved onto the hemisphere of the one at prev.
void align_quat(const double* prev, double* q) {
  const double dot = prev[0] * q[0] + prev[1] * q[1] + prev[2] * q[2] + prev[3] * q[3];
  if (dot < 0.0)
    for (int k = 0; k < 4; ++k) q[k] = -q[k];
}

// The offset of a joint's quaternion within its qpos entries (-1: none).
int quat_offset(MjcfJointKind kind) {
  return kind == MjcfJointKind::kFree ? 3 : kind == MjcfJointKind::kBall ? 0 : -1;
}

}  // namespace

std::span<const double> JointTrajectory::qpos_row(int frame) const {
  return std::span<const double>(qpos).subspan(size_t(frame) * layout.nq, layout.nq);
}

std::span<const double> JointTrajectory::qvel_row(int frame) const {
  return std::span<const double>(qvel).subspan(size_t(frame) * layout.nv, layout.nv);
}

void pose_to_qpos(const CharacterModel& model, const MjcfLayout& layout, const Pose& pose,
                  std::span<double> out) {
  double dofs[3];
  int last_hinged = -1;  // the bodypart whose native DOFs are in `dofs`
  for (const MjcfJoint& j : layout.joints) {
    double* q = out.data() + j.qpos_address;
    const Quat& r = pose.rotations[j.bodypart];
    switch (j.kind) {
      case MjcfJointKind::kFree:
        q[0] = pose.root.x, q[1] = pose.root.y, q[2] = pose.root.z;
        put_quat(r, q + 3);
        break;
      case MjcfJointKind::kBall:
        put_quat(r, q);
        break;
      case MjcfJointKind::kHinge:
        if (j.bodypart != last_hinged) {
          const Joint& joint = model.bodypart(j.bodypart).joint;
          joint_from_quat(joint, r, std::span<double>(dofs, dof_count(joint.type)));
          last_hinged = j.bodypart;
        }
        q[0] = dofs[j.dof];
        break;
    }
  }
}

void qpos_velocity(const MjcfLayout& layout, std::span<const double> a, std::span<const double> b,
                   double dt, std::span<double> out) {
  for (const MjcfJoint& j : layout.joints) {
    const size_t p = j.qpos_address, v = j.qvel_address;
    if (j.kind == MjcfJointKind::kHinge) {
      out[v] = (b[p] - a[p]) / dt;
      continue;
    }
    size_t qp = p, qv = v;
    if (j.kind == MjcfJointKind::kFree) {
      for (int k = 0; k < 3; ++k) out[v + k] = (b[p + k] - a[p + k]) / dt;
      qp += 3, qv += 3;
    }
    const Quat qa = quat_at(a.subspan(qp, 4)), qb = quat_at(b.subspan(qp, 4));
    const Vec3 w = quat_log(glm::conjugate(qa) * qb) / dt;
    out[qv] = w.x, out[qv + 1] = w.y, out[qv + 2] = w.z;
  }
}

JointTrajectory joint_trajectory(const CharacterModel& model, const SampledFrames& frames,
                                 bool velocities) {
  const int n = model.bodypart_count();
  if (frames.frame_count < 1 || frames.root.size() != size_t(frames.frame_count) ||
      frames.rotations.size() != size_t(frames.frame_count) * n || !(frames.fps > 0.0))
    throw Error("joint trajectory: expected at least one frame of " + std::to_string(n) +
                " rotations at a positive frame rate, found " + std::to_string(frames.frame_count) +
                " frames at " + format_number(frames.fps) + " fps");
  JointTrajectory t;
  t.layout = mjcf_layout(model);
  t.fps = frames.fps;
  t.start = frames.start;
  t.frame_count = frames.frame_count;
  const int nq = t.layout.nq;
  t.qpos.resize(size_t(t.frame_count) * nq);
  Pose pose;
  for (int f = 0; f < t.frame_count; ++f) {
    sampled_pose(frames, f, n, pose);
    double* row = t.qpos.data() + size_t(f) * nq;
    pose_to_qpos(model, t.layout, pose, std::span<double>(row, nq));
    for (const MjcfJoint& j : t.layout.joints) {
      const int o = quat_offset(j.kind);
      if (o < 0) continue;
      double* q = row + j.qpos_address + o;
      if (f == 0) {
        put_quat(canonical(Quat(q[0], q[1], q[2], q[3])), q);
      } else {
        align_quat(q - nq, q);
      }
    }
  }
  if (!velocities) return t;
  const int nv = t.layout.nv;
  t.qvel.assign(size_t(t.frame_count) * nv, 0.0);
  for (int f = 0; f < t.frame_count && t.frame_count > 1; ++f) {
    const int a = std::max(0, f - 1), b = std::min(t.frame_count - 1, f + 1);
    qpos_velocity(t.layout, t.qpos_row(a), t.qpos_row(b), (b - a) / t.fps,
                  std::span<double>(t.qvel.data() + size_t(f) * nv, nv));
  }
  return t;
}

}  // namespace shaker

// The MJCF export loaded by MuJoCo itself: body and DOF counts, the mass, and MuJoCo's forward
// kinematics of random in-limit poses against ours.
#include "io/mjcf.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

struct Loaded {
  mjModel* model = nullptr;
  ~Loaded() {
    if (model) mj_deleteModel(model);
  }
};

mjModel* load(const CharacterModel& c, const std::string& name) {
  const std::string path = std::string(SHAKER_BINARY_DIR) + "/tests/io/" + name + ".xml";
  std::ofstream(path) << format_mjcf(c);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

TEST(Mjcf, MujocoLoadsTheHumanoidWithItsBodiesDofsAndMass) {
  const CharacterModel& h = humanoid();
  Loaded l{load(h, "humanoid")};
  ASSERT_NE(l.model, nullptr);
  EXPECT_EQ(l.model->nbody, 22);  // 21 bodyparts and the world body
  EXPECT_EQ(l.model->nv, 49);
  EXPECT_EQ(l.model->nq, 7 + 8 * 4 + 5 + 2 * 5 + 2 * 2);  // free, 8 balls, 17 hinges
  double mass = 0.0;
  for (int b = 0; b < l.model->nbody; ++b) mass += l.model->body_mass[b];
  EXPECT_NEAR(mass, 75.0, 1e-9);
  const int knee = mj_name2id(l.model, mjOBJ_JOINT, "L_Shin_x");
  ASSERT_GE(knee, 0);
  EXPECT_EQ(l.model->jnt_type[knee], mjJNT_HINGE);
  EXPECT_NEAR(l.model->jnt_range[2 * knee + 1], 150.0 * kDegToRad, 1e-9);
  EXPECT_EQ(l.model->jnt_type[mj_name2id(l.model, mjOBJ_JOINT, "L_Bicep")], mjJNT_BALL);
  const int thigh = mj_name2id(l.model, mjOBJ_BODY, "L_Thigh");
  EXPECT_NEAR(l.model->body_mass[thigh], 7.5, 1e-12);
  // MuJoCo keeps the principal moments (sorted its own way); the ellipsoid's tensor is
  // diagonal in the bodypart's frame already, so the same three values.
  const Mat3 I = inertia_tensor(h.bodypart(kLThigh).shape, 7.5);
  std::vector<double> ours = {I[0][0], I[1][1], I[2][2]};
  std::vector<double> theirs(l.model->body_inertia + 3 * thigh,
                             l.model->body_inertia + 3 * thigh + 3);
  std::sort(ours.begin(), ours.end());
  std::sort(theirs.begin(), theirs.end());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(theirs[k], ours[k], 1e-9);
  // The centre of mass of the thigh: its ellipsoid's centre.
  EXPECT_NEAR(l.model->body_ipos[3 * thigh + 1], -0.22, 1e-12);
}

TEST(Mjcf, MujocoForwardKinematicsMatchesOursForRandomInLimitPoses) {
  const CharacterModel& h = humanoid();
  Loaded l{load(h, "humanoid_fk")};
  ASSERT_NE(l.model, nullptr);
  mjData* d = mj_makeData(l.model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Transform> world(h.bodypart_count());
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> dofs(h.dof_count());
    for (int b = 0; b < h.bodypart_count(); ++b) {
      const Joint& j = h.bodypart(b).joint;
      double* x = dofs.data() + h.first_dof(b);
      if (j.type == JointType::kRigidBody) {
        for (int k = 0; k < 3; ++k) x[k] = 4.0 * u(rng) - 2.0;
        const Vec3 axis = glm::normalize(Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
        const Vec3 r = axis * (kPi * u(rng));
        x[3] = r.x, x[4] = r.y, x[5] = r.z;
        continue;
      }
      for (int k = 0; k < dof_count(j.type); ++k)
        x[k] = j.limits[k].min + (j.limits[k].max - j.limits[k].min) * u(rng);
      joint_clamp(j, std::span<double>(x, dof_count(j.type)));  // the ball's ellipse
    }
    Pose pose;
    dofs_to_pose(h, dofs, pose);
    ASSERT_TRUE(pose_within_limits(h, pose));
    world_transforms(h, pose, world);
    for (int b = 0; b < h.bodypart_count(); ++b) {
      const Joint& j = h.bodypart(b).joint;
      const double* x = dofs.data() + h.first_dof(b);
      const int jid = mj_name2id(l.model, mjOBJ_JOINT, mjcf_joint_name(h, b, 0).c_str());
      ASSERT_GE(jid, 0);
      double* q = d->qpos + l.model->jnt_qposadr[jid];
      const Quat& r = pose.rotations[b];
      switch (j.type) {
        case JointType::kRigidBody:
          q[0] = pose.root.x, q[1] = pose.root.y, q[2] = pose.root.z;
          q[3] = r.w, q[4] = r.x, q[5] = r.y, q[6] = r.z;  // MuJoCo's order: w, x, y, z
          break;
        case JointType::kBallSocket:
          q[0] = r.w, q[1] = r.x, q[2] = r.y, q[3] = r.z;
          break;
        default:
          for (int k = 0; k < dof_count(j.type); ++k) {
            const int hid = mj_name2id(l.model, mjOBJ_JOINT, mjcf_joint_name(h, b, k).c_str());
            d->qpos[l.model->jnt_qposadr[hid]] = x[k];
          }
      }
    }
    mj_kinematics(l.model, d);
    for (int b = 0; b < h.bodypart_count(); ++b) {
      const int body = mj_name2id(l.model, mjOBJ_BODY, h.bodypart(b).name.c_str());
      const Vec3 theirs(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
      worst = std::max(worst, glm::length(theirs - world[b].translation));
      // The centre of mass of each bodypart too (MuJoCo's xipos).
      const Vec3 com(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
      worst = std::max(worst, glm::length(com - world[b].apply(h.bodypart(b).shape.centre)));
    }
  }
  mj_deleteData(d);
  RecordProperty("worst_metres", std::to_string(worst));
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace shaker

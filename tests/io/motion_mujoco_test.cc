// export-motion's trajectories played in MuJoCo itself: the exported model loaded, every frame's
// qpos set from the exported file (NPY or CSV, read back by the tests' own reader), MuJoCo's
// forward kinematics against ours for every body and every standard handle (a site of the
// MJCF) over three shared trials; the sidecar's joint order against MuJoCo's own addresses; the
// velocities against MuJoCo's mj_differentiatePos.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/import_bvh.h"
#include "io/mjcf.h"
#include "io/motion_export.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "trajectory_files.h"

namespace shaker {
namespace {

using test::Table;

struct Mujoco {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  explicit Mujoco(const std::string& dir) {
    const std::string path = dir + "/humanoid.xml";
    std::ofstream(path) << format_mjcf(humanoid());
    char error[1000] = "";
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    EXPECT_NE(model, nullptr) << error;
    if (model) data = mj_makeData(model);
  }
  ~Mujoco() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

struct Exported {
  ImportedMotion motion;
  JointTrajectory trajectory;
  Table qpos, qvel;  // as read back from the files
};

// One trial through the export's files and back: `ext` ".npy" or ".csv", fps 0 keeps the rate.
Exported export_trial(const std::string& path, const std::string& dir, const std::string& ext,
                      double fps) {
  const CharacterModel& h = humanoid();
  ImportOptions opt;
  opt.fps = fps;
  Exported e{import_bvh(read_bvh_file(path), h, opt), {}, {}, {}};
  e.trajectory = joint_trajectory(h, e.motion.frames, true);
  const MotionFileNames names = motion_file_names(dir + "/motion" + ext, true);
  write_output_files(motion_export_files(
      h, e.trajectory, contact_labels(h, e.motion.frames, e.motion.footsteps), names));
  auto read = [&](const std::string& file) {
    Table t = ext == ".npy" ? test::read_npy(test::slurp(file)) : test::read_csv(test::slurp(file));
    if (ext == ".csv" && t.error.empty()) {  // drop the time column
      Table v;
      v.rows = t.rows;
      v.cols = t.cols - 1;
      for (int r = 0; r < t.rows; ++r)
        v.values.insert(v.values.end(), t.values.begin() + r * t.cols + 1,
                        t.values.begin() + (r + 1) * t.cols);
      return v;
    }
    return t;
  };
  e.qpos = read(names.qpos);
  e.qvel = read(names.qvel);
  return e;
}

TEST(MotionMujoco, SidecarJointOrderIsMujocosQposAndQvelAddresses) {
  const std::string dir = test::scratch_dir("sidecar");
  Mujoco mj(dir);
  ASSERT_NE(mj.model, nullptr);
  const CharacterModel& h = humanoid();
  SampledFrames one;
  one.frame_count = 1;
  one.groups = h.all_groups();
  one.root = {Vec3(0, 1, 0)};
  one.rotations.assign(h.bodypart_count(), Vec3(0.0));
  const JointTrajectory t = joint_trajectory(h, one, false);
  const std::string json = format_motion_sidecar(h, t, motion_file_names(dir + "/m.npy", true));
  EXPECT_EQ(t.layout.nq, mj.model->nq);
  EXPECT_EQ(t.layout.nv, mj.model->nv);
  EXPECT_NE(json.find("\"nq\": 58,\n  \"nv\": 49,"), std::string::npos) << json;
  // The sidecar's joint lines, in order, against MuJoCo's joints by id.
  std::vector<std::string> lines;
  std::istringstream in(json);
  for (std::string l; std::getline(in, l);)
    if (l.find("{\"name\": ") != std::string::npos) lines.push_back(l);
  ASSERT_EQ(int(lines.size()), mj.model->njnt);
  const char* const kType[] = {"free", "ball", "slide", "hinge"};
  for (int j = 0; j < mj.model->njnt; ++j) {
    const std::string name = mj_id2name(mj.model, mjOBJ_JOINT, j);
    const std::string want = "{\"name\": \"" + name + "\", \"type\": \"" +
                             kType[mj.model->jnt_type[j]] + "\", \"bodypart\": \"" +
                             mj_id2name(mj.model, mjOBJ_BODY, mj.model->jnt_bodyid[j]) +
                             "\", \"qpos_address\": " + std::to_string(mj.model->jnt_qposadr[j]) +
                             ", \"qvel_address\": " + std::to_string(mj.model->jnt_dofadr[j]) + "}";
    EXPECT_NE(lines[j].find(want), std::string::npos) << "joint " << j << ": " << lines[j];
  }
  // The qpos column names follow the same addresses.
  const std::vector<std::string> cols = qpos_names(t.layout);
  ASSERT_EQ(int(cols.size()), mj.model->nq);
  EXPECT_EQ(cols[mj.model->jnt_qposadr[mj_name2id(mj.model, mjOBJ_JOINT, "L_Shin_x")]], "L_Shin_x");
  EXPECT_EQ(cols[mj.model->jnt_qposadr[mj_name2id(mj.model, mjOBJ_JOINT, "L_Bicep")]],
            "L_Bicep.qw");
  EXPECT_EQ(cols[3], "Waist.qw");
}

// Our FK of frame f against MuJoCo's for the qpos row read from the file: the worst distance,
// in metres, over every body origin and every standard handle (sites).
double worst_distance(Mujoco& mj, const Exported& e, int f) {
  const CharacterModel& h = humanoid();
  Pose pose;
  sampled_pose(e.motion.frames, f, h.bodypart_count(), pose);
  std::vector<Transform> world(h.bodypart_count());
  world_transforms(h, pose, world);
  std::copy_n(e.qpos.values.begin() + size_t(f) * e.qpos.cols, e.qpos.cols, mj.data->qpos);
  mj_kinematics(mj.model, mj.data);
  double worst = 0.0;
  auto at = [](const mjtNum* p, int i) { return Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]); };
  for (int b = 0; b < h.bodypart_count(); ++b) {
    const int id = mj_name2id(mj.model, mjOBJ_BODY, h.bodypart(b).name.c_str());
    worst = std::max(worst, glm::length(at(mj.data->xpos, id) - world[b].translation));
  }
  for (const Handle& handle : h.handles()) {
    const int id = mj_name2id(mj.model, mjOBJ_SITE, handle.name.c_str());
    if (id < 0) return 1e9;  // a handle without its site
    worst =
        std::max(worst, glm::length(at(mj.data->site_xpos, id) - handle_position(h, pose, handle)));
  }
  return worst;
}

TEST(MotionMujoco, EveryBodyAndHandleLandsWhereOurKinematicsPutsItOnThreeTrials) {
  struct Trial {
    const char* file;
    const char* ext;
    double fps;
  };
  // A walk at its own 120 fps, a dance with turns resampled to 50 fps through CSV, the
  // Daz-named skeleton at 30 fps.
  const Trial trials[] = {
      {"07_01.bvh", ".npy", 0.0}, {"05_03.bvh", ".csv", 50.0}, {"13_11.bvh", ".npy", 30.0}};
  for (const Trial& trial : trials) {
    const std::string path = test::shared_trial(trial.file);
    if (path.empty()) GTEST_SKIP() << trial.file << " is not in the shared folder";
    const std::string dir = test::scratch_dir(std::string("fk_") + trial.file);
    Mujoco mj(dir);
    ASSERT_NE(mj.model, nullptr);
    ASSERT_EQ(mj.model->nsite, int(humanoid().handles().size()));
    const Exported e = export_trial(path, dir, trial.ext, trial.fps);
    ASSERT_EQ(e.qpos.error, "") << trial.file;
    ASSERT_EQ(e.qpos.rows, e.motion.frames.frame_count);
    ASSERT_EQ(e.qpos.cols, mj.model->nq);
    double worst = 0.0;
    for (int f = 0; f < e.qpos.rows; ++f) worst = std::max(worst, worst_distance(mj, e, f));
    std::cout << "[ figures  ] " << trial.file << " (" << trial.ext << ", " << e.qpos.rows
              << " frames): worst MuJoCo - ours " << worst << " m\n";
    EXPECT_LT(worst, 1e-6) << trial.file;
  }
}

TEST(MotionMujoco, VelocitiesAreMujocosDifferenceOfTheNeighbouringFrames) {
  const std::string path = test::shared_trial("05_03.bvh");
  if (path.empty()) GTEST_SKIP() << "05_03.bvh is not in the shared folder";
  const std::string dir = test::scratch_dir("qvel");
  Mujoco mj(dir);
  ASSERT_NE(mj.model, nullptr);
  const Exported e = export_trial(path, dir, ".npy", 30.0);
  ASSERT_EQ(e.qvel.error, "");
  ASSERT_EQ(e.qvel.cols, mj.model->nv);
  ASSERT_EQ(e.qvel.rows, e.qpos.rows);
  const int n = e.qpos.rows, nq = e.qpos.cols, nv = e.qvel.cols;
  std::vector<mjtNum> theirs(nv);
  double worst = 0.0, fastest = 0.0;
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    mj_differentiatePos(mj.model, theirs.data(), (b - a) / 30.0, e.qpos.values.data() + a * nq,
                        e.qpos.values.data() + b * nq);
    for (int k = 0; k < nv; ++k) {
      worst = std::max(worst, std::abs(theirs[k] - e.qvel.values[f * nv + k]));
      fastest = std::max(fastest, std::abs(theirs[k]));
    }
  }
  std::cout << "[ figures  ] 05_03 at 30 fps: fastest qvel entry " << fastest
            << ", worst difference from mj_differentiatePos " << worst << "\n";
  EXPECT_GT(fastest, 1.0);  // the dance moves: a rate over 1 rad/s or 1 m/s somewhere
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace shaker

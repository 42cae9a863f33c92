// Our BVH export read by three.js's BVHLoader (npm package `three`, installed into the build
// tree by the io_three_setup test): joint count, frame count and every joint's rotation agree.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "io/bvh_writer.h"
#include "skeleton/dofs.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

const std::string kBuild = std::string(SHAKER_BINARY_DIR) + "/tests/io";

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  if (status != 0) out += "\nexit status " + std::to_string(status);
  return out;
}

// Random in-limit poses of the humanoid, 40 frames at 30 fps.
SampledFrames random_motion() {
  const CharacterModel& h = humanoid();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampledFrames f;
  f.fps = 30.0;
  f.frame_count = 40;
  f.groups = h.all_groups();
  for (int i = 0; i < f.frame_count; ++i) {
    std::vector<double> dofs(h.dof_count());
    for (int b = 0; b < h.bodypart_count(); ++b) {
      const Joint& j = h.bodypart(b).joint;
      double* x = dofs.data() + h.first_dof(b);
      if (j.type == JointType::kRigidBody) {
        for (int k = 0; k < 6; ++k) x[k] = 2.0 * u(rng) - 1.0;
        continue;
      }
      for (int k = 0; k < dof_count(j.type); ++k)
        x[k] = j.limits[k].min + (j.limits[k].max - j.limits[k].min) * u(rng);
      joint_clamp(j, std::span<double>(x, dof_count(j.type)));
    }
    Pose p;
    dofs_to_pose(h, dofs, p);
    f.root.push_back(p.root);
    for (int b = 0; b < h.bodypart_count(); ++b) f.rotations.push_back(quat_log(p.rotations[b]));
  }
  return f;
}

TEST(ThreeBvhLoader, ReadsOurExportAsWeWroteIt) {
  const std::string three = kBuild + "/node/node_modules/three";
  if (run("node --version").find("v") != 0) GTEST_SKIP() << "node is not on the PATH";
  const CharacterModel& h = humanoid();
  const SampledFrames motion = random_motion();
  const std::string path = kBuild + "/three_export.bvh";
  write_bvh_file(path, format_bvh(h, motion));
  const std::string out = run("node " + std::string(SHAKER_SOURCE_DIR) +
                              "/tests/io/three_bvh.mjs " + three + " " + path + " 2>&1");
  std::istringstream in(out);
  std::string word;
  int bones = -1, joints = -1, frames = -1, compared = 0;
  double worst = 0.0, worst_root = 0.0;
  while (in >> word) {
    if (word == "bones") {
      in >> bones;
    } else if (word == "joints") {
      in >> joints;
    } else if (word == "frames") {
      in >> frames;
    } else if (word == "q" || word == "p") {
      std::string name;
      int f = 0;
      double x, y, z, w = 0.0;
      in >> name >> f >> x >> y >> z;
      if (word == "q") in >> w;
      const int b = h.find_bodypart(name);
      ASSERT_GE(b, 0) << "three.js read a joint we did not write: " << name;
      ASSERT_LT(f, motion.frame_count);
      if (word == "p") {
        worst_root = std::max(worst_root, glm::length(Vec3(x, y, z) - motion.root[f]));
      } else {
        const Quat ours = quat_exp(motion.rotations[size_t(f) * h.bodypart_count() + b]);
        worst = std::max(worst, angle_between(Quat(w, x, y, z), ours));
        ++compared;
      }
    } else {
      FAIL() << "unexpected output from three_bvh.mjs:\n" << out;
    }
  }
  EXPECT_EQ(joints, h.bodypart_count()) << out.substr(0, 2000);
  EXPECT_EQ(bones, h.bodypart_count() + 5);  // End Sites at the head, hands and toes
  EXPECT_EQ(frames, motion.frame_count);
  EXPECT_EQ(compared, motion.frame_count * h.bodypart_count());
  // three keeps its tracks in float32.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(worst_root, 1e-6);
}

}  // namespace
}  // namespace shaker

// Our glTF export played by three.js (GLTFLoader + AnimationMixer under Node, npm package
// `three` installed into the build tree by io_three_setup): every node's world position at a
// frame time and between two frames is where our forward kinematics puts it.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "gltf_scenes.h"
#include "io/gltf_writer.h"
#include "node_script.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

struct ThreeView {
  std::map<std::string, int> counts;  // nodes, meshes, tracks
  double duration = -1.0;
  std::map<std::string, Vec3> world;  // node name -> its origin in the world
  std::string output;
};

ThreeView play_in_three(const std::string& gltf, double t) {
  ThreeView v;
  const testing::NodeRun r = testing::run_node_script(
      "three_gltf.mjs",
      SHAKER_BINARY_DIR "/tests/io/node/node_modules/three " + gltf + " " + std::to_string(t));
  v.output = r.output;
  if (r.status != 0) return v;
  std::istringstream in(v.output);
  std::string word, name;
  while (in >> word) {
    if (word == "world") {
      Vec3 x;
      in >> name >> x.x >> x.y >> x.z;
      v.world[name] = x;
    } else if (word == "duration") {
      in >> v.duration;
    } else {
      in >> v.counts[word];
    }
  }
  return v;
}

// Where our forward kinematics puts each bodypart of the character at time t (the final-cut's
// slerp between frames, as glTF's LINEAR rotation).
std::map<std::string, Vec3> our_world(const GltfCharacter& c, double t) {
  const SampledPrimitive clip(*c.model, c.frames);
  Pose pose;
  clip.evaluate(t, c.model->all_groups(), pose);
  std::vector<Transform> world(size_t(c.model->bodypart_count()));
  world_transforms(*c.model, pose, world);
  std::map<std::string, Vec3> out;
  for (int b = 0; b < c.model->bodypart_count(); ++b)
    out[gltf_node_name(c, b)] = world[size_t(b)].translation;
  return out;
}

TEST(ThreeGltfLoader, PlaysOurAnimationWhereOurKinematicsPutsIt) {
  if (std::system("node --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no node on the PATH";
  const std::filesystem::path dir = std::filesystem::path(SHAKER_BINARY_DIR) / "tests/io/gltf";
  std::filesystem::create_directories(dir);
  const GltfScene scene = testing::three_object_scene();
  const std::string path = (dir / "three_play.gltf").string();
  write_gltf(scene, path);
  // Frame 15 exactly, and half way from frame 7 to frame 8.
  for (const double t : {0.5, 0.25}) {
    ThreeView v = play_in_three(path, t);
    EXPECT_EQ(v.counts["nodes"], humanoid().bodypart_count() + 2) << v.output;
    EXPECT_EQ(v.counts["meshes"], humanoid().bodypart_count() + 2);
    EXPECT_EQ(v.counts["tracks"], humanoid().bodypart_count() + 3);
    EXPECT_NEAR(v.duration, 1.0, 1e-6);
    double worst = 0.0;
    for (const auto& [name, x] : our_world(scene.characters[0], t)) {
      ASSERT_EQ(v.world.count(name), 1u) << name << "\n" << v.output;
      worst = std::max(worst, glm::length(v.world.at(name) - x));
    }
    EXPECT_LT(worst, 1e-7) << "t=" << t;  // float32 data (three computes in doubles)
    EXPECT_LT(glm::length(v.world.at("crate") - Vec3(1.0, 0.15, 2.0)), 1e-7);
    // The ball's translation is linear between its frames.
    const double f = t * 30.0, f0 = std::floor(f);
    auto y = [](double frame) { return 2.0 - 4.9 * (frame / 30.0) * (frame / 30.0); };
    EXPECT_NEAR(v.world.at("ball").y, y(f0) + (f - f0) * (y(f0 + 1) - y(f0)), 1e-6) << t;
  }
}

}  // namespace
}  // namespace shaker

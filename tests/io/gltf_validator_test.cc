// Every glTF file these tests write passes the Khronos glTF validator (npm package
// `gltf-validator`, installed into the build tree by the io_gltf_validator_setup test) with no
// error and no warning: a humanoid's final-cut (check-watch's default action) with a box, a ball
// and a capsule; the writer tests' scene (a whole turn, a falling ball); a still scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "gltf_scenes.h"
#include "io/gltf_writer.h"
#include "node_script.h"
#include "script/actor.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

const std::filesystem::path kOut = std::filesystem::path(SHAKER_BINARY_DIR) / "tests/io/gltf";

using Validation = testing::NodeRun;

Validation run_validator(const std::string& path) {
  return testing::run_node_script(
      "gltf_validate.mjs",
      SHAKER_BINARY_DIR "/tests/io/gltf-validator/node_modules/gltf-validator " + path);
}

Validation validate(const GltfScene& scene, const std::string& name) {
  std::filesystem::create_directories(kOut);
  const std::string path = (kOut / (name + ".gltf")).string();
  write_gltf(scene, path);
  return run_validator(path);
}

// The value after `key` on the validator script's summary line.
int summary(const std::string& output, const std::string& key) {
  const size_t at = output.rfind("validator ");
  if (at == std::string::npos) return -1;
  std::istringstream in(output.substr(at));
  std::string word;
  while (in >> word) {
    if (word == key && in >> word) return std::stoi(word);
  }
  return -1;
}

void expect_clean(const Validation& v, int nodes, int channels) {
  ASSERT_EQ(v.status, 0) << v.output;
  ASSERT_NE(v.output.find("validator 2.0.0-dev.3.10 "), std::string::npos) << v.output;
  EXPECT_EQ(summary(v.output, "errors"), 0) << v.output;
  EXPECT_EQ(summary(v.output, "warnings"), 0) << v.output;
  // Not even a hint (an unused object, a degenerate triangle, a missing target).
  EXPECT_EQ(summary(v.output, "infos"), 0) << v.output;
  EXPECT_EQ(summary(v.output, "hints"), 0) << v.output;
  EXPECT_EQ(summary(v.output, "nodes"), nodes) << v.output;
  EXPECT_EQ(summary(v.output, "channels"), channels) << v.output;
}

TEST(GltfValidator, CheckWatchWithABoxABallAndACapsule) {
  motion::StyleLibrary styles(SHAKER_SOURCE_DIR "/styles", humanoid());
  const motion::EmptyWorld world;
  const script::ActorModel actor{"actor", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::perform(actor, state, {"check-watch", "default", {}}, styles, world);
  const script::FinalCut cut = script::solve_final_cut(actor, state);

  GltfScene scene;
  scene.characters.push_back({"hero", &humanoid(), Vec3(0.2, 0.4, 0.9), cut.clip->frames()});
  scene.solids.push_back(testing::static_box("crate"));
  scene.solids.push_back(testing::falling_ball("ball", 20, 30.0));
  GltfSolid capsule;
  capsule.name = "post";
  capsule.shape = {ShapeKind::kCapsule, Vec3(0.1, 1.2, 0.1), Vec3(0.0)};
  capsule.poses = {{Vec3(-0.5, 0.6, 1.5), identity_quat()}};
  scene.solids.push_back(capsule);
  ASSERT_GT(cut.clip->frames().frame_count, 30);
  // 21 bodyparts + 3 solids; 21 rotations + the root's translation + the ball's two.
  expect_clean(validate(scene, "check_watch"), humanoid().bodypart_count() + 3,
               humanoid().bodypart_count() + 1 + 2);
}

TEST(GltfValidator, TheWriterTestsScene) {
  expect_clean(validate(testing::three_object_scene(), "three_objects"),
               humanoid().bodypart_count() + 2, humanoid().bodypart_count() + 3);
}

TEST(GltfValidator, AStillScene) {
  GltfScene s{{testing::turning_humanoid("statue", 1, 30.0)}, {testing::static_box("plinth")}};
  expect_clean(validate(s, "still"), humanoid().bodypart_count() + 1, 0);
}

TEST(GltfValidator, TwoActorsOfOneModel) {
  GltfScene s{{testing::turning_humanoid("a", 10, 30.0), testing::turning_humanoid("b", 45, 60.0)},
              {}};
  s.characters[1].frames.start = 0.25;
  expect_clean(validate(s, "two_actors"), 2 * humanoid().bodypart_count(),
               2 * (humanoid().bodypart_count() + 1));
}

// The check above can fail: a node rotation of length 0.85 is an error the script reports.
TEST(GltfValidator, RefusesABrokenFile) {
  std::filesystem::create_directories(kOut);
  std::vector<OutputFile> files =
      gltf_output_files(testing::three_object_scene(), (kOut / "broken.gltf").string());
  std::string& json = files[0].bytes;
  const size_t at = json.find("\"rotation\": [0, 0, 0, 1]");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 24, "\"rotation\": [0, 0, 0.6, 0.6]");
  write_output_files(files);
  const Validation v = run_validator(files[0].path);
  EXPECT_NE(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("error ROTATION_NON_UNIT /nodes/0/rotation"), std::string::npos)
      << v.output;
  EXPECT_EQ(summary(v.output, "errors"), 1) << v.output;
}

}  // namespace
}  // namespace shaker

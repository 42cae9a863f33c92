// Every input the glTF export refuses, each with its message, before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.h"
#include "gltf_scenes.h"
#include "io/gltf_writer.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

using testing::three_object_scene;

// The message format_gltf throws after `edit` changes the three-object scene ("" if none).
std::string refusal(const std::function<void(GltfScene&)>& edit,
                    const std::string& bin = "scene.bin") {
  GltfScene s = three_object_scene();
  edit(s);
  try {
    format_gltf(s, bin);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

GltfCharacter& hero(GltfScene& s) { return s.characters[0]; }
GltfSolid& ball(GltfScene& s) { return s.solids[1]; }

TEST(GltfInvalid, TheTestSceneItselfIsFine) {
  EXPECT_EQ(refusal([](GltfScene&) {}), "");
}

TEST(GltfInvalid, Characters) {
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).model = nullptr; }),
            "character 'hero': no character model");
  EXPECT_EQ(refusal([](GltfScene& s) {
              hero(s).frames.frame_count = 0;
              hero(s).frames.root.clear();
              hero(s).frames.rotations.clear();
            }),
            "character 'hero': no frames");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.root.pop_back(); }),
            "character 'hero': 31 frames need 31 root translations and 651 rotations, found 30 "
            "and 651");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.rotations.push_back(Vec3(0.0)); }),
            "character 'hero': 31 frames need 31 root translations and 651 rotations, found 31 "
            "and 652");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.rotations[40].y = NAN; }),
            "character 'hero': a rotation is not finite");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.root[3].z = INFINITY; }),
            "character 'hero': the root translation must be finite and within 100000 m, found inf");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.root[3].x = -2e5; }),
            "character 'hero': the root translation must be finite and within 100000 m, found "
            "-200000");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.groups &= ~group_bit(kGroupHeadNeck); }),
            "character 'hero': the frames must define every group of the model 'humanoid'");
}

TEST(GltfInvalid, Timing) {
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.fps = 0.0; }),
            "character 'hero': fps must be in (0, 1000], found 0");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.fps = 5000.0; }),
            "character 'hero': fps must be in (0, 1000], found 5000");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.fps = NAN; }),
            "character 'hero': fps must be in (0, 1000], found nan");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.start = -0.5; }),
            "character 'hero': the start time must be in [0, 100000] s (glTF times are not "
            "negative), found -0.5");
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).frames.frame_count = kMaxGltfFrames + 1; }),
            "character 'hero': 1000001 frames, at most 1000000");
  // At 80000 s float32 times are 1/128 s apart: 1000 fps cannot be told apart.
  EXPECT_EQ(refusal([](GltfScene& s) {
              ball(s).start = 80000.0;
              ball(s).fps = 1000.0;
            }),
            "solid 'ball': frames 1/1000 s apart near 80000.0156 s are closer than float32 times "
            "can tell apart");
}

TEST(GltfInvalid, Solids) {
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).poses.clear(); }), "solid 'ball': no pose");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).poses[2].rotation = Quat(1.0, 0.1, 0.0, 0.0); }),
            "solid 'ball': a rotation is not a unit quaternion (length 1.00498756)");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).poses[2].rotation.w = NAN; }),
            "solid 'ball': a rotation is not a unit quaternion (length nan)");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).poses[1].translation.y = NAN; }),
            "solid 'ball': a translation must be finite and within 100000 m, found nan");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).shape.extent.x = 0.0; }),
            "solid 'ball': shape extents must be in (0, 1000] m, found 0");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).shape.extent.z = 1e7; }),
            "solid 'ball': shape extents must be in (0, 1000] m, found 10000000");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).shape.centre.x = NAN; }),
            "solid 'ball': the shape's centre must be finite and within 100000 m, found nan");
  EXPECT_EQ(refusal([](GltfScene& s) {
              ball(s).shape = {ShapeKind::kCapsule, Vec3(0.2, 0.1, 0.2), Vec3(0.0)};
            }),
            "solid 'ball': a capsule's extents are (diameter, length with both caps, diameter)");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).fps = -1.0; }),
            "solid 'ball': fps must be in (0, 1000], found -1");
}

TEST(GltfInvalid, Colours) {
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).colour.g = 1.5; }),
            "character 'hero': colour components must be in [0, 1], found 1.5");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).colour.b = NAN; }),
            "solid 'ball': colour components must be in [0, 1], found nan");
}

TEST(GltfInvalid, Names) {
  EXPECT_EQ(refusal([](GltfScene& s) { hero(s).name = ""; }), "a character has an empty name");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).name = "say \"hi\""; }),
            "a solid 'say \"hi\"': a name is printable ASCII without '\"' or '\\'");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).name = std::string(200, 'b'); }),
            "a solid '" + std::string(40, 'b') + "...': a name is at most 128 bytes");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).name = "crate"; }),
            "solid 'crate': the node name 'crate' is used twice");
  EXPECT_EQ(refusal([](GltfScene& s) { ball(s).name = "hero.Head"; }),
            "solid 'hero.Head': the node name 'hero.Head' is used twice");
  EXPECT_EQ(refusal([](GltfScene& s) { s.characters.push_back(s.characters[0]); }),
            "character 'hero': the node name 'hero.Waist' is used twice");
  EXPECT_EQ(refusal([](GltfScene&) {}, "my scene.bin"),
            "glTF export: the .bin's name 'my scene.bin' must be letters, digits, '.', '_' and '-' "
            "(it is the .gltf's buffer URI)");
}

TEST(GltfInvalid, Sizes) {
  EXPECT_EQ(refusal([](GltfScene& s) { s = {}; }),
            "glTF export: the scene has no character and no solid");
  EXPECT_EQ(refusal([](GltfScene& s) { s.solids.resize(kMaxGltfObjects); }),
            "glTF export: 4097 characters and solids, at most 4096");
  // 4000 still humanoids of one frame each: their meshes alone would pass 1 GiB.
  EXPECT_EQ(refusal([](GltfScene& s) {
              s.solids.clear();
              for (int i = 1; i < 4000; ++i) {
                s.characters.push_back(testing::turning_humanoid("h" + std::to_string(i), 1, 30));
              }
            }),
            "glTF export: the scene needs about 1313 MiB of buffer data, at most 1024");
}

TEST(GltfInvalid, OutputPaths) {
  const std::filesystem::path dir =
      std::filesystem::path(SHAKER_BINARY_DIR) / "tests/io/gltf_invalid_out";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto message = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message([&] { write_gltf(three_object_scene(), "scene.glb"); }),
            "glTF export: the output must be a FILE.gltf, found 'scene.glb'");
  EXPECT_EQ(message([&] { write_gltf(three_object_scene(), "out/.gltf"); }),
            "glTF export: the output must be a FILE.gltf, found 'out/.gltf'");
  EXPECT_EQ(message([&] { write_gltf(three_object_scene(), (dir / "my scene.gltf").string()); }),
            "glTF export: the .bin's name 'my scene.bin' must be letters, digits, '.', '_' and '-' "
            "(it is the .gltf's buffer URI)");
  GltfScene bad = three_object_scene();
  bad.characters[0].frames.fps = 0.0;
  EXPECT_EQ(message([&] { write_gltf(bad, (dir / "scene.gltf").string()); }),
            "character 'hero': fps must be in (0, 1000], found 0");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 0);
}

}  // namespace
}  // namespace shaker

// The glTF export read back: the JSON with nlohmann/json, the buffer through its accessors.
#include "io/gltf_writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "gltf_scenes.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

using nlohmann::json;
using testing::three_object_scene;

struct ReadBack {
  json doc;
  std::string bin;

  explicit ReadBack(const GltfFiles& f) : doc(json::parse(f.gltf)), bin(f.bin) {}

  int node(const std::string& name) const {
    for (size_t i = 0; i < doc["nodes"].size(); ++i)
      if (doc["nodes"][i]["name"] == name) return int(i);
    ADD_FAILURE() << "no node " << name;
    return -1;
  }
  // Element i of a float accessor, as the buffer holds it.
  std::vector<float> element(int accessor, int i) const {
    const json& a = doc["accessors"][accessor];
    const json& v = doc["bufferViews"][a["bufferView"].get<int>()];
    const int n = a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4;
    std::vector<float> out(static_cast<size_t>(n));
    std::memcpy(out.data(), bin.data() + v["byteOffset"].get<size_t>() + size_t(i * n) * 4,
                size_t(n) * 4);
    return out;
  }
  // The sampler output accessor of a node's channel ("translation" or "rotation"), or -1.
  const json* channel(int node, const std::string& path) const {
    for (const json& c : doc["animations"][0]["channels"])
      if (c["target"]["node"] == node && c["target"]["path"] == path)
        return &doc["animations"][0]["samplers"][c["sampler"].get<int>()];
    return nullptr;
  }
};

TEST(GltfWriter, NodesAreTheBodypartsThenTheSolids) {
  const ReadBack r(format_gltf(three_object_scene(), "scene.bin"));
  const CharacterModel& h = humanoid();
  ASSERT_EQ(r.doc["nodes"].size(), size_t(h.bodypart_count() + 2));
  EXPECT_EQ(r.doc["nodes"][0]["name"], "hero.Waist");
  EXPECT_EQ(r.doc["scenes"][0]["nodes"],
            json::array({0, h.bodypart_count(), h.bodypart_count() + 1}));
  // The hierarchy is the character's: every child lists its bodypart's parent.
  std::vector<int> parent(r.doc["nodes"].size(), -1);
  for (size_t i = 0; i < r.doc["nodes"].size(); ++i)
    for (const json& c : r.doc["nodes"][i].value("children", json::array())) parent[c] = int(i);
  for (int b = 0; b < h.bodypart_count(); ++b) {
    EXPECT_EQ(r.doc["nodes"][b]["name"], "hero." + h.bodypart(b).name);
    EXPECT_EQ(parent[b], h.bodypart(b).parent) << h.bodypart(b).name;
  }
  // Every node has its own mesh; a mesh's material is its owner's colour.
  EXPECT_EQ(r.doc["meshes"].size(), r.doc["nodes"].size());
  EXPECT_EQ(r.doc["materials"].size(), 3u);
  EXPECT_EQ(r.doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"],
            json::array({0.2, 0.4, 0.9, 1.0}));
  EXPECT_EQ(r.doc["meshes"][h.bodypart_count() + 1]["primitives"][0]["material"], 2);
  EXPECT_EQ(r.doc["asset"]["version"], "2.0");
}

TEST(GltfWriter, OffsetsAndFacingAreOurs) {
  const ReadBack r(format_gltf(three_object_scene(), "scene.bin"));
  // The left thigh at +X, the toes ahead along +Z: glTF's left and front are ours.
  EXPECT_EQ(r.doc["nodes"][r.node("hero.L_Thigh")]["translation"], json::array({0.09, -0.07, 0}));
  EXPECT_EQ(r.doc["nodes"][r.node("hero.L_Toes")]["translation"], json::array({0, -0.05, 0.14}));
  EXPECT_EQ(r.doc["nodes"][r.node("hero.Waist")]["translation"], json::array({0, 1, 0}));
  const json& crate = r.doc["nodes"][r.node("crate")];
  EXPECT_EQ(crate["translation"], json::array({1, 0.15, 2}));
  EXPECT_NEAR(crate["rotation"][1].get<double>(), std::sin(15.0 * kDegToRad), 1e-15);
  EXPECT_NEAR(crate["rotation"][3].get<double>(), std::cos(15.0 * kDegToRad), 1e-15);
}

TEST(GltfWriter, PositionBoundsAreTheShapesExtents) {
  const ReadBack r(format_gltf(three_object_scene(), "scene.bin"));
  const json& box = r.doc["meshes"][r.node("crate")]["primitives"][0];
  const json& pos = r.doc["accessors"][box["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(pos["count"], 24);
  EXPECT_EQ(pos["type"], "VEC3");
  EXPECT_EQ(pos["componentType"], 5126);
  EXPECT_EQ(pos["min"], json::array({double(-0.2f), double(-0.15f), double(-0.3f)}));
  EXPECT_EQ(pos["max"], json::array({double(0.2f), double(0.15f), double(0.3f)}));
  EXPECT_EQ(r.doc["accessors"][box["indices"].get<int>()]["count"], 36);
  EXPECT_EQ(r.doc["accessors"][box["indices"].get<int>()]["componentType"], 5123);
  // The Head: an ellipsoid 0.17 x 0.23 x 0.2 centred at (0, 0.09, 0.01) in its frame.
  const json& head = r.doc["meshes"][r.node("hero.Head")]["primitives"][0];
  const json& hp = r.doc["accessors"][head["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(hp["count"], 266);
  EXPECT_NEAR(hp["min"][1].get<double>(), 0.09 - 0.115, 1e-7);
  EXPECT_NEAR(hp["max"][2].get<double>(), 0.01 + 0.1, 1e-7);
  // Shapes repeat (the two hands): their meshes share one geometry.
  const json& lh = r.doc["meshes"][r.node("hero.L_Hand")]["primitives"][0];
  const json& rh = r.doc["meshes"][r.node("hero.R_Hand")]["primitives"][0];
  EXPECT_EQ(lh["attributes"], rh["attributes"]);
}

TEST(GltfWriter, TheRootMovesAsTheFramesSay) {
  const ReadBack r(format_gltf(three_object_scene(), "scene.bin"));
  const json& anim = r.doc["animations"];
  ASSERT_EQ(anim.size(), 1u);
  // 21 rotations and the root's translation for the hero, translation and rotation for the
  // ball; the crate stands still.
  EXPECT_EQ(anim[0]["channels"].size(), size_t(humanoid().bodypart_count() + 1 + 2));
  const int waist = r.node("hero.Waist");
  const json* t = r.channel(waist, "translation");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ((*t)["interpolation"], "LINEAR");
  const json& times = r.doc["accessors"][(*t)["input"].get<int>()];
  EXPECT_EQ(times["count"], 31);
  EXPECT_EQ(times["min"], json::array({0.0}));
  EXPECT_EQ(times["max"], json::array({1.0}));
  // Frame 15 at 0.5 s: the root half a metre along +Z.
  EXPECT_EQ(r.element((*t)["input"], 15), std::vector<float>({0.5f}));
  EXPECT_EQ(r.element((*t)["output"], 15), std::vector<float>({0.0f, 1.0f, 0.5f}));
  EXPECT_EQ(r.channel(r.node("hero.L_Thigh"), "translation"), nullptr);
  EXPECT_EQ(r.channel(r.node("crate"), "rotation"), nullptr);
  // The ball at frame 10 (1/3 s): y = 2 - 4.9 / 9.
  const json* ball = r.channel(r.node("ball"), "translation");
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(r.doc["accessors"][(*ball)["input"].get<int>()]["count"], 16);
  EXPECT_FLOAT_EQ(r.element((*ball)["output"], 10)[1], float(2.0 - 4.9 / 9.0));
}

TEST(GltfWriter, RotationsStayOnOneHemisphereThroughAWholeTurn) {
  const ReadBack r(format_gltf(three_object_scene(), "scene.bin"));
  const json* rot = r.channel(r.node("hero.Waist"), "rotation");
  ASSERT_NE(rot, nullptr);
  // The Waist turns 360 degrees about +Y: at 0.5 s it is half way, (0, 1, 0, 0) in x y z w.
  const std::vector<float> half = r.element((*rot)["output"], 15);
  EXPECT_NEAR(half[1], 1.0, 1e-7);
  EXPECT_NEAR(half[3], 0.0, 1e-7);
  for (int f = 1; f < 31; ++f) {
    const std::vector<float> a = r.element((*rot)["output"], f - 1),
                             b = r.element((*rot)["output"], f);
    EXPECT_GT(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.9) << f;
  }
  // So the last frame is -identity: the same rotation reached the long way round.
  EXPECT_NEAR(r.element((*rot)["output"], 30)[3], -1.0, 1e-7);
  // The elbow at 90 degrees about -X at the end.
  const json* elbow = r.channel(r.node("hero.L_Forearm"), "rotation");
  EXPECT_NEAR(r.element((*elbow)["output"], 30)[0], -std::sin(kPi / 4), 1e-7);
}

TEST(GltfWriter, BufferViewsAreAlignedAndInsideTheBuffer) {
  const GltfFiles f = format_gltf(three_object_scene(), "scene.bin");
  const ReadBack r(f);
  EXPECT_EQ(r.doc["buffers"][0]["uri"], "scene.bin");
  EXPECT_EQ(r.doc["buffers"][0]["byteLength"], f.bin.size());
  EXPECT_EQ(r.doc["bufferViews"].size(), r.doc["accessors"].size());
  for (const json& v : r.doc["bufferViews"]) {
    EXPECT_EQ(v["byteOffset"].get<size_t>() % 4, 0u);
    EXPECT_LE(v["byteOffset"].get<size_t>() + v["byteLength"].get<size_t>(), f.bin.size());
  }
}

TEST(GltfWriter, SameInputSameBytes) {
  const GltfFiles a = format_gltf(three_object_scene(), "scene.bin");
  const GltfFiles b = format_gltf(three_object_scene(), "scene.bin");
  EXPECT_EQ(a.gltf, b.gltf);
  EXPECT_EQ(a.bin, b.bin);
}

TEST(GltfWriter, AStillSceneHasNoAnimation) {
  GltfScene s{{testing::turning_humanoid("statue", 1, 30.0)}, {testing::static_box("plinth")}};
  const ReadBack r(format_gltf(s, "still.bin"));
  EXPECT_FALSE(r.doc.contains("animations"));
  EXPECT_EQ(r.doc["nodes"].size(), size_t(humanoid().bodypart_count() + 1));
}

TEST(GltfWriter, WritesBothFilesOrNothing) {
  const std::filesystem::path dir =
      std::filesystem::path(SHAKER_BINARY_DIR) / "tests/io/gltf_writer_out";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_gltf(three_object_scene(), (dir / "scene.gltf").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.gltf"));
  EXPECT_GT(std::filesystem::file_size(dir / "scene.bin"), 100000u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);
  // A folder that is not there is made (every command's rule for --out).
  write_gltf(three_object_scene(), (dir / "made/scene.gltf").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "made/scene.bin"));
  std::filesystem::remove_all(dir / "made");
  // One that cannot be (a regular file where the folder would go): an error naming it, nothing
  // written.
  std::ofstream((dir / "file").string()) << "x";
  const std::string blocked = (dir / "file/sub/scene.gltf").string();
  try {
    write_gltf(three_object_scene(), blocked);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("cannot create the folder '"), 0u) << e.what();
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 3);
}

}  // namespace
}  // namespace shaker

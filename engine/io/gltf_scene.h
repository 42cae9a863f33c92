// What the glTF export takes: plain data, independent of the scene module, so that `shaker act`
// and `shaker run` hand it the same thing. Characters are a model with their sampled final-cut
// (the frames io/bvh_writer.h takes); solids (props and rigid bodies) are a shape with one pose
// (static) or a pose per frame. Everything is in the world frame: metres, seconds, +Y up, actors
// facing +Z, left +X — glTF's own convention, so nothing is converted.
#pragma once

#include <string>
#include <vector>

#include "clip/sampled_primitive.h"
#include "core/math.h"
#include "skeleton/character_model.h"
#include "skeleton/shape.h"

namespace shaker {

struct GltfCharacter {
  std::string name;                       // node names are "<name>.<bodypart>"
  const CharacterModel* model = nullptr;  // not owned; must outlive the call
  Vec3 colour{0.8, 0.5, 0.3};             // linear RGB, each in [0, 1]
  SampledFrames frames;                   // every group of the model, at least one frame
};

// A box, sphere (an ellipsoid with equal extents), ellipsoid or capsule; its node's frame is the
// shape's frame, so `shape.centre` offsets the solid from its pose.
struct GltfSolid {
  std::string name;
  Shape shape;
  Vec3 colour{0.55, 0.55, 0.6};
  double fps = 30.0;             // when animated
  double start = 0.0;            // time of poses[0], seconds
  std::vector<Transform> poses;  // one: static; more: one per frame from `start` at `fps`
};

struct GltfScene {
  std::vector<GltfCharacter> characters;
  std::vector<GltfSolid> solids;
};

// Limits that keep the output within what tools load and float32 carries.
inline constexpr size_t kMaxGltfNameBytes = 128;
inline constexpr size_t kMaxGltfObjects = 4096;  // characters + solids
inline constexpr int kMaxGltfFrames = 1000000;   // per character or solid
inline constexpr double kMaxGltfFps = 1000.0;
inline constexpr double kMaxGltfCoordinate = 1e5;  // |x|, |y|, |z| of any position, metres
inline constexpr double kMaxGltfExtent = 1000.0;   // a shape's extent, metres
inline constexpr size_t kMaxGltfBinBytes = size_t(1) << 30;

// The node name of a character's bodypart.
std::string gltf_node_name(const GltfCharacter& character, int bodypart);

// Throws shaker::Error naming the character or solid and what is wrong (null model, no frames,
// mismatched counts, non-finite or absurd values, duplicate names, frame times float32 cannot
// tell apart, output over kMaxGltfBinBytes) before any work is done.
void validate_gltf_scene(const GltfScene& scene);

}  // namespace shaker

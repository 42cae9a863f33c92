// The glTF animation of a scene: one sampled track per animated node (a character's root:
// translation and rotation; its other bodyparts: rotation, their offsets being fixed; an
// animated solid: both), LINEAR, times in seconds. Rotations are made continuous in time (each
// frame's quaternion on the hemisphere of the previous one), so a viewer's slerp between two
// frames takes the short way, as the engine's resampling does.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "io/gltf_buffer.h"
#include "io/gltf_scene.h"

namespace shaker::gltf {

struct NodeTrack {
  int node = 0;
  double fps = 30.0;
  double start = 0.0;
  int frames = 0;
  std::vector<float> translations;  // x y z per frame; empty when the node does not translate
  std::vector<float> rotations;     // x y z w per frame (glTF's order)
};

// A character's tracks, its bodypart b being node first_node + b; none for a single frame.
std::vector<NodeTrack> character_tracks(const GltfCharacter& character, int first_node);
// An animated solid's track; none (an empty vector) for a static one.
std::vector<NodeTrack> solid_tracks(const GltfSolid& solid, int node);

// Bodypart b's rotation at the first frame, as its track starts (w >= 0): the node's own.
Quat initial_rotation(const GltfCharacter& character, int bodypart);

// Adds the tracks' data to the buffer (tracks with the same timing share one time accessor) and
// returns the "animations" member of the JSON (one animation named `name`), or "" with no track.
std::string animations_json(std::span<const NodeTrack> tracks, const std::string& name,
                            BufferBuilder& buffer);

}  // namespace shaker::gltf

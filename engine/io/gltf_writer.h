// glTF 2.0 export of an animated scene (docs/gltf-export.md): a .gltf (JSON) and its .bin.
// A node per bodypart, nested as the character's hierarchy (the root a node of the scene), and
// a node per solid, each with its shape as a triangle mesh (io/gltf_shape_mesh.h) and a material
// of its character's or solid's colour; one animation with a channel per animated node
// (io/gltf_animation.h). A node's own translation and rotation are its first frame's, so tools
// that do not play animations show the scene as it starts. Same input, identical bytes.
#pragma once

#include <string>
#include <vector>

#include "io/gltf_scene.h"
#include "io/output_files.h"

namespace shaker {

struct GltfFiles {
  std::string gltf;  // the JSON text
  std::string bin;   // the buffer it refers to
};

// Validates the scene first (validate_gltf_scene). `bin_uri` is the .bin's file name as the
// .gltf refers to it: letters, digits, '.', '_' and '-' only.
GltfFiles format_gltf(const GltfScene& scene, const std::string& bin_uri);

// PATH (ending in ".gltf") and the .bin beside it with the same stem, for a caller that writes
// them with its other outputs in one write_output_files.
std::vector<OutputFile> gltf_output_files(const GltfScene& scene, const std::string& gltf_path);

// Writes PATH and its .bin all or nothing (io/output_files.h). Throws shaker::Error.
void write_gltf(const GltfScene& scene, const std::string& gltf_path);

}  // namespace shaker

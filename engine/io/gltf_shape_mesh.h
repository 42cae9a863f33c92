// The triangle mesh of a solid shape (skeleton/shape.h) in its bodypart's frame, as the glTF
// export writes it: the shape's true size and centre baked into the vertices (no node scale, so
// a node is exactly its bodypart), outward unit normals, triangles counter-clockwise seen from
// outside (glTF's front faces), no degenerate triangles. Ellipsoids are latitude-longitude
// spheres scaled per axis (normals by the inverse transpose); a capsule is the same sphere cut
// at its equator with a cylinder between the halves; a box has flat faces.
#pragma once

#include <cstdint>
#include <vector>

#include "skeleton/shape.h"

namespace shaker::gltf {

inline constexpr int kSphereSlices = 24;  // around Y
inline constexpr int kSphereStacks = 12;  // pole to pole (even, so a capsule cuts at a ring)

struct ShapeMesh {
  std::vector<float> positions;   // x, y, z per vertex
  std::vector<float> normals;     // x, y, z per vertex, unit length
  std::vector<uint16_t> indices;  // three per triangle

  int vertex_count() const { return int(positions.size() / 3); }
};

ShapeMesh make_shape_mesh(const Shape& shape);

}  // namespace shaker::gltf

// The unit meshes every shape is drawn from by instancing: spheres of radius 1 (scaled into
// ellipsoids, sphere_mesh.h), a cube spanning [-1, 1]^3 (flat faces) and an open cylinder of
// radius 1 along Y from -1 to 1 (a capsule is a cylinder plus two spheres).
#pragma once

#include <cstdint>
#include <vector>

namespace shaker::render {

struct Vertex {
  float position[3];
  float normal[3];
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint16_t> indices;
};

Mesh make_cube();
Mesh make_cylinder(int slices);

}  // namespace shaker::render

// The unit meshes every shape is drawn from by instancing: a sphere of radius 1 (scaled into an
// ellipsoid, its normals smooth), a cube spanning [-1, 1]^3 (flat faces) and an open cylinder of
// radius 1 along Y from -1 to 1 (a capsule is a cylinder plus two spheres). Triangle count is
// what lavapipe pays for, so the sphere is as coarse as still looks round at 1280x720.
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

// slices around Y (>= 3), stacks from pole to pole (>= 2).
Mesh make_sphere(int slices, int stacks);
// The icosahedron inscribed in the unit sphere, two vertices on the Y poles: 20 triangles whose
// silhouette strays 0.15 radii at most, less than the 36 of make_sphere(6, 4) (0.18 on its
// slanted edges), so the coarsest level costs little more than half.
Mesh make_icosahedron();
Mesh make_cube();
Mesh make_cylinder(int slices);

}  // namespace shaker::render

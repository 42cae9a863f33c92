// Unit spheres for the levels of detail of ellipsoids. Triangle count is what lavapipe pays for,
// and what shows is the silhouette: these are the meshes with the fewest triangles for a given
// silhouette error, geodesic spheres (the icosahedron with each face cut into frequency^2
// triangles, 20 f^2 in all) and the pentakis dodecahedron (60) between the first two, rather
// than latitude-longitude spheres, which crowd triangles at the poles (8x5 slices and stacks
// strays 0.12 radii with 64 triangles, the pentakis dodecahedron 0.066 with 60).
#pragma once

#include "render/mesh.h"

namespace shaker::render {

// Frequency >= 1 (1: the icosahedron). Faces on the Y poles; normals smooth.
Mesh make_geodesic_sphere(int frequency);
// The pentakis dodecahedron: each icosahedron vertex joined to the centres of its five faces.
Mesh make_pentakis_sphere();

// The largest distance, in radii, between the unit sphere and the mesh's edges (at an edge's
// middle): how far the silhouette strays inward.
double silhouette_error(const Mesh& m);

}  // namespace shaker::render

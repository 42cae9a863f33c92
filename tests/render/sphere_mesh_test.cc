// Sphere meshes for the levels of detail: closed, wound outward, on the unit sphere, with the
// triangle counts and silhouette errors the levels' thresholds rely on.
#include "render/sphere_mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "core/error.h"
#include "render/instances.h"

namespace shaker::render {
namespace {

// Every directed edge appears once and its reverse once: closed and consistently wound.
void expect_closed_and_outward(const Mesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) ++edges[{m.indices[t + e], m.indices[t + (e + 1) % 3]}];
    const float* a = m.vertices[m.indices[t]].position;
    const float* b = m.vertices[m.indices[t + 1]].position;
    const float* c = m.vertices[m.indices[t + 2]].position;
    const glm::vec3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]), pc(c[0], c[1], c[2]);
    EXPECT_GT(glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc), 0.0f) << "triangle " << t / 3;
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v.position[0], v.position[1], v.position[2])), 1.0f, 1e-6f);
  }
}

TEST(SphereMesh, GeodesicSpheres) {
  for (int f : {1, 2, 3, 4, 6, 8}) {
    const Mesh m = make_geodesic_sphere(f);
    EXPECT_EQ(m.indices.size(), size_t(3 * 20 * f * f)) << f;
    EXPECT_EQ(m.vertices.size(), size_t(10 * f * f + 2)) << f;
    expect_closed_and_outward(m);
  }
  EXPECT_NEAR(silhouette_error(make_geodesic_sphere(1)), 0.1493, 1e-3);
  EXPECT_NEAR(silhouette_error(make_geodesic_sphere(2)), 0.0489, 1e-3);
}

TEST(SphereMesh, PentakisDodecahedron) {
  const Mesh m = make_pentakis_sphere();
  EXPECT_EQ(m.indices.size(), 3u * 60u);
  EXPECT_EQ(m.vertices.size(), 32u);
  expect_closed_and_outward(m);
  EXPECT_NEAR(silhouette_error(m), 0.0658, 1e-3);
}

TEST(SphereMesh, LevelsStayWithinOneAndAHalfPixels) {
  double previous = 0.0;
  for (int l = 0; l + 1 < kSphereLodCount; ++l) {
    const SphereLod& lod = kSphereLods[l];
    const Mesh m =
        lod.frequency == 0 ? make_pentakis_sphere() : make_geodesic_sphere(lod.frequency);
    EXPECT_LE(silhouette_error(m) * lod.max_radius_px, 1.5) << "level " << l;
    EXPECT_GT(lod.max_radius_px, previous);
    previous = lod.max_radius_px;
  }
}

TEST(SphereMesh, RejectsBadFrequency) {
  EXPECT_THROW(make_geodesic_sphere(0), Error);
  EXPECT_THROW(make_geodesic_sphere(41), Error);
}

}  // namespace
}  // namespace shaker::render

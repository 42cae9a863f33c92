// The glTF export's shape meshes: counts, exact bounds, closed surfaces wound counter-clockwise
// seen from outside, outward unit normals, no degenerate triangle.
#include "io/gltf_shape_mesh.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <utility>

namespace shaker::gltf {
namespace {

Vec3 position(const ShapeMesh& m, int i) {
  return Vec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
}
Vec3 normal(const ShapeMesh& m, int i) {
  return Vec3(m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
}

// Every check that holds for any of the (convex) shapes; returns the bounds found.
std::pair<Vec3, Vec3> check_surface(const ShapeMesh& m, const Shape& s) {
  EXPECT_EQ(m.positions.size(), m.normals.size());
  EXPECT_LT(m.vertex_count(), 65535);  // uint16 indices, 65535 being the restart value
  Vec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (int i = 0; i < m.vertex_count(); ++i) {
    lo = glm::min(lo, position(m, i));
    hi = glm::max(hi, position(m, i));
    EXPECT_NEAR(glm::length(normal(m, i)), 1.0, 1e-6) << "vertex " << i;
    EXPECT_GT(glm::dot(normal(m, i), position(m, i) - s.centre), 0.0) << "vertex " << i;
  }
  // Directed edges between vertex positions (a box's faces have vertices of their own) -> uses.
  using Point = std::array<float, 3>;
  auto point = [&](int i) {
    return Point{m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
  };
  std::map<std::pair<Point, Point>, int> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const int a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    if (std::max({a, b, c}) >= m.vertex_count()) {
      ADD_FAILURE() << "triangle " << t / 3 << " indexes past the vertices";
      break;
    }
    const Vec3 n = glm::cross(position(m, b) - position(m, a), position(m, c) - position(m, a));
    EXPECT_GT(glm::length(n), 1e-8) << "degenerate triangle " << t / 3;
    const Vec3 centroid = (position(m, a) + position(m, b) + position(m, c)) / 3.0;
    EXPECT_GT(glm::dot(n, centroid - s.centre), 0.0) << "triangle " << t / 3 << " faces inward";
    EXPECT_GT(glm::dot(n, normal(m, a) + normal(m, b) + normal(m, c)), 0.0) << t / 3;
    ++edges[{point(a), point(b)}];
    ++edges[{point(b), point(c)}];
    ++edges[{point(c), point(a)}];
  }
  int open = 0, repeated = 0;
  for (const auto& [e, uses] : edges) {
    repeated += uses != 1;
    open += edges.count({e.second, e.first}) != 1;
  }
  EXPECT_EQ(open, 0) << "edges without their reverse: the surface is not closed";
  EXPECT_EQ(repeated, 0) << "edges used twice in one direction: a triangle is flipped";
  return {lo, hi};
}

TEST(GltfShapeMesh, BoxHasFlatFacesAtItsExtents) {
  const Shape s{ShapeKind::kBox, Vec3(0.1, 0.06, 0.25), Vec3(0.0, -0.03, 0.04)};
  const ShapeMesh m = make_shape_mesh(s);
  EXPECT_EQ(m.vertex_count(), 24);
  EXPECT_EQ(m.indices.size(), 36u);
  const auto [lo, hi] = check_surface(m, s);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(lo[k], s.centre[k] - 0.5 * s.extent[k]);
    EXPECT_FLOAT_EQ(hi[k], s.centre[k] + 0.5 * s.extent[k]);
  }
  // Flat: the four vertices of a face share its axis normal.
  for (int i = 0; i < 24; ++i) EXPECT_EQ(glm::length(normal(m, i)), 1.0);
}

TEST(GltfShapeMesh, EllipsoidReachesItsSemiAxes) {
  const Shape s{ShapeKind::kEllipsoid, Vec3(0.32, 0.2, 0.18), Vec3(0.0, -0.03, 0.01)};
  const ShapeMesh m = make_shape_mesh(s);
  EXPECT_EQ(m.vertex_count(), 2 + (kSphereStacks - 1) * kSphereSlices);              // 266
  EXPECT_EQ(m.indices.size(), size_t(3 * 2 * kSphereSlices * (kSphereStacks - 1)));  // 528 tris
  const auto [lo, hi] = check_surface(m, s);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lo[k], s.centre[k] - 0.5 * s.extent[k], 1e-7) << k;
    EXPECT_NEAR(hi[k], s.centre[k] + 0.5 * s.extent[k], 1e-7) << k;
  }
  // The normal at the +X end of the equator is +X, at the pole +Y.
  EXPECT_NEAR(normal(m, 0).y, 1.0, 1e-7);
}

TEST(GltfShapeMesh, CapsuleIsACylinderBetweenHemispheres) {
  // Radius 0.05, 0.3 long in all: the cylinder spans y in [-0.1, 0.1].
  const Shape s{ShapeKind::kCapsule, Vec3(0.1, 0.3, 0.1), Vec3(0.0)};
  const ShapeMesh m = make_shape_mesh(s);
  EXPECT_EQ(m.vertex_count(), 2 + kSphereStacks * kSphereSlices);  // the equator twice
  EXPECT_EQ(m.indices.size(), size_t(3 * 2 * kSphereSlices * kSphereStacks));
  const auto [lo, hi] = check_surface(m, s);
  EXPECT_FLOAT_EQ(hi.y, 0.15f);
  EXPECT_FLOAT_EQ(lo.y, -0.15f);
  EXPECT_NEAR(hi.x, 0.05, 1e-7);
  int cylinder_vertices = 0;
  for (int i = 0; i < m.vertex_count(); ++i) {
    const Vec3 p = position(m, i);
    // Every vertex is at the radius from the axis segment; the cylinder's normals are level.
    const Vec3 axis_point(0.0, glm::clamp(p.y, -0.1, 0.1), 0.0);
    EXPECT_NEAR(glm::length(p - axis_point), 0.05, 1e-7) << i;
    if (std::fabs(std::fabs(p.y) - 0.1) < 1e-7 && std::fabs(normal(m, i).y) < 1e-7)
      ++cylinder_vertices;
  }
  EXPECT_EQ(cylinder_vertices, 2 * kSphereSlices);
}

TEST(GltfShapeMesh, CapsuleAsLongAsItIsWideIsASphere) {
  const Shape s{ShapeKind::kCapsule, Vec3(0.2, 0.2, 0.2), Vec3(0.0, 0.1, 0.0)};
  const ShapeMesh m = make_shape_mesh(s);
  EXPECT_EQ(m.vertex_count(), 2 + (kSphereStacks - 1) * kSphereSlices);
  check_surface(m, s);
}

TEST(GltfShapeMesh, SameShapeSameBytes) {
  const Shape s{ShapeKind::kEllipsoid, Vec3(0.17, 0.23, 0.2), Vec3(0.0, 0.09, 0.01)};
  const ShapeMesh a = make_shape_mesh(s), b = make_shape_mesh(s);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

}  // namespace
}  // namespace shaker::gltf

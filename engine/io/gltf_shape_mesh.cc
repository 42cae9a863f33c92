#include "io/gltf_shape_mesh.h"

#include <cmath>

#include "core/math.h"

namespace shaker::gltf {

namespace {

void add_vertex(ShapeMesh& m, const Vec3& p, const Vec3& n) {
  const Vec3 u = glm::normalize(n);
  m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
  m.normals.insert(m.normals.end(), {float(u.x), float(u.y), float(u.z)});
}

void add_triangle(ShapeMesh& m, int a, int b, int c) {
  m.indices.insert(m.indices.end(), {uint16_t(a), uint16_t(b), uint16_t(c)});
}

ShapeMesh box_mesh(const Shape& s) {
  ShapeMesh m;
  const Vec3 half = 0.5 * s.extent;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      // Tangents t1 x t2 = n, so corners in (t1, t2) order (-,-) (+,-) (+,+) (-,+) wind
      // counter-clockwise seen from outside.
      Vec3 n(0.0), t1(0.0), t2(0.0);
      n[axis] = sign;
      t1[(axis + 1) % 3] = 1.0;
      t2[(axis + 2) % 3] = sign;
      const int base = m.vertex_count();
      const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corner) add_vertex(m, s.centre + half * (n + c[0] * t1 + c[1] * t2), n);
      add_triangle(m, base, base + 1, base + 2);
      add_triangle(m, base, base + 2, base + 3);
    }
  }
  return m;
}

// A unit direction on the sphere: polar angle from +Y by `stack`, azimuth from +Z towards +X.
Vec3 sphere_direction(int stack, int slice) {
  const double theta = kPi * stack / kSphereStacks, phi = 2.0 * kPi * slice / kSphereSlices;
  return Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
}

// Latitude-longitude rings from pole to pole, one vertex per pole. An ellipsoid scales the unit
// sphere by the semi-axes; a capsule keeps it round (radius) and moves the upper half up and
// the lower half down by half the cylinder's length, its equator ring written once per half.
ShapeMesh round_mesh(const Shape& s) {
  ShapeMesh m;
  const bool capsule = s.kind == ShapeKind::kCapsule;
  const double radius = 0.5 * s.extent.x;
  const double cylinder = capsule ? std::max(0.0, 0.5 * s.extent.y - radius) : 0.0;
  const Vec3 scale = capsule ? Vec3(radius) : 0.5 * s.extent;
  auto vertex = [&](const Vec3& u, double lift) {
    add_vertex(m, s.centre + scale * u + Vec3(0.0, lift, 0.0), u / scale);
  };
  vertex(Vec3(0, 1, 0), cylinder);
  std::vector<int> ring_start;  // the first vertex of each ring, top to bottom
  for (int i = 1; i < kSphereStacks; ++i) {
    const bool equator = 2 * i == kSphereStacks;
    const int copies = equator && cylinder > 0.0 ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
      const double lift = (2 * i < kSphereStacks || (equator && c == 0)) ? cylinder : -cylinder;
      ring_start.push_back(m.vertex_count());
      for (int j = 0; j < kSphereSlices; ++j) vertex(sphere_direction(i, j), lift);
    }
  }
  vertex(Vec3(0, -1, 0), -cylinder);
  const int bottom = m.vertex_count() - 1;
  auto at = [&](int ring, int j) { return ring_start[ring] + j % kSphereSlices; };
  for (int j = 0; j < kSphereSlices; ++j) add_triangle(m, 0, at(0, j), at(0, j + 1));
  for (size_t r = 0; r + 1 < ring_start.size(); ++r) {
    for (int j = 0; j < kSphereSlices; ++j) {
      add_triangle(m, at(r, j + 1), at(r, j), at(r + 1, j));
      add_triangle(m, at(r, j + 1), at(r + 1, j), at(r + 1, j + 1));
    }
  }
  const int last = int(ring_start.size()) - 1;
  for (int j = 0; j < kSphereSlices; ++j) add_triangle(m, bottom, at(last, j + 1), at(last, j));
  return m;
}

}  // namespace

ShapeMesh make_shape_mesh(const Shape& shape) {
  return shape.kind == ShapeKind::kBox ? box_mesh(shape) : round_mesh(shape);
}

}  // namespace shaker::gltf

#include "render/sphere_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "core/error.h"
#include "core/math.h"

namespace shaker::render {

namespace {

struct Polyhedron {
  std::vector<Vec3> points;  // on the unit sphere
  std::vector<std::array<int, 3>> faces;
};

// The icosahedron turned so that faces, not vertices, sit on the Y poles: an ellipsoid long
// along Y (a limb) then ends in a blunt cap rather than a point.
Polyhedron icosahedron() {
  Polyhedron p;
  const double ring = 1.0 / std::sqrt(5.0), r = std::sqrt(1.0 - ring * ring), step = 0.4 * kPi;
  p.points = {Vec3(0, 1, 0), Vec3(0, -1, 0)};
  for (int k = 0; k < 5; ++k)
    p.points.emplace_back(r * std::sin(k * step), ring, r * std::cos(k * step));
  for (int k = 0; k < 5; ++k) {
    p.points.emplace_back(r * std::sin((k + 0.5) * step), -ring, r * std::cos((k + 0.5) * step));
  }
  for (int k = 0; k < 5; ++k) {
    const int u0 = 2 + k, u1 = 2 + (k + 1) % 5, l0 = 7 + k, l1 = 7 + (k + 1) % 5;
    p.faces.push_back({0, u0, u1});
    p.faces.push_back({u0, l0, u1});
    p.faces.push_back({u1, l0, l1});
    p.faces.push_back({1, l0, l1});
  }
  // Built with vertices on the poles (two rings of five at y = +-1/sqrt(5) between), then turned
  // so that the first face's centre goes to +Y (the opposite face's to -Y).
  const Vec3 c = glm::normalize(p.points[0] + p.points[2] + p.points[3]), y(0, 1, 0);
  const Quat turn = axis_angle(glm::normalize(glm::cross(c, y)), std::acos(glm::dot(c, y)));
  for (Vec3& q : p.points) q = turn * q;
  return p;
}

// Vertices shared between faces are merged by position (rounded), triangles wound
// counter-clockwise seen from outside whatever order they come in.
class MeshBuilder {
 public:
  int vertex(const Vec3& p) {
    const Vec3 u = glm::normalize(p);
    const auto key =
        std::make_tuple(std::lround(u.x * 1e6), std::lround(u.y * 1e6), std::lround(u.z * 1e6));
    auto [it, added] = index_.emplace(key, int(mesh_.vertices.size()));
    if (added) {
      const float x = float(u.x), y = float(u.y), z = float(u.z);
      mesh_.vertices.push_back({{x, y, z}, {x, y, z}});
      points_.push_back(u);
    }
    return it->second;
  }
  void triangle(int a, int b, int c) {
    const Vec3 &pa = points_[a], &pb = points_[b], &pc = points_[c];
    if (glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc) < 0.0) std::swap(b, c);
    mesh_.indices.insert(mesh_.indices.end(), {uint16_t(a), uint16_t(b), uint16_t(c)});
  }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
  std::vector<Vec3> points_;
  std::map<std::tuple<long, long, long>, int> index_;
};

}  // namespace

Mesh make_geodesic_sphere(int frequency) {
  // 10 f^2 + 2 vertices must fit the 16-bit indices.
  if (frequency < 1 || frequency > 40) {
    throw Error("make_geodesic_sphere: frequency must lie in 1..40, found " +
                std::to_string(frequency));
  }
  const Polyhedron ico = icosahedron();
  MeshBuilder b;
  const int f = frequency;
  for (const auto& face : ico.faces) {
    const Vec3 &a = ico.points[face[0]], &u = ico.points[face[1]] - a, &v = ico.points[face[2]] - a;
    auto at = [&](int i, int j) { return b.vertex(a + (double(i) / f) * u + (double(j) / f) * v); };
    for (int i = 0; i < f; ++i) {
      for (int j = 0; i + j < f; ++j) {
        b.triangle(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < f) b.triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return b.take();
}

Mesh make_pentakis_sphere() {
  const Polyhedron ico = icosahedron();
  MeshBuilder b;
  for (size_t i = 0; i < ico.points.size(); ++i) b.vertex(ico.points[i]);
  // Each icosahedron edge (two faces meet there) gives a triangle from each of its ends to the
  // two faces' centres.
  for (size_t f = 0; f < ico.faces.size(); ++f) {
    for (size_t g = f + 1; g < ico.faces.size(); ++g) {
      std::vector<int> shared;
      for (int x : ico.faces[f]) {
        if (std::count(ico.faces[g].begin(), ico.faces[g].end(), x)) shared.push_back(x);
      }
      if (shared.size() != 2) continue;
      auto centre = [&](size_t k) {
        const auto& t = ico.faces[k];
        return b.vertex(ico.points[t[0]] + ico.points[t[1]] + ico.points[t[2]]);
      };
      const int cf = centre(f), cg = centre(g);
      b.triangle(shared[0], cf, cg);
      b.triangle(shared[1], cf, cg);
    }
  }
  return b.take();
}

double silhouette_error(const Mesh& m) {
  double worst = 0.0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const float* p = m.vertices[m.indices[t + e]].position;
      const float* q = m.vertices[m.indices[t + (e + 1) % 3]].position;
      const Vec3 mid = 0.5 * (Vec3(p[0], p[1], p[2]) + Vec3(q[0], q[1], q[2]));
      worst = std::max(worst, 1.0 - glm::length(mid));
    }
  }
  return worst;
}

}  // namespace shaker::render

#include "render/mesh.h"

#include <cmath>
#include <utility>

#include "core/error.h"
#include "core/math.h"

namespace shaker::render {

Mesh make_sphere(int slices, int stacks) {
  if (slices < 3 || stacks < 2) throw Error("make_sphere: needs slices >= 3 and stacks >= 2");
  Mesh m;
  for (int j = 0; j <= stacks; ++j) {
    const double phi = kPi * j / stacks;  // from the +Y pole
    for (int i = 0; i <= slices; ++i) {
      const double theta = 2.0 * kPi * i / slices;
      const float x = float(std::sin(phi) * std::sin(theta));
      const float y = float(std::cos(phi));
      const float z = float(std::sin(phi) * std::cos(theta));
      m.vertices.push_back({{x, y, z}, {x, y, z}});
    }
  }
  const int row = slices + 1;
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const uint16_t a = uint16_t(j * row + i), b = uint16_t(a + row);
      // Counter-clockwise seen from outside; the pole rows would give degenerate triangles.
      if (j != 0) m.indices.insert(m.indices.end(), {a, b, uint16_t(a + 1)});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {uint16_t(a + 1), b, uint16_t(b + 1)});
    }
  }
  return m;
}

Mesh make_icosahedron() {
  Mesh m;
  auto add = [&](double y, double theta) {
    const double r = std::sqrt(1.0 - y * y);
    const float x = float(r * std::sin(theta)), z = float(r * std::cos(theta));
    m.vertices.push_back({{x, float(y), z}, {x, float(y), z}});
  };
  // The poles, then two rings of five at y = +-1/sqrt(5), the lower turned by half a step.
  const double ring = 1.0 / std::sqrt(5.0), step = 2.0 * kPi / 5.0;
  add(1.0, 0.0);
  add(-1.0, 0.0);
  for (int k = 0; k < 5; ++k) add(ring, k * step);
  for (int k = 0; k < 5; ++k) add(-ring, (k + 0.5) * step);
  auto tri = [&](int a, int b, int c) {
    // Counter-clockwise seen from outside, whichever order the caller gave.
    const Vec3 pa(m.vertices[a].position[0], m.vertices[a].position[1], m.vertices[a].position[2]);
    const Vec3 pb(m.vertices[b].position[0], m.vertices[b].position[1], m.vertices[b].position[2]);
    const Vec3 pc(m.vertices[c].position[0], m.vertices[c].position[1], m.vertices[c].position[2]);
    if (glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc) < 0.0) std::swap(b, c);
    m.indices.insert(m.indices.end(), {uint16_t(a), uint16_t(b), uint16_t(c)});
  };
  for (int k = 0; k < 5; ++k) {
    const int u0 = 2 + k, u1 = 2 + (k + 1) % 5, l0 = 7 + k, l1 = 7 + (k + 1) % 5;
    tri(0, u0, u1);
    tri(u0, l0, u1);
    tri(u1, l0, l1);
    tri(1, l0, l1);
  }
  return m;
}

Mesh make_cube() {
  Mesh m;
  // For each axis and sign: the face's normal and two in-plane axes with u x v = normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      float n[3] = {0, 0, 0};
      n[axis] = float(sign);
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      const uint16_t base = uint16_t(m.vertices.size());
      for (int k = 0; k < 4; ++k) {
        const float u = (k == 1 || k == 2) ? 1.0f : -1.0f;
        const float v = (k >= 2) ? 1.0f : -1.0f;
        Vertex vx{{0, 0, 0}, {n[0], n[1], n[2]}};
        vx.position[axis] = float(sign);
        vx.position[ua] = u;
        vx.position[va] = v * float(sign);
        m.vertices.push_back(vx);
      }
      m.indices.insert(m.indices.end(), {base, uint16_t(base + 1), uint16_t(base + 2), base,
                                         uint16_t(base + 2), uint16_t(base + 3)});
    }
  }
  return m;
}

Mesh make_cylinder(int slices) {
  if (slices < 3) throw Error("make_cylinder: needs slices >= 3");
  Mesh m;
  for (int i = 0; i <= slices; ++i) {
    const double theta = 2.0 * kPi * i / slices;
    const float x = float(std::sin(theta)), z = float(std::cos(theta));
    m.vertices.push_back({{x, 1.0f, z}, {x, 0.0f, z}});
    m.vertices.push_back({{x, -1.0f, z}, {x, 0.0f, z}});
  }
  for (int i = 0; i < slices; ++i) {
    const uint16_t a = uint16_t(2 * i);
    m.indices.insert(m.indices.end(),
                     {a, uint16_t(a + 1), uint16_t(a + 3), a, uint16_t(a + 3), uint16_t(a + 2)});
  }
  return m;
}

}  // namespace shaker::render

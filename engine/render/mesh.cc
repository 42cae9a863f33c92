#include "render/mesh.h"

#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace shaker::render {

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

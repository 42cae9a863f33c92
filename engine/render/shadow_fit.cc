#include "render/shadow_fit.h"

#include <algorithm>
#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace shaker::render {

namespace {

using Polygon = std::vector<Vec3>;
// A convex hexahedron, a box or a camera's frustum: corner i at the low (0) or high (1) end of
// x, y and z by bits 0, 1 and 2 of i.
using Corners = std::array<Vec3, 8>;
// Planes a*x + b*y + c*z + d, a solid's inside where every one is >= 0.
using Planes = std::array<glm::dvec4, 6>;

double side(const glm::dvec4& plane, const Vec3& p) { return glm::dot(plane, glm::dvec4(p, 1.0)); }

// The part of a convex polygon on the inner side of a plane (Sutherland-Hodgman).
Polygon clip(const Polygon& poly, const glm::dvec4& plane) {
  Polygon out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    const double da = side(plane, a), db = side(plane, b);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

std::array<Polygon, 6> faces(const Corners& c) {
  std::array<Polygon, 6> out;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
    for (int high = 0; high < 2; ++high) {
      const int s = high << axis;
      out[size_t(2 * axis + high)] = {c[s], c[s | u], c[s | u | v], c[s | v]};
    }
  }
  return out;
}

Corners box_corners(const Vec3& lo, const Vec3& hi) {
  Corners c;
  for (int i = 0; i < 8; ++i) {
    c[size_t(i)] = Vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
  }
  return c;
}

Planes box_planes(const Vec3& lo, const Vec3& hi) {
  return {glm::dvec4(1, 0, 0, -lo.x), glm::dvec4(-1, 0, 0, hi.x), glm::dvec4(0, 1, 0, -lo.y),
          glm::dvec4(0, -1, 0, hi.y), glm::dvec4(0, 0, 1, -lo.z), glm::dvec4(0, 0, -1, hi.z)};
}

// Vulkan's clip volume: -w <= x, y <= w and 0 <= z <= w.
Corners frustum_corners(const glm::dmat4& view_proj) {
  const glm::dmat4 inv = glm::inverse(view_proj);
  Corners c;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec4 p = inv * glm::dvec4((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : 0, 1);
    c[size_t(i)] = Vec3(p) / p.w;
  }
  return c;
}

Planes frustum_planes(const glm::dmat4& m) {
  auto row = [&](int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  return {row(3) + row(0), row(3) - row(0), row(3) + row(1),
          row(3) - row(1), row(2),          row(3) - row(2)};
}

// Calls `vertex` for each vertex of solid a's boundary inside solid b.
template <typename Vertex>
void clip_faces(const Corners& a, const Planes& b, Vertex&& vertex) {
  for (Polygon poly : faces(a)) {
    for (const glm::dvec4& plane : b) poly = clip(poly, plane);
    for (const Vec3& p : poly) vertex(p);
  }
}

// An axis-aligned rectangle across the light's view (x, y of the light's eye space).
struct Rect {
  glm::dvec2 lo{1e300}, hi{-1e300};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
  void add(const glm::dvec2& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
};

// Where in the light's view the receivers the camera sees lie: the vertices of the receivers'
// box intersected with the camera's frustum (both convex: each one's faces clipped by the other).
Rect seen_receivers(const Bounds& casters, const Vec3& light, const glm::dmat4& light_view,
                    const glm::dmat4& camera_view_proj) {
  const glm::vec4 floor = shadow_footprint(casters, light);
  const Vec3 lo(floor.x, std::min(casters.min.y, 0.0), floor.y);
  const Vec3 hi(floor.z, casters.max.y, floor.w);
  Rect r;
  auto add = [&](const Vec3& p) { r.add(glm::dvec2(light_view * glm::dvec4(p, 1.0))); };
  clip_faces(box_corners(lo, hi), frustum_planes(camera_view_proj), add);
  clip_faces(frustum_corners(camera_view_proj), box_planes(lo, hi), add);
  return r;
}

}  // namespace

glm::vec4 shadow_footprint(const Bounds& casters, const Vec3& light) {
  if (casters.empty()) return glm::vec4(0.0f);
  const Vec3& l = light;
  double x0 = casters.min.x, z0 = casters.min.z, x1 = casters.max.x, z1 = casters.max.z;
  // The box's top corners land furthest from it; the bottom ones (clamped to the floor) nearer.
  for (double y : {std::max(casters.min.y, 0.0), std::max(casters.max.y, 0.0)}) {
    for (double x : {casters.min.x, casters.max.x}) {
      for (double z : {casters.min.z, casters.max.z}) {
        const double px = x - l.x / l.y * y, pz = z - l.z / l.y * y;
        x0 = std::min(x0, px), x1 = std::max(x1, px);
        z0 = std::min(z0, pz), z1 = std::max(z1, pz);
      }
    }
  }
  const double m = 0.1;  // metres: the 2x2 filter and the depth bias reach a little beyond
  return glm::vec4(float(x0 - m), float(z0 - m), float(x1 + m), float(z1 + m));
}

glm::mat4 light_view_proj(const Bounds& casters, const Vec3& light,
                          const glm::dmat4& camera_view_proj) {
  const Vec3 c = casters.empty() ? Vec3(0.0) : casters.centre();
  const double r = casters.empty() ? 1.0 : std::max(casters.radius(), 0.1);
  const Vec3& l = light;
  const Vec3 eye = c + (r + 0.5) * l;
  // Far enough to reach the floor beneath the casters' sphere along the light.
  const double far = (r + 0.5) + r + (std::max(c.y, 0.0) + r) / l.y + 1.0;
  const glm::dmat4 view = glm::lookAtRH(eye, c, Vec3(0.0, 0.0, -1.0));
  // Fitted to the casters' box as the light sees it rather than to their bounding sphere: a
  // row of actors fills the map instead of a band across it, so a smaller map does as well.
  Rect fit;
  if (casters.empty()) {
    fit.add(glm::dvec2(-r)), fit.add(glm::dvec2(r));
  } else {
    for (const Vec3& corner : box_corners(casters.min, casters.max)) {
      fit.add(glm::dvec2(view * glm::dvec4(corner, 1.0)));
    }
    // Only the casters above a receiver in the picture matter. When the camera sees none the
    // map is not read: the casters' fit stands.
    const Rect seen = seen_receivers(casters, light, view, camera_view_proj);
    Rect both;
    both.lo = glm::max(fit.lo, seen.lo), both.hi = glm::min(fit.hi, seen.hi);
    if (!seen.empty() && !both.empty()) fit = both;
  }
  // Square texels (the depth bias is tuned for them): the larger side for both.
  const double m = 0.05;  // metres, so the 2x2 filter never reads past the edge
  const double half = 0.5 * std::max(fit.hi.x - fit.lo.x, fit.hi.y - fit.lo.y) + m;
  const glm::dvec2 mid = 0.5 * (fit.lo + fit.hi);
  const glm::dmat4 proj =
      glm::orthoRH_ZO(mid.x - half, mid.x + half, mid.y - half, mid.y + half, 0.0, far);
  return glm::mat4(proj * view);
}

}  // namespace shaker::render

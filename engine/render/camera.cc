#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace shaker::render {

Bounds camera_framing(const Camera& camera, const DrawList& list) {
  if (camera.mode == CameraMode::kFrameActor) {
    if (camera.actor < 0 || camera.actor >= int(list.actors.size())) {
      throw Error("camera '" + camera.name + "' follows actor " + std::to_string(camera.actor) +
                  " but the frame has " + std::to_string(list.actors.size()) + " actors");
    }
    return figure_bounds(list.actors[camera.actor]);
  }
  Bounds b = draw_list_bounds(list, true);
  if (b.empty()) return draw_list_bounds(list, false);
  // The rigid bodies too: over a sequence the framing then holds every body's path (a thrown
  // ball's flight, a box knocked off a table), not only where the actors stand.
  for (const Solid& s : list.solids)
    if (s.rigid_body) b.add(s.centre, 0.5 * glm::length(s.extent));
  return b;
}

CameraView resolve_camera(const Camera& c, const Bounds& framing, double aspect) {
  if (!(c.fov_deg > 1.0 && c.fov_deg < 170.0)) {
    throw Error("camera '" + c.name + "': field of view must lie in (1, 170) degrees, found " +
                std::to_string(c.fov_deg));
  }
  if (!(aspect > 0.0) || !std::isfinite(aspect)) throw Error("camera: bad aspect ratio");
  CameraView v;
  const double half_v = 0.5 * c.fov_deg * kDegToRad;
  if (c.mode == CameraMode::kFixed) {
    if (!is_finite(c.position) || !is_finite(c.target) ||
        glm::length(c.position - c.target) < 1e-6) {
      throw Error("camera '" + c.name + "': position and target must be finite and distinct");
    }
    v.eye = c.position;
    v.target = c.target;
  } else {
    if (!is_finite(c.direction) || glm::length(c.direction) < 1e-9) {
      throw Error("camera '" + c.name + "': direction must be a finite non-zero vector");
    }
    // Nothing to frame: look at the origin from a standing person's height.
    const Vec3 centre = framing.empty() ? Vec3(0.0, 1.0, 0.0) : framing.centre();
    const double r = framing.empty() ? 1.0 : std::max(framing.radius(), 0.3);
    // The sphere must fit the narrower of the two fields of view.
    const double half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
    const double dist = c.margin * r / std::sin(half);
    v.target = centre;
    v.eye = centre + dist * glm::normalize(c.direction);
  }
  const double dist = glm::length(v.eye - v.target);
  v.near = std::max(0.02, dist * 0.02);
  v.far = dist * 4.0 + 60.0;
  Vec3 up(0.0, 1.0, 0.0);
  const Vec3 fwd = glm::normalize(v.target - v.eye);
  if (std::abs(glm::dot(fwd, up)) > 0.999) up = Vec3(0.0, 0.0, -1.0);
  const glm::dmat4 view = glm::lookAtRH(v.eye, v.target, up);
  glm::dmat4 proj = glm::perspectiveRH_ZO(2.0 * half_v, aspect, v.near, v.far);
  proj[1][1] *= -1.0;  // Vulkan's clip space has y pointing down
  v.view_exact = view;
  v.proj_exact = proj;
  v.view = glm::mat4(view);
  v.proj = glm::mat4(proj);
  v.view_proj = glm::mat4(proj * view);
  return v;
}

bool project(const CameraView& view, const Vec3& p, int width, int height, double& x, double& y) {
  const glm::dvec4 c = glm::dmat4(view.view_proj) * glm::dvec4(p, 1.0);
  if (c.w <= 1e-9) return false;
  x = (c.x / c.w * 0.5 + 0.5) * width;
  y = (c.y / c.w * 0.5 + 0.5) * height;
  return true;
}

}  // namespace shaker::render

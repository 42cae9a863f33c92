#include "render/pinhole.h"

#include <cmath>

#include "core/error.h"

namespace shaker::render {

Pinhole pinhole(const CameraView& view, int width, int height) {
  const glm::dmat4& p = view.proj_exact;
  // resolve_camera's projection: perspectiveRH_ZO with y flipped, clip w = -z_view.
  const bool perspective = p[0][1] == 0.0 && p[0][2] == 0.0 && p[0][3] == 0.0 && p[1][0] == 0.0 &&
                           p[1][2] == 0.0 && p[1][3] == 0.0 && p[2][0] == 0.0 && p[2][1] == 0.0 &&
                           p[2][3] == -1.0 && p[3][3] == 0.0 && p[0][0] > 0.0 && p[1][1] < 0.0;
  if (!perspective) throw Error("ground truth needs a symmetric perspective camera");
  if (width < 1 || height < 1) throw Error("pinhole: image size must be positive");
  Pinhole c;
  c.width = width;
  c.height = height;
  // Vulkan's framebuffer x = (x_ndc + 1) / 2 * width puts pixel i's centre at i + 0.5, OpenCV at
  // i: u = width / 2 * x_ndc + width / 2 - 0.5, and likewise for v.
  c.fx = 0.5 * width * p[0][0];
  c.fy = -0.5 * height * p[1][1];
  c.cx = 0.5 * width - 0.5;
  c.cy = 0.5 * height - 0.5;
  c.near = view.near;
  c.far = view.far;
  // The view frame (x right, y up, z backwards) turned about x by 180 degrees.
  const glm::dmat4& v = view.view_exact;
  for (int col = 0; col < 3; ++col) {
    c.R[col] = Vec3(v[col][0], -v[col][1], -v[col][2]);
  }
  c.t = Vec3(v[3][0], -v[3][1], -v[3][2]);
  return c;
}

Vec3 to_camera(const Pinhole& cam, const Vec3& world) { return cam.R * world + cam.t; }

bool pixel_of(const Pinhole& cam, const Vec3& p, double& u, double& v) {
  if (!(p.z > cam.near)) return false;
  u = cam.fx * p.x / p.z + cam.cx;
  v = cam.fy * p.y / p.z + cam.cy;
  return true;
}

}  // namespace shaker::render

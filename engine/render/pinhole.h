// A resolved camera in OpenCV's pinhole convention (issue 18's cameras.json; docs/ground-truth.md
// gives the conversion to and from the glTF/OpenGL camera): camera axes x right, y down, z
// forward; x_cam = R * x_world + t; pixel (u, v) = (fx x/z + cx, fy y/z + cy) with pixel centres
// at integers, (0, 0) the centre of the top-left pixel.
#pragma once

#include "core/math.h"
#include "render/camera.h"

namespace shaker::render {

struct Pinhole {
  int width = 0, height = 0;     // pixels
  double fx = 0.0, fy = 0.0;     // focal lengths, pixels
  double cx = 0.0, cy = 0.0;     // principal point, pixels
  double near = 0.0, far = 0.0;  // the renderer's clip planes, metres along the optical axis
  Mat3 R{1.0};  // world to camera rotation (glm is column-major: R[c][r] is row r, column c)
  Vec3 t{0.0};  // world to camera translation, metres
};

// The pinhole model of `view` as the renderer draws it into a width x height image. Throws when
// the view's projection is not a symmetric perspective (all of resolve_camera's are).
Pinhole pinhole(const CameraView& view, int width, int height);

// x_cam of a world point.
Vec3 to_camera(const Pinhole& cam, const Vec3& world);

// The pixel of a camera-frame point (z > 0); false when it lies behind the image plane (z <= near).
bool pixel_of(const Pinhole& cam, const Vec3& camera_point, double& u, double& v);

}  // namespace shaker::render

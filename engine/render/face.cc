#include "render/face.h"

#include <cmath>

namespace shaker::render {

namespace {

Vec3 direction(const FacePoint& p) {
  const double az = p.azimuth_deg * kDegToRad, el = p.elevation_deg * kDegToRad;
  return Vec3(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
}

}  // namespace

Vec3 face_point(const Shape& head, const FacePoint& p) {
  return head.centre + 0.5 * head.extent * direction(p);
}

Vec3 face_normal(const Shape& head, const FacePoint& p) {
  // The gradient of the ellipsoid's equation, (x / h^2, ...), at the point.
  const Vec3 h = 0.5 * head.extent;
  return glm::normalize(direction(p) / h);
}

}  // namespace shaker::render

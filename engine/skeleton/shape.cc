#include "skeleton/shape.h"

namespace shaker {

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kEllipsoid:
      return "ellipsoid";
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kCapsule:
      return "capsule";
  }
  return "?";
}

Mat3 normalised_second_moment(const Shape& s) {
  const Vec3 e = s.extent;
  switch (s.kind) {
    case ShapeKind::kEllipsoid: {
      const Vec3 a = 0.5 * e;
      return Mat3(a.x * a.x / 5.0, 0, 0, 0, a.y * a.y / 5.0, 0, 0, 0, a.z * a.z / 5.0);
    }
    case ShapeKind::kBox:
      return Mat3(e.x * e.x / 12.0, 0, 0, 0, e.y * e.y / 12.0, 0, 0, 0, e.z * e.z / 12.0);
    case ShapeKind::kCapsule: {
      // A cylinder of height h plus two hemispherical caps, uniform density.
      const double r = 0.5 * e.x, h = std::max(0.0, e.y - e.x);
      const double vc = kPi * r * r * h, vs = 4.0 / 3.0 * kPi * r * r * r;
      const double fc = vc / (vc + vs), fs = vs / (vc + vs);
      const double radial = fc * r * r / 4.0 + fs * r * r / 5.0;
      const double axial = fc * h * h / 12.0 + fs * (h * h / 4.0 + 3.0 * h * r / 8.0 + r * r / 5.0);
      return Mat3(radial, 0, 0, 0, axial, 0, 0, 0, radial);
    }
  }
  return Mat3(0.0);
}

Mat3 mass_tensor(const Shape& s, double mass) {
  const Vec3 c = s.centre;
  return mass * (normalised_second_moment(s) + glm::outerProduct(c, c));
}

Mat3 inertia_tensor(const Shape& s, double mass) {
  const Mat3 S = normalised_second_moment(s);
  const double tr = S[0][0] + S[1][1] + S[2][2];
  return mass * (Mat3(tr) - S);
}

}  // namespace shaker

// The humanoid's face (issue 10's legibility, issue 18's COCO keypoints): points on the head's
// ellipsoid by azimuth (towards the actor's left, +X, from its front, +Z) and elevation from its
// centre. The renderer draws eyes and a nose at the points the keypoints report, so the two
// agree.
#pragma once

#include "skeleton/shape.h"

namespace shaker::render {

// The bodypart the face is on.
inline constexpr const char* kFaceBodypart = "Head";

struct FacePoint {
  double azimuth_deg, elevation_deg;
};
inline constexpr FacePoint kNose{0.0, -15.0};
inline constexpr FacePoint kLeftEye{22.0, -3.0};
inline constexpr FacePoint kRightEye{-22.0, -3.0};
inline constexpr FacePoint kLeftEar{90.0, -10.0};
inline constexpr FacePoint kRightEar{-90.0, -10.0};

// The point on the head's shape (in the bodypart's frame) and the shape's outward unit normal
// there.
Vec3 face_point(const Shape& head, const FacePoint& p);
Vec3 face_normal(const Shape& head, const FacePoint& p);

}  // namespace shaker::render

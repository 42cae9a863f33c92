// Keypoints (issue 18): per frame and actor, the world position, pixel and visibility of every
// bodypart's joint and every handle, and the 17 COCO body keypoints mapped onto the humanoid
// (docs/ground-truth.md has the mapping and the visibility rule).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/draw_list.h"
#include "render/ground_truth.h"
#include "render/pinhole.h"

namespace shaker::render {

struct Keypoint {
  std::string name;  // the bodypart's name for its joint, else the handle's ("L_Hand.palm")
  Vec3 world{0.0};
  bool in_front = false;    // beyond the camera's near plane: it has a pixel
  double u = 0.0, v = 0.0;  // OpenCV pixel (pinhole.h), possibly outside the image
  bool in_image = false;    // in front and on a pixel of the image
  bool visible = false;     // in the image and not hidden by what the depth image holds there
};

inline constexpr int kCocoKeypointCount = 17;
// COCO's keypoint names, in its order.
extern const std::array<const char*, kCocoKeypointCount> kCocoKeypointNames;

struct CocoKeypoint {
  double u = 0.0, v = 0.0;
  int flag = 0;  // COCO's v: 0 outside the image (u = v = 0), 1 occluded, 2 visible
};

struct ActorKeypoints {
  std::string actor;             // the actor's entity name (segments.h)
  std::vector<Keypoint> points;  // every bodypart's joint in the model's order, then its handles
  bool has_coco = false;         // the model has the humanoid's bodyparts the mapping needs
  std::array<CocoKeypoint, kCocoKeypointCount> coco{};
};

// The keypoints of `actor` seen by `camera`, their visibility read from `truth` (the frame's
// ground truth through the same camera).
ActorKeypoints actor_keypoints(const Figure& actor, const std::string& entity,
                               const Pinhole& camera, const GroundTruth& truth);

// One line of keypoints.jsonl (no newline): {"frame": F, "actor": .., "points": {..}, "coco":
// [[u, v, flag] x 17] or null}.
std::string keypoints_json_line(int frame, const ActorKeypoints& k);

}  // namespace shaker::render

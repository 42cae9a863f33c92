// DIR/<camera>/coco.json (issue 18): the camera's frames in COCO's keypoint format, which
// pycocotools-style readers load: "images" (one per frame, file_name the colour frame beside
// it), "annotations" (one per actor seen in a frame: its box and area from the segment image, an
// uncompressed RLE of its pixels, the 17 keypoints and num_keypoints) and "categories" (person,
// with COCO's keypoint names and skeleton).
#pragma once

#include <string>
#include <vector>

#include "render/ground_truth.h"
#include "render/keypoints.h"

namespace shaker::render {

class CocoWriter {
 public:
  // A frame's image; its id is frame + 1 (COCO readers treat 0 as "none").
  void add_image(int frame, const std::string& file_name, int width, int height);
  // An actor of the last image added, its pixels those with segment ids first_id ..
  // first_id + count - 1. Actors with no pixel in the image get no annotation.
  void add_actor(const ActorKeypoints& k, const GroundTruth& truth, int first_id, int count);
  std::string json() const;

 private:
  std::vector<std::string> images_, annotations_;
  int image_id_ = 0;
};

}  // namespace shaker::render

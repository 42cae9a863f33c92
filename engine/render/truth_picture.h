// A false-colour picture of a frame's ground truth for people to look at (the 16-bit depth and
// segment images read as near-black in an image viewer): each segment id in a colour of its own,
// darkened with depth; the floor grey, darkening with distance; black where nothing was hit.
// The frame writer puts a contact sheet of them beside the colour one (contact_truth.png), the
// COCO keypoints marked on them.
#pragma once

#include <vector>

#include "render/ground_truth.h"
#include "render/image.h"
#include "render/keypoints.h"

namespace shaker::render {

// With each actor's COCO keypoints marked: white visible, red occluded.
Image truth_picture(const GroundTruth& truth, const std::vector<ActorKeypoints>& actors);

}  // namespace shaker::render

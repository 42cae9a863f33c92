#include "render/coco.h"

#include <algorithm>

#include "core/error.h"
#include "core/json_text.h"

namespace shaker::render {

namespace {

// COCO's person skeleton: pairs of keypoints, numbered from 1.
constexpr int kSkeleton[19][2] = {
    {16, 14}, {14, 12}, {17, 15}, {15, 13}, {12, 13}, {6, 12}, {7, 13}, {6, 7}, {6, 8}, {7, 9},
    {8, 10},  {9, 11},  {2, 3},   {1, 2},   {1, 3},   {2, 4},  {3, 5},  {4, 6}, {5, 7}};

}  // namespace

void CocoWriter::add_image(int frame, const std::string& file_name, int width, int height) {
  image_id_ = frame + 1;
  images_.push_back(
      "{\"id\": " + std::to_string(image_id_) + ", \"file_name\": " + json_string(file_name) +
      ", \"width\": " + std::to_string(width) + ", \"height\": " + std::to_string(height) +
      ", \"frame\": " + std::to_string(frame) + "}");
}

void CocoWriter::add_actor(const ActorKeypoints& k, const GroundTruth& truth, int first_id,
                           int count) {
  if (image_id_ == 0) throw Error("coco: an actor before any image");
  if (!k.has_coco) return;
  auto mine = [&](uint16_t id) { return id >= first_id && id < first_id + count; };
  int x0 = truth.width, y0 = truth.height, x1 = -1, y1 = -1;
  long long area = 0;
  // Uncompressed RLE in COCO's order: down each column, columns left to right, starting with a
  // run of background.
  std::vector<long long> runs = {0};
  bool inside = false;
  for (int x = 0; x < truth.width; ++x) {
    for (int y = 0; y < truth.height; ++y) {
      const bool m = mine(truth.segment_at(x, y));
      if (m != inside) runs.push_back(0), inside = m;
      ++runs.back();
      if (!m) continue;
      ++area;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (area == 0) return;
  std::string keypoints, rle;
  int labelled = 0;
  for (int i = 0; i < kCocoKeypointCount; ++i) {
    const CocoKeypoint& c = k.coco[i];
    keypoints += std::string(i ? ", " : "") + json_number(c.u) + ", " + json_number(c.v) + ", " +
                 std::to_string(c.flag);
    labelled += c.flag > 0;
  }
  for (size_t i = 0; i < runs.size(); ++i) rle += (i ? ", " : "") + std::to_string(runs[i]);
  annotations_.push_back(
      "{\"id\": " + std::to_string(annotations_.size() + 1) +
      ", \"image_id\": " + std::to_string(image_id_) +
      ", \"category_id\": 1, \"iscrowd\": 0, \"actor\": " + json_string(k.actor) + ", \"bbox\": [" +
      std::to_string(x0) + ", " + std::to_string(y0) + ", " + std::to_string(x1 - x0 + 1) + ", " +
      std::to_string(y1 - y0 + 1) + "], \"area\": " + std::to_string(area) +
      ", \"num_keypoints\": " + std::to_string(labelled) + ", \"keypoints\": [" + keypoints +
      "], \"segmentation\": {\"size\": [" + std::to_string(truth.height) + ", " +
      std::to_string(truth.width) + "], \"counts\": [" + rle + "]}}");
}

std::string CocoWriter::json() const {
  std::string out = "{\"info\": {\"description\": \"shaker ground truth\"},\n\"images\": [\n";
  for (size_t i = 0; i < images_.size(); ++i) {
    out += "  " + images_[i] + (i + 1 < images_.size() ? ",\n" : "\n");
  }
  out += "],\n\"annotations\": [\n";
  for (size_t i = 0; i < annotations_.size(); ++i) {
    out += "  " + annotations_[i] + (i + 1 < annotations_.size() ? ",\n" : "\n");
  }
  out +=
      "],\n\"categories\": [{\"id\": 1, \"name\": \"person\", \"supercategory\": \"person\", "
      "\"keypoints\": [";
  for (int i = 0; i < kCocoKeypointCount; ++i) {
    out += std::string(i ? ", " : "") + json_string(kCocoKeypointNames[i]);
  }
  out += "], \"skeleton\": [";
  for (int i = 0; i < 19; ++i) {
    out += std::string(i ? ", " : "") + "[" + std::to_string(kSkeleton[i][0]) + ", " +
           std::to_string(kSkeleton[i][1]) + "]";
  }
  return out + "]}]}\n";
}

}  // namespace shaker::render

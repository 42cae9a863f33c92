// The ground-truth files of a run (issue 18) as programs read them: cameras.json, segments.json,
// depth and segment PNGs, keypoints.jsonl and coco.json in their layouts; a point projected with
// cameras.json lands where the segment image has it; identical bytes across runs; a failed run
// leaves none of it behind.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "json_reader.h"
#include "render/frame_writer.h"
#include "render/ground_truth_writer.h"
#include "render_fixture.h"
#include "skeleton/rigid_body.h"

namespace shaker::render::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 128, kH = 96;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SHAKER_BINARY_DIR) / "ground_truth_test_out" / name;
  fs::remove_all(p);
  return p;
}

Renderer& renderer() {
  static Renderer* r = &shared_renderer(RenderSettings{kW, kH, 512});
  return *r;
}

// Two actors walking sideways past a ball, four frames.
FrameSequence sequence() {
  FrameSequence s;
  s.frame_count = 4;
  s.fps = 10.0;
  s.frame = [](int i) {
    DrawList d = golden_several_actors();
    d.actors.resize(2);
    d.actors[0].entity = "ann";
    d.actors[0].pose.root.x += 0.1 * i;
    d.frame_number = 0;
    d.time = 0.0;
    return d;
  };
  return s;
}

OutputOptions options(const fs::path& dir) {
  OutputOptions o;
  o.dir = dir.string();
  Camera wide;
  wide.name = "wide";
  Camera side;
  side.name = "side";
  side.mode = CameraMode::kFixed;
  side.position = Vec3(3.0, 1.4, 1.5);
  side.target = Vec3(0.0, 0.9, 0.0);
  o.cameras = {wide, side};
  o.video = false;
  o.ground_truth = true;
  return o;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class GroundTruthFiles : public RenderTest {};

TEST_F(GroundTruthFiles, LayoutAndContents) {
  const fs::path dir = scratch("layout");
  write_frames(renderer(), sequence(), options(dir));
  for (const char* cam : {"wide", "side"}) {
    for (int f = 0; f < 4; ++f) {
      EXPECT_TRUE(fs::exists(dir / cam / depth_file_name(f))) << cam << " " << f;
      EXPECT_TRUE(fs::exists(dir / cam / segment_file_name(f))) << cam << " " << f;
    }
    EXPECT_TRUE(fs::exists(dir / cam / "keypoints.jsonl"));
    EXPECT_TRUE(fs::exists(dir / cam / "coco.json"));
  }
  // segments.json: the floor, 2 x 21 bodyparts, the ball, the box.
  const Json seg = read_json_file((dir / "segments.json").string());
  ASSERT_EQ(seg["segments"].size(), 45u);
  EXPECT_EQ(seg["segments"][0]["kind"].string, "floor");
  EXPECT_EQ(seg["segments"][3]["entity"].string, "ann");
  EXPECT_EQ(seg["segments"][3]["bodypart"].string, "Chest");
  EXPECT_EQ(seg["segments"][3]["kind"].string, "bodypart");
  EXPECT_EQ(seg["segments"][22]["entity"].string, "actor 2");
  EXPECT_EQ(seg["segments"][43]["kind"].string, "rigid_body");
  EXPECT_EQ(seg["segments"][44]["kind"].string, "prop");
  EXPECT_EQ(seg["segments"][44]["bodypart"].type, Json::Type::kNull);
  for (size_t i = 0; i < 45; ++i) EXPECT_EQ(seg["segments"][i]["id"].number, double(i));

  // keypoints.jsonl: one line per frame and actor.
  std::istringstream lines(contents(dir / "side" / "keypoints.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const Json k = parse_json(line);
    EXPECT_EQ(k["frame"].number, n / 2);
    EXPECT_EQ(k["actor"].string, n % 2 == 0 ? "ann" : "actor 2");
    EXPECT_EQ(k["points"].size(), 30u);
    const Json& palm = k["points"]["L_Hand.palm"];
    EXPECT_EQ(palm["world"].size(), 3u);
    EXPECT_EQ(palm["pixel"].size(), 2u);
    EXPECT_EQ(palm["visible"].type, Json::Type::kBool);
    ASSERT_EQ(k["coco"].size(), 17u);
    for (const Json& c : k["coco"].array) {
      ASSERT_EQ(c.size(), 3u);
      EXPECT_TRUE(c[2].number == 0 || c[2].number == 1 || c[2].number == 2);
    }
    ++n;
  }
  EXPECT_EQ(n, 8);
}

TEST_F(GroundTruthFiles, CamerasJsonProjectsPointsOntoTheirPixels) {
  // Each actor's Waist joint, projected with cameras.json, falls on one of that actor's pixels
  // (the waist or a neighbouring bodypart) in the segment image, for every camera and frame.
  const fs::path dir = scratch("cameras");
  const FrameSequence seq = sequence();
  write_frames(renderer(), seq, options(dir));
  const Json cams = read_json_file((dir / "cameras.json").string());
  ASSERT_EQ(cams["cameras"].size(), 2u);
  for (const Json& c : cams["cameras"].array) {
    EXPECT_EQ(c["width"].number, kW);
    EXPECT_EQ(c["height"].number, kH);
    EXPECT_EQ(c["cx"].number, (kW - 1) / 2.0);
    EXPECT_GT(c["far"].number, c["near"].number);
    ASSERT_EQ(c["frames"].size(), 4u);
    for (const Json& f : c["frames"].array) {
      const int frame = int(f["frame"].number);
      const DrawList list = frame_at(seq, frame);
      int w, h;
      const std::vector<uint16_t> seg =
          read_png16((dir / c["name"].string / segment_file_name(frame)).string(), w, h);
      ASSERT_EQ(w, kW);
      for (int a = 0; a < 2; ++a) {
        const Vec3 p = list.actors[a].pose.root;  // the Waist joint
        double x[3];
        for (int r = 0; r < 3; ++r) {
          x[r] = f["t"][r].number;
          for (int k = 0; k < 3; ++k) x[r] += f["R"][r][k].number * p[k];
        }
        ASSERT_GT(x[2], 0.0);
        const int u = int(std::lround(c["fx"].number * x[0] / x[2] + c["cx"].number));
        const int v = int(std::lround(c["fy"].number * x[1] / x[2] + c["cy"].number));
        ASSERT_TRUE(u >= 0 && u < kW && v >= 0 && v < kH) << c["name"].string << " " << frame;
        const int id = seg[size_t(v) * kW + u], first = 1 + 21 * a;
        EXPECT_TRUE(id >= first && id < first + 21)
            << c["name"].string << " frame " << frame << " actor " << a << ": id " << id;
      }
    }
  }
}

TEST_F(GroundTruthFiles, CocoFilePassesAStructuralCheck) {
  const fs::path dir = scratch("coco");
  write_frames(renderer(), sequence(), options(dir));
  for (const char* cam : {"wide", "side"}) {
    const Json coco = read_json_file((dir / cam / "coco.json").string());
    std::set<double> image_ids, annotation_ids;
    for (const Json& im : coco["images"].array) {
      EXPECT_TRUE(image_ids.insert(im["id"].number).second) << "duplicate image id";
      EXPECT_EQ(im["width"].number, kW);
      EXPECT_TRUE(fs::exists(dir / cam / im["file_name"].string)) << im["file_name"].string;
    }
    EXPECT_EQ(image_ids.size(), 4u);
    ASSERT_EQ(coco["categories"].size(), 1u);
    EXPECT_EQ(coco["categories"][0]["keypoints"].size(), 17u);
    EXPECT_EQ(coco["categories"][0]["skeleton"].size(), 19u);
    EXPECT_EQ(coco["annotations"].size(), 8u) << cam;  // both actors in every frame
    for (const Json& a : coco["annotations"].array) {
      EXPECT_TRUE(annotation_ids.insert(a["id"].number).second) << "duplicate annotation id";
      EXPECT_TRUE(image_ids.count(a["image_id"].number));
      EXPECT_EQ(a["category_id"].number, 1);
      const Json& box = a["bbox"];
      ASSERT_EQ(box.size(), 4u);
      EXPECT_GE(box[0].number, 0);
      EXPECT_GE(box[1].number, 0);
      EXPECT_GT(box[2].number, 0);
      EXPECT_GT(box[3].number, 0);
      EXPECT_LE(box[0].number + box[2].number, kW);
      EXPECT_LE(box[1].number + box[3].number, kH);
      EXPECT_LE(a["area"].number, box[2].number * box[3].number);
      ASSERT_EQ(a["keypoints"].size(), 51u);
      int labelled = 0;
      for (int i = 0; i < 17; ++i) {
        const double flag = a["keypoints"][3 * i + 2].number;
        labelled += flag > 0;
        if (flag == 0) {
          EXPECT_EQ(a["keypoints"][3 * i].number, 0.0);
        }
      }
      EXPECT_EQ(a["num_keypoints"].number, labelled);
      // The RLE's runs cover the image and its foreground runs add up to the area.
      double total = 0, fg = 0;
      const Json& counts = a["segmentation"]["counts"];
      for (size_t i = 0; i < counts.size(); ++i) {
        total += counts[i].number;
        if (i % 2) fg += counts[i].number;
      }
      EXPECT_EQ(total, kW * kH);
      EXPECT_EQ(fg, a["area"].number);
    }
  }
}

TEST_F(GroundTruthFiles, IdenticalBytesAcrossRuns) {
  const fs::path a = scratch("run_a"), b = scratch("run_b");
  write_frames(renderer(), sequence(), options(a));
  write_frames(renderer(), sequence(), options(b));
  const std::vector<std::string> files = listing(a);
  ASSERT_EQ(files, listing(b));
  EXPECT_GT(files.size(), 30u);
  for (const std::string& f : files) {
    if (fs::is_directory(a / f)) continue;
    EXPECT_TRUE(contents(a / f) == contents(b / f)) << f;
  }
}

TEST_F(GroundTruthFiles, FailedRunLeavesNoneOfItBehind) {
  const fs::path dir = scratch("failed");
  FrameSequence s = sequence();
  const auto good = s.frame;
  s.frame = [good](int i) {
    if (i == 3) throw Error("frame 3 is broken");
    return good(i);
  };
  OutputOptions o = options(dir);
  o.cameras.resize(2);
  o.cameras.erase(o.cameras.begin());  // the fixed camera renders frames 0..2 first
  EXPECT_THROW(write_frames(renderer(), s, o), Error);
  EXPECT_FALSE(fs::exists(dir));  // the folder the run made goes with it
}

TEST_F(GroundTruthFiles, EntitiesChangingMidRunAreAnError) {
  const fs::path dir = scratch("changing");
  FrameSequence s = sequence();
  const auto good = s.frame;
  s.frame = [good](int i) {
    DrawList d = good(i);
    if (i == 2) d.solids.clear();
    return d;
  };
  OutputOptions o = options(dir);
  o.cameras.erase(o.cameras.begin());
  try {
    write_frames(renderer(), s, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 2: ground truth needs the same actors"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));  // the folder the run made goes with it
}

TEST_F(GroundTruthFiles, ARunWithoutGroundTruthRemovesAnEarlierRunsFiles) {
  const fs::path dir = scratch("rerun");
  OutputOptions o = options(dir);
  write_frames(renderer(), sequence(), o);
  EXPECT_TRUE(fs::exists(dir / "cameras.json"));
  o.ground_truth = false;
  write_frames(renderer(), sequence(), o);
  EXPECT_FALSE(fs::exists(dir / "cameras.json"));
  EXPECT_FALSE(fs::exists(dir / "segments.json"));
  EXPECT_FALSE(fs::exists(dir / "wide" / depth_file_name(0)));
  EXPECT_TRUE(fs::exists(dir / "wide" / "frame_000000.png"));
}

TEST(Png16, RoundTripAndBadInput) {
  const fs::path dir = scratch("png16");
  fs::create_directories(dir);
  std::vector<uint16_t> s(7 * 5);
  for (size_t i = 0; i < s.size(); ++i) s[i] = uint16_t(i * 1871 + 3);
  write_png16(s, 7, 5, (dir / "a.png").string());
  int w, h;
  EXPECT_EQ(read_png16((dir / "a.png").string(), w, h), s);
  EXPECT_EQ(w, 7);
  EXPECT_EQ(h, 5);
  EXPECT_THROW(write_png16(s, 6, 5, (dir / "b.png").string()), Error);
  write_png(Image(4, 4), (dir / "rgb.png").string());
  EXPECT_THROW(read_png16((dir / "rgb.png").string(), w, h), Error);
}

}  // namespace
}  // namespace shaker::render::testing

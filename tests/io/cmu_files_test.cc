// The importer over every real CMU file in SHAKER_SHARED_DIR/mocap/cmu (read in place, never
// copied): no error, the feet on the floor where the source's feet are planted, a round trip
// through our own BVH that changes no joint by more than 0.01 degrees, and with --clean no foot
// skate over 0.5 mm per planted frame on the result's own contacts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/bvh_writer.h"
#include "io/footsteps.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
#include "io/style_export.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/style_parser.h"
#include "style/style_writer.h"

namespace shaker {
namespace {

const std::filesystem::path kDir = std::filesystem::path(SHAKER_SHARED_DIR) / "mocap" / "cmu";

std::vector<std::string> cmu_files() {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(kDir)) return files;
  for (const auto& e : std::filesystem::directory_iterator(kDir))
    if (e.path().extension() == ".bvh") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

Pose frame_pose(const SampledFrames& f, int frame) {
  Pose p;
  sampled_pose(f, frame, humanoid().bodypart_count(), p);
  return p;
}

// MANIFEST.tsv's rows by file name: column -> value.
std::map<std::string, std::map<std::string, std::string>> manifest() {
  std::map<std::string, std::map<std::string, std::string>> rows;
  std::ifstream in(kDir / "MANIFEST.tsv");
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, '\t');) cells.push_back(c);
    return cells;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i)
      rows[cells[0]][header[i]] = cells[i];
  }
  return rows;
}

// The shipped map each conversion of the manifest must be recognised as, and whether it has
// the cgspeed converter's synthetic T-pose frame 0 (shared/mocap/README.md).
std::string expected_map(const std::string& conversion) {
  if (conversion.find("3dsMax") != std::string::npos) return "cgspeed-3dsmax";
  if (conversion.find("Daz") != std::string::npos) return "daz";
  if (conversion.find("ASF") != std::string::npos) return "cmu-asf";
  return "cgspeed-motionbuilder";  // the MotionBuilder release and its re-export (16_11)
}
// The Daz trial starts in its rest pose as well (tests/io/unseen_trials_test.cc).
bool expected_tpose(const std::string& conversion) {
  return conversion.rfind("cgspeed MotionBuilder-friendly", 0) == 0 ||
         conversion.find("Daz") != std::string::npos;
}

ImportOptions options_for(const std::string& file) {
  ImportOptions o;
  // The one file whose header is wrong (shared/mocap/README.md): amc2bvh's default 30 fps.
  if (file == "16_01.bvh") o.source_fps = 120.0;
  return o;
}

class CmuFile : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam().empty()) GTEST_SKIP() << "no CMU files: " << kDir << " is absent";
  }
};

// Where a planted foot cannot lie within 1 cm of the floor, and why: the share of its planted
// foot-frames beyond 1 cm and the farthest any goes. Every other trial keeps all of them within.
struct OffTheFloor {
  double share = 0.0, worst = 0.0;  // metres
  const char* why = "";
};
const std::map<std::string, OffTheFloor>& feet_off_the_floor() {
  static const std::map<std::string, OffTheFloor> table = {
      {"02_06.bvh",
       {0.06, 0.05,
        "a deep squat past the ankle's 40-degree dorsiflexion and the hip's flexion-abduction "
        "ellipse: the feet cannot lie flat"}},
      {"05_03.bvh",
       {0.09, 0.03, "the dance's pointed feet and toes, past the foot's and toes' limits"}},
      {"131_01.bvh",
       {0.07, 0.04,
        "feet turned out 50-60 degrees against the shins, held at the foot's 25-degree twist"}},
      {"13_26.bvh", {0.002, 0.02, "turning on the spot: the foot held at its 25-degree twist"}},
      {"21_01.bvh", {0.002, 0.02, "a crouch: the foot at its dorsiflexion and twist limits"}},
      {"49_02.bvh",
       {0.09, 0.08,
        "landings past the ankle's dorsiflexion, and the last 20 frames where the subject sinks to "
        "the floor"}},
      {"49_04.bvh",
       {0.01, 0.04, "one frame of the first push-off, the ankle at its 40-degree dorsiflexion"}},
      {"79_91.bvh", {0.01, 0.015, "the right leg straight: it cannot reach lower"}},
  };
  return table;
}

TEST_P(CmuFile, ImportsWithFeetOnTheFloorWhereTheSourceIsPlanted) {
  const CharacterModel& h = humanoid();
  const std::string path = (kDir / GetParam()).string();
  const ImportedMotion m = import_bvh(read_bvh_file(path), h, options_for(GetParam()));
  ASSERT_GT(m.frames.frame_count, 100);
  const auto rows = manifest();
  ASSERT_TRUE(rows.count(GetParam())) << GetParam() << " is not in MANIFEST.tsv";
  const auto& row = rows.at(GetParam());
  EXPECT_TRUE(m.map_recognised);
  EXPECT_EQ(m.report.map_name, expected_map(row.at("conversion"))) << GetParam();
  EXPECT_EQ(m.report.dropped_first_frame, expected_tpose(row.at("conversion"))) << GetParam();
  EXPECT_EQ(m.report.source_frames, std::stoi(row.at("frames"))) << GetParam();
  ASSERT_FALSE(m.source_footsteps.empty()) << "the source never plants a foot";
  std::vector<Transform> world(h.bodypart_count());
  int planted = 0, off = 0;
  double worst = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> on = planted_frames(m.source_footsteps, foot, m.frames.frame_count);
    for (int f = 0; f < m.frames.frame_count; ++f) {
      if (!on[f]) continue;
      world_transforms(h, frame_pose(m.frames, f), world);
      const double lowest = std::abs(foot_lowest_point(h, world, foot));
      worst = std::max(worst, lowest);
      off += lowest > 0.01;
      ++planted;
    }
  }
  RecordProperty("planted_frames", planted);
  std::cout << "[ figures  ] " << GetParam() << ": map " << m.report.map_name << ", "
            << m.report.source_frames << " frames, planted foot-frames " << planted << ", " << off
            << " beyond 1 cm, worst lowest point " << worst << " m, clamped joint-frames "
            << m.report.clamped_joint_frames << "\n";
  EXPECT_GT(planted, 0);
  const auto it = feet_off_the_floor().find(GetParam());
  if (it == feet_off_the_floor().end()) {
    EXPECT_LE(worst, 0.01) << GetParam() << ": a planted foot's lowest point is " << worst
                           << " m from the floor";
  } else {
    EXPECT_LE(double(off) / planted, it->second.share) << GetParam() << ": " << it->second.why;
    EXPECT_LE(worst, it->second.worst) << GetParam() << ": " << it->second.why;
    EXPECT_GT(worst, 0.01) << GetParam() << " keeps its feet within 1 cm now: drop it";
  }
}

TEST_P(CmuFile, RoundTripThroughOurBvhChangesNoJointByMoreThanAHundredthOfADegree) {
  const CharacterModel& h = humanoid();
  const std::string path = (kDir / GetParam()).string();
  const ImportedMotion a = import_bvh(read_bvh_file(path), h, options_for(GetParam()));
  const ImportedMotion b = import_bvh(parse_bvh(format_bvh(h, a.frames), "export.bvh"), h);
  EXPECT_EQ(b.report.map_name, "shaker");
  ASSERT_EQ(b.frames.frame_count, a.frames.frame_count);
  double worst = 0.0, worst_root = 0.0;
  for (int f = 0; f < a.frames.frame_count; ++f) {
    const Pose pa = frame_pose(a.frames, f), pb = frame_pose(b.frames, f);
    for (int j = 0; j < h.bodypart_count(); ++j)
      worst = std::max(worst, angle_between(pa.rotations[j], pb.rotations[j]) * kRadToDeg);
    worst_root = std::max(worst_root, glm::length(pa.root - pb.root));
  }
  std::cout << "[ figures  ] " << GetParam() << ": round trip worst joint " << worst
            << " deg, root " << worst_root << " m\n";
  EXPECT_LT(worst, 0.01) << GetParam();
  EXPECT_LT(worst_root, 1e-5) << GetParam();
}

// --clean: every plant the importer detects pinned through the constraint engine, then the
// result's own contacts; then the skate left on the result's own contacts (the quality module's,
// io/import_quality.h) is under 0.5 mm per planted frame, and the body moves little (the root a
// few centimetres at most). The cleaned motion, written as a style and parsed back, keeps its
// frames and footsteps. (tests/io/clean_quality_test.cc holds the written files to the rest of
// issue 17's goals: pops, penetration, limits.)
TEST_P(CmuFile, WithCleanPlantedFeetSkateUnderHalfAMillimetre) {
  const CharacterModel& h = humanoid();
  const std::string path = (kDir / GetParam()).string();
  const ImportedMotion m = import_bvh(read_bvh_file(path), h, options_for(GetParam()));
  ASSERT_FALSE(m.footsteps.empty());
  const CleanedPlants c = clean_plants(h, m.frames, m.footsteps);
  const PinnedPlants& p = c.own;
  const quality::Metrics before = imported_quality(h, m.frames);
  const quality::Metrics after = imported_quality(h, c.frames());
  std::cout << "[ figures  ] " << GetParam() << ": " << m.frames.frame_count << " frames, "
            << m.footsteps.size() << " plants, skate " << before.skate_mm << " -> "
            << after.skate_mm << " mm per planted frame (p95 " << before.skate_p95_mm << " -> "
            << after.skate_p95_mm << "), "
            << c.capture.unsolved_frames.size() + p.unsolved_frames.size()
            << " unsolved frames, worst residual "
            << 1000.0 * std::max(c.capture.max_residual, p.max_residual) << " mm\n";
  EXPECT_LT(after.skate_mm, 0.5) << GetParam();
  EXPECT_GT(before.skate_mm, after.skate_mm) << GetParam();
  EXPECT_TRUE(c.capture.unsolved_frames.empty()) << GetParam();
  EXPECT_TRUE(p.unsolved_frames.empty()) << GetParam();
  // How far the pinning moved the body (the frames before the floor lift): the root, and the
  // largest joint change.
  double root_moved = 0.0, joint_moved = 0.0, toes_moved = 0.0, root_lifted = 0.0;
  int worst_joint = 0, worst_frame = 0;
  for (int f = 0; f < m.frames.frame_count; ++f) {
    const Pose a = frame_pose(m.frames, f), b = frame_pose(c.own.frames, f);
    root_lifted =
        std::max(root_lifted, double(glm::length(frame_pose(c.floor.frames, f).root - b.root)));
    root_moved = std::max(root_moved, double(glm::length(a.root - b.root)));
    for (int j = 0; j < h.bodypart_count(); ++j) {
      const double turn = angle_between(a.rotations[j], b.rotations[j]);
      if (j == kLToes || j == kRToes) {  // bent out of the floor where the foot pitched
        toes_moved = std::max(toes_moved, turn);
        continue;
      }
      if (turn > joint_moved) {
        joint_moved = turn;
        worst_joint = j;
        worst_frame = f;
      }
    }
  }
  std::cout << "[ figures  ] " << GetParam() << ": root moved up to " << 1000.0 * root_moved
            << " mm, joints up to " << joint_moved * kRadToDeg << " deg ("
            << h.bodypart(worst_joint).name << ", frame " << worst_frame << "), toes up to "
            << toes_moved * kRadToDeg << " deg; the floor lift moved the root up to "
            << 1000.0 * root_lifted << " mm (the deepest solid " << 1000.0 * c.floor.deepest_before
            << " mm below the floor)\n";
  // Each handle is held only while it touches, and by its leg alone where the leg reaches, so
  // the heel still peels off before toe-off and the body barely bends: on these files the root
  // moves at most 49.5 mm (02_06's squat, where the legs cannot reach alone) and no joint but
  // the toes more than 17.4 degrees (held over the whole plant instead, up to 177 mm and 39
  // degrees); the toes bend out of the floor by up to 57.2 degrees (79_91, at most 60 by design).
  EXPECT_LT(root_moved, 0.05) << GetParam();
  EXPECT_LT(joint_moved * kRadToDeg, 18.0) << GetParam();
  EXPECT_LT(toes_moved * kRadToDeg, 60.0) << GetParam();
  // The floor lift moves the root no further than the deepest solid it lifts sinks.
  EXPECT_LE(root_lifted, c.floor.deepest_before) << GetParam();
  const Style s = imported_style(h, c.frames(), m.footsteps, style_name_from(GetParam()));
  const Style back = parse_style(write_style(s, h), GetParam() + ".style", h);
  ASSERT_EQ(back.base_motions.size(), 1u);
  EXPECT_EQ(back.base_motions[0].sampled.frames.size(), size_t(c.frames().frame_count));
  EXPECT_EQ(back.base_motions[0].footsteps, style_footsteps(h, m.footsteps, c.frames()));
  EXPECT_FALSE(back.base_motions[0].footsteps.empty());
  EXPECT_EQ(back, s);
}

std::vector<std::string> params() {
  std::vector<std::string> f = cmu_files();
  if (f.empty()) f.push_back("");  // one skipped instance reports the absence
  return f;
}

INSTANTIATE_TEST_SUITE_P(Shared, CmuFile, testing::ValuesIn(params()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param.empty() ? "absent" : i.param;
                           std::replace_if(
                               n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return n;
                         });

}  // namespace
}  // namespace shaker

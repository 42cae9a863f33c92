// The importer over every real CMU file in SHAKER_SHARED_DIR/mocap/cmu (read in place, never
// copied): no error, the feet on the floor where the source's feet are planted, and a round trip
// through our own BVH that changes no joint by more than 0.01 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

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
  const int n = humanoid().bodypart_count();
  p.root = f.root[frame];
  for (int b = 0; b < n; ++b) p.rotations[b] = quat_exp(f.rotations[size_t(frame) * n + b]);
  return p;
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

TEST_P(CmuFile, ImportsWithFeetOnTheFloorWhereTheSourceIsPlanted) {
  const CharacterModel& h = humanoid();
  const std::string path = (kDir / GetParam()).string();
  const ImportedMotion m = import_bvh(read_bvh_file(path), h, options_for(GetParam()));
  ASSERT_GT(m.frames.frame_count, 100);
  ASSERT_FALSE(m.source_footsteps.empty()) << "the source never plants a foot";
  std::vector<Transform> world(h.bodypart_count());
  int planted = 0;
  double worst = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> on = planted_frames(m.source_footsteps, foot, m.frames.frame_count);
    for (int f = 0; f < m.frames.frame_count; ++f) {
      if (!on[f]) continue;
      world_transforms(h, frame_pose(m.frames, f), world);
      worst = std::max(worst, std::abs(foot_lowest_point(h, world, foot)));
      ++planted;
    }
  }
  RecordProperty("planted_frames", planted);
  EXPECT_GT(planted, 0);
  EXPECT_LE(worst, 0.03) << GetParam() << ": a planted foot's lowest point is " << worst
                         << " m from the floor";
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
  EXPECT_LT(worst, 0.01) << GetParam();
  EXPECT_LT(worst_root, 1e-5) << GetParam();
}

std::vector<std::string> params() {
  std::vector<std::string> f = cmu_files();
  if (f.empty()) f.push_back("");  // one skipped instance reports the absence
  return f;
}

INSTANTIATE_TEST_SUITE_P(Shared, CmuFile, testing::ValuesIn(params()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param.empty() ? "absent" : i.param;
                           std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return n;
                         });

}  // namespace
}  // namespace shaker

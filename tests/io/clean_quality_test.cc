// import-bvh --clean measured from outside (issue 17): every shared CMU trial at 30 and at 120
// fps, imported, cleaned, written as our BVH and read back, then measured by the quality module
// on the written file's own contacts (io/import_quality.h): the skate left on them, the pop
// ratio of every standard handle (planted or not) against the uncleaned motion's, penetration
// and joint limits. The goals: skate under 0.5 mm per planted frame, no handle popping more than
// uncleaned (and none over 2 at 30 fps that was under it), penetration under 5 mm, no joint over
// its limits. Where a trial misses one, known() holds the measured figure and why.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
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

// The frames as import-bvh writes them, read back by forward kinematics of the file's own
// channels (no import: the importer's placement would lift sunk toes out of the floor again).
SampledFrames written(const SampledFrames& frames) {
  const CharacterModel& h = humanoid();
  const BvhMotion b = parse_bvh(format_bvh(h, frames), "written.bvh");
  SampledFrames out;
  out.fps = 1.0 / b.frame_time;
  out.start = 0.0;
  out.frame_count = b.frame_count;
  out.groups = h.all_groups();
  const int n = h.bodypart_count();
  std::vector<int> joint(n);
  for (int j = 0; j < n; ++j) joint[j] = b.find_joint(h.bodypart(j).name);
  for (int f = 0; f < b.frame_count; ++f) {
    out.root.push_back(bvh_local_translation(b, joint[0], f));
    for (int j = 0; j < n; ++j)
      out.rotations.push_back(quat_log(bvh_local_rotation(b, joint[j], f)));
  }
  return out;
}

struct Trial {
  std::string file;
  double fps = 0.0;
  std::string key() const { return file + "@" + std::to_string(int(fps)); }
};
void PrintTo(const Trial& t, std::ostream* os) { *os << t.key(); }

// Where a trial misses a goal, the figure measured (rounded up) and why; every other trial meets
// the goals. pop: the most any standard handle's pop ratio rises over the uncleaned motion's.
// penetration: the quality module's, over every bodypart and frame. planted: the deepest a foot's
// sole reaches below the floor on the result's own contact frames (mm). source: where the
// penetration is the capture's own, the uncleaned motion's (mm, rounded down), which the cleaned
// one may not pass by more than kSourceMargin.
struct Known {
  double pop = 0.0, penetration = 5.0, planted = 5.0;
  int broken = 0;  // handles under 2 at 30 fps uncleaned, over it after
  double source = 0.0;
  const char* why = "";
};
constexpr double kSourceMargin = 0.5;  // mm (05_03 at 120 fps: 21.9 -> 22.4)
// The written file's channels once read pop ratios up to 3e-3 off the frames' (%.6f: the root to
// a micrometre, against steps near the 1 mm floor): 05_03@120's eyes, 33_01@30's and 79_70@30's
// left fingertips, under their uncleaned ratios on the frames, read over them. The writer now
// keeps nanometres (io/bvh_writer.cc).

// The pop repair's windows around these, measured (issue 17): 16_01@120's heels pop together
// (left at 128, right at 127) and each window easing, re-solving or smoothing one raises the
// other, or the left ball (smoothed: 3.63 against its 3.34); 06_14@120's right ball and heel pop
// at 191 together, each smoothed the other rises (6.12 against 5.96) and the heel's smoothed
// windows sink a solid 7.7 to 38.8 mm; 07_01@120's right heel at 200 is free on every window,
// eased it reaches 7.649 against the 7.639 a window must reach, and its smoothed windows sink a
// solid 29.8 to 75.8 mm.
const char* const kPaired =
    "two handles popping at one step, each window that lowers one raising the other";
const char* const kFreeHeel =
    "a free heel whose eased windows fall short and whose smoothed ones sink the leg";
const std::map<std::string, Known>& known() {
  static const std::map<std::string, Known> table = {
      {"06_14.bvh@120", {.pop = 0.06, .why = kPaired}},
      {"07_01.bvh@120", {.pop = 0.05, .why = kFreeHeel}},
      {"16_01.bvh@120", {.pop = 0.11, .why = kPaired}},
  };
  return table;
}

class CleanedTrial : public testing::TestWithParam<Trial> {
 protected:
  void SetUp() override {
    if (GetParam().file.empty()) GTEST_SKIP() << "no CMU files: " << kDir << " is absent";
  }
};

// The deepest a foot's sole (foot and toes solids) reaches below the floor on frames where that
// foot's heel or ball is in the motion's own contacts, metres.
double planted_depth(const SampledFrames& frames) {
  const CharacterModel& h = humanoid();
  const HandleContacts own = own_contacts(h, frames);
  double depth = 0.0;
  Pose pose;
  std::vector<Transform> world(h.bodypart_count());
  for (int f = 0; f < frames.frame_count; ++f) {
    if (!own.heel[0][f] && !own.ball[0][f] && !own.heel[1][f] && !own.ball[1][f]) continue;
    sampled_pose(frames, f, h.bodypart_count(), pose);
    world_transforms(h, pose, world);
    for (int s = 0; s < 2; ++s)
      if (own.heel[s][f] || own.ball[s][f])
        depth = std::max(depth, -foot_lowest_point(h, world, s));
  }
  return depth;
}

TEST_P(CleanedTrial, MeasuredOnTheWrittenFile) {
  const CharacterModel& h = humanoid();
  const Trial& t = GetParam();
  ImportOptions o;
  o.fps = t.fps;
  if (t.file == "16_01.bvh") o.source_fps = 120.0;  // amc2bvh's wrong header
  const ImportedMotion m = import_bvh(read_bvh_file((kDir / t.file).string()), h, o);
  const CleanedPlants p = clean_plants(h, m.frames, m.footsteps, 2);
  EXPECT_TRUE(p.capture.unsolved_frames.empty() && p.own.unsolved_frames.empty())
      << t.key() << ": " << p.capture.unsolved_frames.size() << " + "
      << p.own.unsolved_frames.size() << " unsolved, worst residual "
      << 1000.0 * std::max(p.capture.max_residual, p.own.max_residual) << " mm";
  const SampledFrames before = written(m.frames), after = written(p.frames());
  const quality::Metrics qb = imported_quality(h, before), qa = imported_quality(h, after);
  const std::vector<quality::HandlePop> pb = quality::handle_pop_ratios(quality_frames(h, before));
  const std::vector<quality::HandlePop> pa = quality::handle_pop_ratios(quality_frames(h, after));
  ASSERT_EQ(pa.size(), 9u);  // the humanoid's standard handles
  // The largest rise of a handle's pop ratio, and handles over 2 at 30 fps that were under it.
  double rise = 0.0;
  std::string where = "none";
  int broken = 0;
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa[i].pop_ratio - pb[i].pop_ratio > rise) {
      rise = pa[i].pop_ratio - pb[i].pop_ratio;
      where = pa[i].handle + " at frame " + std::to_string(pa[i].frame);
    }
    broken += t.fps < 60.0 && pb[i].pop_ratio < 2.0 && pa[i].pop_ratio >= 2.0;
  }
  const double depth = 1000.0 * planted_depth(after);
  std::cout << "[ figures  ] " << t.key() << ": skate " << qb.skate_mm << " -> " << qa.skate_mm
            << " mm (p95 " << qb.skate_p95_mm << " -> " << qa.skate_p95_mm << "), penetration "
            << qb.penetration_mm << " -> " << qa.penetration_mm << " mm, planted sole depth "
            << depth << " mm, limits " << qb.limit_violations << " -> " << qa.limit_violations
            << ", pop " << qb.pop_ratio << " -> " << qa.pop_ratio << ", largest handle rise "
            << rise << " (" << where << "), " << broken << " over 2 from under\n";
  const auto it = known().find(t.key());
  const Known k = it == known().end() ? Known{} : it->second;
  EXPECT_LT(qa.skate_mm, 0.5) << t.key();
  EXPECT_EQ(qa.limit_violations, 0) << t.key();
  EXPECT_LE(broken, k.broken) << t.key() << ": a handle smooth in the capture pops; " << k.why;
  EXPECT_LE(rise, k.pop + 1e-6) << t.key() << ": " << where << "; " << k.why;
  EXPECT_LT(qa.penetration_mm, k.penetration) << t.key() << ": " << k.why;
  EXPECT_LT(depth, k.planted) << t.key() << ": " << k.why;
  if (k.source > 0.0) {
    EXPECT_NEAR(qb.penetration_mm, k.source, 0.1) << t.key() << ": the capture's own depth";
    EXPECT_LT(qa.penetration_mm, qb.penetration_mm + kSourceMargin) << t.key();
  }
}

std::vector<Trial> trials() {
  std::vector<Trial> out;
  for (const std::string& f : cmu_files())
    for (double fps : {30.0, 120.0}) out.push_back({f, fps});
  if (out.empty()) out.push_back({"", 0.0});  // one skipped instance reports the absence
  return out;
}

INSTANTIATE_TEST_SUITE_P(Shared, CleanedTrial, testing::ValuesIn(trials()),
                         [](const testing::TestParamInfo<Trial>& i) {
                           std::string n = i.param.file.empty() ? "absent" : i.param.file;
                           n = n.substr(0, n.find('.'));
                           return "t" + n + "_at_" + std::to_string(int(i.param.fps));
                         });

}  // namespace
}  // namespace shaker

// Plant detection: the stance of three shared trials labelled by hand (tests/io/fixtures/
// stance_*.txt: a walk, a standing jump, a run and leap) against the importer's footsteps, frame
// by frame within +-2 frames; and the detector's hysteresis and resampling on points built in
// code.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "edited_trials.h"
#include "io/import_bvh.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

const std::string kFixtures = std::string(SHAKER_SOURCE_DIR) + "/tests/io/fixtures/";

// Per foot ([0] left, [1] right), per frame: labelled in stance.
std::array<std::vector<char>, 2> labels(const std::string& file, int frames) {
  std::array<std::vector<char>, 2> out = {std::vector<char>(frames, 0),
                                          std::vector<char>(frames, 0)};
  std::ifstream in(kFixtures + file);
  EXPECT_TRUE(in) << file;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string foot;
    int first = 0, last = -1;
    words >> foot >> first >> last;
    EXPECT_TRUE(foot == "L_Foot" || foot == "R_Foot") << file << ": " << line;
    EXPECT_LT(last, frames) << file << ": " << line;
    for (int f = std::max(0, first); f <= last && f < frames; ++f) out[foot == "R_Foot"][f] = 1;
  }
  return out;
}

bool near(const std::vector<char>& on, int f, int tolerance) {
  for (int d = -tolerance; d <= tolerance; ++d)
    if (f + d >= 0 && f + d < int(on.size()) && on[f + d]) return true;
  return false;
}

struct Score {
  double recall = 0.0, precision = 0.0;
};

// Recall: labelled frames with a detected plant within +-2 frames; precision: detected frames
// with a label within +-2 frames.
Score score(const std::vector<char>& labelled, const std::vector<char>& detected) {
  int labels = 0, recalled = 0, detections = 0, precise = 0;
  for (size_t f = 0; f < labelled.size(); ++f) {
    if (labelled[f]) labels += 1, recalled += near(detected, int(f), 2);
    if (detected[f]) detections += 1, precise += near(labelled, int(f), 2);
  }
  return {labels ? double(recalled) / labels : 1.0,
          detections ? double(precise) / detections : 0.0};
}

class StanceFixture : public testing::TestWithParam<const char*> {};

TEST_P(StanceFixture, DetectedPlantsMatchTheHandLabels) {
  if (!test::shared_trials_present())
    GTEST_SKIP() << "no shared trials at " << test::shared_cmu_dir();
  const std::string trial = GetParam();
  ImportOptions o;
  o.source_fps = test::shared_trial_fps(trial);
  const ImportedMotion m = import_bvh(test::shared_trial(trial), humanoid(), o);
  const int n = m.frames.frame_count;
  const std::array<std::vector<char>, 2> truth = labels("stance_" + trial + ".txt", n);
  for (int foot = 0; foot < 2; ++foot) {
    const Score s = score(truth[foot], planted_frames(m.footsteps, foot, n));
    std::cout << "[ figures  ] " << trial << (foot ? " right" : " left") << " foot: recall "
              << s.recall << ", precision " << s.precision << "\n";
    EXPECT_GE(s.recall, 0.95) << trial << " foot " << foot;
    EXPECT_GE(s.precision, 0.95) << trial << " foot " << foot;
  }
  // At 30 fps the same plants, resampled.
  o.fps = 30.0;
  const ImportedMotion slow = import_bvh(test::shared_trial(trial), humanoid(), o);
  const std::array<std::vector<char>, 2> slow_truth = [&] {
    std::array<std::vector<char>, 2> t;
    for (int foot = 0; foot < 2; ++foot)
      for (int f = 0; f < slow.frames.frame_count; ++f)
        t[foot].push_back(truth[foot][std::min(n - 1, int(std::lround(f * 4.0)))]);
    return t;
  }();
  for (int foot = 0; foot < 2; ++foot) {
    const Score s =
        score(slow_truth[foot], planted_frames(slow.footsteps, foot, slow.frames.frame_count));
    EXPECT_GE(s.recall, 0.95) << trial << " at 30 fps, foot " << foot;
    EXPECT_GE(s.precision, 0.95) << trial << " at 30 fps, foot " << foot;
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, StanceFixture, testing::Values("07_01", "16_01", "49_04"));

// A point slowing onto its floor enters stance; wandering slowly 5 cm above it, it stays in
// stance; it leaves when it rises past 6 cm or moves faster than 1 m/s, and re-enters only
// near the floor and slow again.
TEST(Stance, HysteresisKeepsAPointInStanceUntilItLeavesForReal) {
  const double fps = 100.0;
  std::vector<Vec3> p;
  for (int f = 0; f < 10; ++f) p.push_back(Vec3(0.02 * f, 0.2, 0));  // 2 m/s, in the air
  for (int f = 0; f < 20; ++f) p.push_back(Vec3(0.2, 0.01, 0));      // down
  for (int f = 0; f < 20; ++f)
    p.push_back(Vec3(0.2, 0.01 + 0.002 * f, 0.002 * f));                       // rising slowly
  for (int f = 0; f < 20; ++f) p.push_back(Vec3(0.2, 0.05 + 0.01 * f, 0.04));  // up, 1 m/s
  const std::vector<char> on = stance_frames(p, fps, 0.0);
  EXPECT_FALSE(on[5]);
  EXPECT_TRUE(on[20]);
  EXPECT_TRUE(on[45]);  // 4.9 cm up and slow: still standing (a toe joint over its tip)
  EXPECT_FALSE(on[60]);
  // Entering needs it near the floor: 4.9 cm up and slow is not enough when it was not in it.
  std::vector<Vec3> hover(30, Vec3(0, 0.049 + 0.01, 0));
  EXPECT_FALSE(stance_frames(hover, fps, 0.0)[15]);
  std::vector<Vec3> low(30, Vec3(0, 0.04, 0));
  EXPECT_TRUE(stance_frames(low, fps, 0.0)[15]);
}

TEST(Stance, PlantsResampleToTheFramesWithinThem) {
  const std::vector<FootPlant> at120 = {{0, 10, 129, 14 / 120.0, 20 / 120.0, 129 / 120.0},
                                        {1, 201, 202, 201 / 120.0, 201 / 120.0, 202 / 120.0}};
  const std::vector<FootPlant> at30 = resample_plants(at120, 120.0, 30.0, 60);
  ASSERT_EQ(at30.size(), 1u);  // the second lies between two frames at 30 fps
  EXPECT_EQ(at30[0].first_frame, 3);
  EXPECT_EQ(at30[0].last_frame, 32);
  EXPECT_NEAR(at30[0].heel_strike, 14 / 120.0, 1e-12);
  EXPECT_NEAR(at30[0].lift_off, 32 / 30.0, 1e-12);
  EXPECT_EQ(resample_plants(at120, 120.0, 120.0, 300).size(), 2u);
}

}  // namespace
}  // namespace shaker

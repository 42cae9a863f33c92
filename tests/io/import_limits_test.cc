// The goal of the importer on every shared trial (SHAKER_SHARED_DIR/mocap/cmu, read in place):
// no joint clamped to its limits by more than 15 degrees, except the cases listed here, each
// with its reason and the most it may be clamped (so that a regression fails); a listed case that
// no longer exceeds 15 degrees fails too, so the list stays true.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "edited_trials.h"
#include "io/import_bvh.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

constexpr double kMostClamp = 15.0;  // degrees

struct Exception {
  double most = 0.0;  // degrees it may be clamped by
  const char* why = "";
};

// Why the human (or the capture) goes beyond our limits. "Hand capture": CMU's hand is one
// marker on its back against the wrist's two, its zero a per-subject calibration; hands beyond
// the wrist's range in most frames have their alignment turned from the motion
// (io/leaf_calibration.h), these are beyond it in fewer.
const std::map<std::pair<std::string, std::string>, Exception>& exceptions() {
  static const std::map<std::pair<std::string, std::string>, Exception> table = {
      {{"02_06", "Abdomen"},
       {20,
        "bending over to scoop: the lower back bends 57-63 degrees against the pelvis, past the "
        "abdomen's 50 (the chest takes the rest)"}},
      {{"02_06", "L_Foot"}, {17, "a deep squat, heels down: ankle dorsiflexion past 40 degrees"}},
      {{"02_06", "R_Foot"}, {24, "a deep squat, heels down: ankle dorsiflexion past 40 degrees"}},
      {{"02_06", "R_Thigh"},
       {28,
        "a deep squat, knees apart: hip flexion 95 degrees with abduction 40, outside the hip's "
        "flexion-abduction ellipse"}},
      {{"05_03", "R_Bicep"},
       {64, "folding the arms: the upper arm turned in past the shoulder's 90-degree twist"}},
      {{"05_03", "R_Forearm"}, {62, "folding the arms: the forearm turned past its twist range"}},
      {{"05_03", "R_Hand"}, {25, "hand capture, with the arms folded"}},
      {{"05_03", "L_Foot"},
       {84,
        "the arabesque's raised leg: the foot turned against the shin past its twist and pitch "
        "ranges"}},
      {{"05_03", "R_Foot"},
       {37,
        "the turn step on the ball of the foot: the foot turned 35-59 degrees against the shin, "
        "past its 25 (the knee's own rotation, which a hinge knee lacks)"}},
      {{"05_03", "L_Toes"}, {18, "a dancer's pointed toes, flexed 47-60 degrees, past 45"}},
      {{"05_03", "R_Toes"}, {22, "a dancer's pointed toes, flexed 46-65 degrees, past 45"}},
      {{"05_03", "R_Thigh"},
       {41,
        "the arabesque: the leg raised sideways 60-80 degrees, past the hip's 45-degree "
        "abduction"}},
      {{"131_01", "L_Hand"}, {36, "hand capture"}},
      {{"131_01", "R_Hand"}, {44, "hand capture"}},
      {{"131_01", "L_Foot"},
       {37,
        "the feet turned out 50-60 degrees against the shins, past the foot's 25 (the knee's own "
        "rotation)"}},
      {{"131_01", "R_Foot"},
       {29,
        "the feet turned out 50-60 degrees against the shins, past the foot's 25 (the knee's own "
        "rotation)"}},
      {{"13_26", "L_Bicep"},
       {21, "directing traffic, arms overhead: the upper arm's twist past 90 degrees"}},
      {{"13_26", "R_Bicep"},
       {24, "directing traffic, arms overhead: the upper arm's twist past 90 degrees"}},
      {{"13_26", "L_Hand"}, {69, "hand capture"}},
      {{"13_26", "R_Hand"}, {22, "hand capture"}},
      {{"13_26", "R_Foot"},
       {18, "turning on the spot: the foot turned 40 degrees against the shin"}},
      {{"21_01", "R_Hand"}, {125, "hand capture: the hand flips in the trial's last frames"}},
      {{"33_01", "Abdomen"},
       {20,
        "bending to catch: the lower back past the abdomen's 50 degrees (the chest takes the "
        "rest)"}},
      {{"33_01", "L_Bicep"}, {31, "catching overhead: the upper arm's twist past 90 degrees"}},
      {{"33_01", "L_Hand"}, {162, "hand capture: the hand flips"}},
      {{"33_01", "R_Forearm"}, {20, "throwing: the forearm turned past its twist range"}},
      {{"33_01", "R_Hand"}, {61, "hand capture"}},
      {{"49_02", "Abdomen"},
       {48, "landing in a crouch: the lower back bent 73-95 degrees against the pelvis"}},
      {{"49_02", "R_Hand"}, {32, "hand capture"}},
      {{"49_02", "L_Thigh"},
       {64, "the trial's last 20 frames: the subject sinks to the floor, hips spread 100 degrees"}},
      {{"49_02", "R_Thigh"},
       {45, "the trial's last 20 frames: the subject sinks to the floor, hips spread 100 degrees"}},
      {{"49_02", "L_Foot"},
       {51, "landings and the final sinking: ankle dorsiflexion past 40 degrees"}},
      {{"49_02", "R_Foot"},
       {43, "landings and the final sinking: ankle dorsiflexion past 40 degrees"}},
      {{"49_04", "R_Foot"},
       {19, "the leap's landing: ankle dorsiflexion 49 degrees, the foot turned 31"}},
      {{"79_70", "Head"},
       {18, "laughing, bent over: the head flexed past what the neck and head take together"}},
      {{"79_70", "L_Hand"}, {23, "hand capture"}},
      {{"79_70", "R_Hand"}, {28, "hand capture"}},
      {{"79_71", "L_Hand"}, {22, "hand capture"}},
  };
  return table;
}

class ImportLimits : public testing::TestWithParam<std::string> {};

TEST_P(ImportLimits, NoJointIsClampedByMoreThan15DegreesButTheListedCases) {
  const std::string trial = GetParam();
  if (trial.empty()) GTEST_SKIP() << "no shared trials at " << test::shared_cmu_dir();
  const CharacterModel& h = humanoid();
  ImportOptions o;
  o.source_fps = test::shared_trial_fps(trial);
  const ImportedMotion m = import_bvh(test::shared_trial(trial), h, o);
  for (int b = 0; b < h.bodypart_count(); ++b) {
    const double clamp = m.report.clamping[b].max_degrees;
    const auto it = exceptions().find({trial, h.bodypart(b).name});
    std::cout << "[ figures  ] " << trial << " " << h.bodypart(b).name << ": "
              << m.report.clamping[b].frames << " frames clamped, max " << clamp << " deg\n";
    if (it == exceptions().end()) {
      EXPECT_LE(clamp, kMostClamp) << trial << " " << h.bodypart(b).name;
    } else {
      EXPECT_LE(clamp, it->second.most)
          << trial << " " << h.bodypart(b).name << ": " << it->second.why;
      EXPECT_GT(clamp, kMostClamp) << trial << " " << h.bodypart(b).name
                                   << " is within the limits now: drop it from the list";
    }
  }
}

std::vector<std::string> trials() {
  std::vector<std::string> t = test::shared_trials();
  if (t.empty()) t.push_back("");
  return t;
}

INSTANTIATE_TEST_SUITE_P(Shared, ImportLimits, testing::ValuesIn(trials()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.param.empty() ? std::string("absent") : "trial_" + i.param;
                         });

// Every listed case names a trial of the shared set and a bodypart of the humanoid.
TEST(ImportLimits, TheListNamesRealTrialsAndBodyparts) {
  const std::vector<std::string> t = test::shared_trials();
  if (t.empty()) GTEST_SKIP() << "no shared trials";
  for (const auto& [key, e] : exceptions()) {
    EXPECT_NE(std::find(t.begin(), t.end(), key.first), t.end()) << key.first;
    EXPECT_GE(humanoid().find_bodypart(key.second), 0) << key.second;
    EXPECT_GT(e.most, kMostClamp) << key.first << " " << key.second;
  }
}

}  // namespace
}  // namespace shaker

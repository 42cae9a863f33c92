// The humanoid's mass-speed limits (motion/mass_speed_table.cc) are what the analyser measures
// on the fast CMU trials it names, imported onto the humanoid at 30 fps; on a drift the test
// prints the table to paste.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "clip/sampled_primitive.h"
#include "ik/mass_speed.h"
#include "io/bvh.h"
#include "io/import_bvh.h"
#include "motion/transition_plan.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

const std::filesystem::path kDir = std::filesystem::path(SHAKER_SHARED_DIR) / "mocap" / "cmu";
constexpr const char* kFastTrials[] = {"79_91", "79_08", "02_04", "49_04", "06_14"};

TEST(MassSpeedTable, IsWhatTheAnalyserMeasuresOnTheFastTrials) {
  if (!std::filesystem::exists(kDir)) GTEST_SKIP() << kDir << " is absent";
  std::vector<ClipPtr> motions;
  ImportOptions options;
  options.fps = 30.0;
  for (const char* trial : kFastTrials) {
    const BvhMotion bvh = read_bvh_file((kDir / (std::string(trial) + ".bvh")).string());
    ImportedMotion m = import_bvh(bvh, humanoid(), options);
    motions.push_back(std::make_shared<const SampledPrimitive>(humanoid(), std::move(m.frames)));
  }
  const ik::MassSpeedLimits measured = ik::analyse_mass_speed_limits(motions, 30.0);
  const std::vector<double> table = mass_speed_limits(humanoid());
  std::ostringstream paste;
  // A lateral pair takes the larger of its two limits.
  std::vector<double> expected = measured.limit;
  for (int g = 0; g < humanoid().group_count(); ++g) {
    std::string other = humanoid().group_name(g);
    if (other.rfind("Left_", 0) == 0)
      other.replace(0, 5, "Right_");
    else if (other.rfind("Right_", 0) == 0)
      other.replace(0, 6, "Left_");
    expected[g] = std::max(measured.limit[g], measured.limit[humanoid().group_index(other)]);
  }
  for (int g = 0; g < humanoid().group_count(); ++g) {
    paste << "{\"" << humanoid().group_name(g) << "\", " << std::fixed;
    paste.precision(1);
    paste << expected[g] << "}, ";
  }
  for (int g = 0; g < humanoid().group_count(); ++g) {
    EXPECT_NEAR(table[g], expected[g], 0.1) << humanoid().group_name(g) << "\n" << paste.str();
  }
}

TEST(MassSpeedTable, EveryHumanoidGroupHasAPositiveLimit) {
  const std::vector<double> table = mass_speed_limits(humanoid());
  ASSERT_EQ(int(table.size()), humanoid().group_count());
  for (double v : table) EXPECT_GT(v, 5.0);
}

}  // namespace
}  // namespace shaker::motion

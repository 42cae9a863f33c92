// import-bvh --clean measured from outside (issue 17): every shared CMU trial at 30 and at 120
// fps, imported, cleaned, written as our BVH and read back, then measured by the quality module
// on the written file's own contacts (io/import_quality.h): the skate left on them, pops on
// every standard handle against the uncleaned motion's, penetration and joint limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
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

// The frames as import-bvh writes them and as another tool reads them back: our BVH.
SampledFrames written(const SampledFrames& frames) {
  return import_bvh(parse_bvh(format_bvh(humanoid(), frames), "written.bvh"), humanoid()).frames;
}

struct Trial {
  std::string file;
  double fps = 0.0;
};

class CleanedTrial : public testing::TestWithParam<Trial> {
 protected:
  void SetUp() override {
    if (GetParam().file.empty()) GTEST_SKIP() << "no CMU files: " << kDir << " is absent";
  }
};

TEST_P(CleanedTrial, MeasuredOnTheWrittenFile) {
  const CharacterModel& h = humanoid();
  const Trial& t = GetParam();
  ImportOptions o;
  o.fps = t.fps;
  if (t.file == "16_01.bvh") o.source_fps = 120.0;  // amc2bvh's wrong header
  const ImportedMotion m = import_bvh(read_bvh_file((kDir / t.file).string()), h, o);
  const PinnedPlants p = pin_plants(h, m.frames, m.footsteps, 2);
  const SampledFrames before = written(m.frames), after = written(p.frames);
  const quality::Metrics qb = imported_quality(h, before), qa = imported_quality(h, after);
  const std::vector<quality::HandlePop> pb = quality::handle_pop_ratios(quality_frames(h, before));
  const std::vector<quality::HandlePop> pa = quality::handle_pop_ratios(quality_frames(h, after));
  std::cout << "[ figures  ] " << t.file << " @" << t.fps << ": skate " << qb.skate_mm << " -> "
            << qa.skate_mm << " mm (p95 " << qb.skate_p95_mm << " -> " << qa.skate_p95_mm
            << "), penetration " << qb.penetration_mm << " -> " << qa.penetration_mm
            << " mm, limits " << qb.limit_violations << " -> " << qa.limit_violations << ", pop "
            << qb.pop_ratio << " -> " << qa.pop_ratio << "\n";
  for (size_t i = 0; i < pa.size(); ++i) {
    if (pa[i].pop_ratio <= pb[i].pop_ratio) continue;
    std::cout << "[ pops     ] " << t.file << " @" << t.fps << " " << pa[i].handle << ": "
              << pb[i].pop_ratio << " (frame " << pb[i].frame << ") -> " << pa[i].pop_ratio
              << " (frame " << pa[i].frame << ")\n";
  }
  EXPECT_LT(qa.skate_mm, 0.5) << t.file;
  EXPECT_LT(qa.penetration_mm, 5.0) << t.file;
  EXPECT_EQ(qa.limit_violations, 0) << t.file;
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_LE(pa[i].pop_ratio, std::max(pb[i].pop_ratio, t.fps < 60.0 ? 2.0 : 0.0))
        << t.file << " " << pa[i].handle << " frame " << pa[i].frame;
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

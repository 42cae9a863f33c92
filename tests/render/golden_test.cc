// Golden images (issue 4): small frames rendered on lavapipe compared with the references in
// tests/render/golden/ within the tolerance of render_fixture.h. On a mismatch the new image
// and a difference image are written to <build>/render_golden_failures/. Regenerate the
// references with:  cmake --build build --target render_golden_update
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/camera.h"
#include "render_fixture.h"

namespace shaker::render::testing {
namespace {

namespace fs = std::filesystem;

Renderer& small_renderer() {
  static Renderer* r = &shared_renderer(RenderSettings{320, 240, 1024});
  return *r;
}

Camera front_camera() {
  Camera c;
  c.name = "golden";
  return c;
}

void check_golden(const std::string& name, const DrawList& list) {
  const Image got = small_renderer().render(list, front_camera());
  const std::string ref = std::string(SHAKER_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
  if (std::getenv("SHAKER_UPDATE_GOLDEN")) {
    write_png(got, ref);
    return;
  }
  ASSERT_TRUE(fs::exists(ref)) << "missing reference " << ref
                               << " (cmake --build build --target render_golden_update)";
  const Image want = read_png(ref);
  const ImageDifference d = compare_images(got, want, kGoldenChannelTolerance);
  if (d.differing_pixels > kGoldenMaxDifferingPixels) {
    const fs::path dir = fs::path(SHAKER_BINARY_DIR) / "render_golden_failures";
    fs::create_directories(dir);
    write_png(got, (dir / (name + ".new.png")).string());
    write_png(difference_image(got, want, kGoldenChannelTolerance),
              (dir / (name + ".diff.png")).string());
    ADD_FAILURE() << name << ": " << d.differing_pixels << " pixels differ by more than "
                  << kGoldenChannelTolerance << " (max " << d.max_channel_difference
                  << "); allowed " << kGoldenMaxDifferingPixels << "; new and diff images in "
                  << dir;
  }
}

class Golden : public RenderTest {};

TEST_F(Golden, RestPose) { check_golden("rest_pose", golden_rest_pose()); }
TEST_F(Golden, ArmRaised) { check_golden("arm_raised", golden_arm_raised()); }
TEST_F(Golden, SeveralActors) { check_golden("several_actors", golden_several_actors()); }
TEST_F(Golden, Shadows) { check_golden("shadows", golden_shadows()); }

TEST_F(Golden, SameFrameTwiceGivesIdenticalBytes) {
  const DrawList list = golden_shadows();
  const Image a = small_renderer().render(list, front_camera());
  small_renderer().render(golden_rest_pose(), front_camera());  // something else in between
  const Image b = small_renderer().render(list, front_camera());
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba);
}

// The references must differ from one another, so a renderer that draws nothing cannot pass.
TEST_F(Golden, ShadowsChangeTheImage) {
  const Image off = small_renderer().render(golden_several_actors(), front_camera());
  const Image on = small_renderer().render(golden_shadows(), front_camera());
  EXPECT_GT(compare_images(off, on, kGoldenChannelTolerance).differing_pixels, 500);
}

}  // namespace
}  // namespace shaker::render::testing

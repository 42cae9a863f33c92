// The scene's light (RenderSettings::light, light_intensity): where shadows fall, how bright the
// lit surfaces are, and every invalid light refused before any GPU work.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/camera.h"
#include "render_fixture.h"

namespace shaker::render::testing {
namespace {

RenderSettings small(const Vec3& light, double intensity = 1.0) {
  RenderSettings s{320, 240, 1024};
  s.light = light;
  s.light_intensity = intensity;
  return s;
}

Image render_with(const RenderSettings& s) {
  Camera c;
  c.name = "light";
  return shared_renderer(s).render(golden_shadows(), c);
}

double luminance(const Image& im, int x, int y) {
  const uint8_t* p = im.pixel(x, y);
  return (p[0] + p[1] + p[2]) / 3.0;
}

bool grey(const Image& im, int x, int y) {
  const uint8_t* p = im.pixel(x, y);
  return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) < 12;
}

// The mean column of the floor's pixels (grey in both) that `a` shows darker than `b` by over 20
// levels: where its shadows fall and b's do not.
double mean_darker_column(const Image& a, const Image& b, int& count) {
  double sum = 0.0;
  count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!grey(a, x, y) || !grey(b, x, y)) continue;
      if (luminance(a, x, y) + 20.0 < luminance(b, x, y)) sum += x, ++count;
    }
  }
  return count ? sum / count : 0.0;
}

class Light : public RenderTest {};

TEST_F(Light, ShadowsFallAwayFromTheLight) {
  const Image from_right = render_with(small({1.0, 1.0, 0.2}));
  const Image from_left = render_with(small({-1.0, 1.0, 0.2}));
  int right_n = 0, left_n = 0;
  const double right_shadow = mean_darker_column(from_right, from_left, right_n);
  const double left_shadow = mean_darker_column(from_left, from_right, left_n);
  // Lit from the right (+x, the image's right for the default camera), the shadows lie left.
  EXPECT_GT(right_n, 300) << right_shadow;
  EXPECT_GT(left_n, 300) << left_shadow;
  EXPECT_LT(right_shadow + 30.0, left_shadow);
}

TEST_F(Light, IntensityScalesTheLitSurfaces) {
  const Image full = render_with(small(light_direction(), 1.0));
  const Image half = render_with(small(light_direction(), 0.5));
  double full_sum = 0.0, half_sum = 0.0;
  for (int y = 0; y < full.height; ++y) {
    for (int x = 0; x < full.width; ++x) {
      full_sum += luminance(full, x, y), half_sum += luminance(half, x, y);
    }
  }
  const double pixels = double(full.width) * full.height;
  // The floor's lit level drops from 0.38 + 0.62 y to 0.38 + 0.31 y of its colour.
  EXPECT_GT((full_sum - half_sum) / pixels, 10.0);
}

TEST_F(Light, TheDefaultLightIsTheGoldenImagesLight) {
  RenderSettings plain{320, 240, 1024};
  Camera c;
  const Image a = shared_renderer(plain).render(golden_shadows(), c);
  const Image b = render_with(small(2.0 * light_direction(), 1.0));  // any length
  EXPECT_EQ(compare_images(a, b, 0).differing_pixels, 0);
}

void expect_refused(const RenderSettings& s, const std::string& words) {
  try {
    Renderer r(test_gpu(), s);
    ADD_FAILURE() << "accepted a light that should be refused (" << words << ")";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST_F(Light, InvalidLightsAreRefused) {
  expect_refused(small({0.0, 0.0, 0.0}), "finite non-zero");
  expect_refused(small({std::nan(""), 1.0, 0.0}), "finite non-zero");
  expect_refused(small({1.0, 0.05, 0.0}), "6 degrees above the horizon");
  expect_refused(small({0.0, -1.0, 0.0}), "found elevation -90");
  expect_refused(small(light_direction(), -0.1), "intensity must lie in 0..10");
  expect_refused(small(light_direction(), 10.5), "intensity must lie in 0..10");
  expect_refused(small(light_direction(), std::nan("")), "intensity must lie in 0..10");
}

}  // namespace
}  // namespace shaker::render::testing

// Clip-time-warp: monotone map, exact inverse, extreme keys, invalid keys.
#include "clip/time_warp.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"
#include "core/hermite.h"

namespace shaker::test {
namespace {

// Keys with wildly different step ratios: plain Catmull-Rom runs time backwards here.
const std::vector<TimeWarpKey> kAdversarial = {{0.0, 0.0},    {0.6, 0.01},  {0.601, 0.5},
                                               {0.602, 0.51}, {0.95, 0.52}, {1.0, 2.0}};

TEST(ClipTimeWarp, PlainCatmullRomWouldRunBackwards) {
  std::vector<double> w, o;
  for (const auto& k : kAdversarial) {
    w.push_back(k.warped);
    o.push_back(k.original);
  }
  double prev = -1.0, worst = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = 2.0 * i / 20000;
    const size_t s = find_segment(w, t);
    const double v = hermite(w[s], o[s], catmull_rom_tangent<double>(w, o, s), w[s + 1], o[s + 1],
                             catmull_rom_tangent<double>(w, o, s + 1), t);
    if (i > 0) worst = std::min(worst, v - prev);
    prev = v;
  }
  EXPECT_LT(worst, -1e-4);  // the adversarial case really is adversarial
}

TEST(ClipTimeWarp, MonotoneForAdversarialKeys) {
  const ClipTimeWarp warp(keyframed_motion(1.0), kAdversarial);
  double prev = warp.original_time(-0.5);
  for (int i = 1; i <= 30000; ++i) {
    const double t = -0.5 + 3.0 * i / 30000;
    const double o = warp.original_time(t);
    EXPECT_GE(o, prev) << "at warped " << t;
    EXPECT_GE(warp.rate(t), -1e-12);
    prev = o;
  }
  for (const auto& k : kAdversarial) EXPECT_EQ(warp.original_time(k.warped), k.original);
}

TEST(ClipTimeWarp, InverseRoundTrips) {
  const ClipTimeWarp warp(keyframed_motion(1.0), kAdversarial);
  double worst = 0.0;
  for (int i = 0; i <= 5000; ++i) {
    const double o = -0.3 + 1.6 * i / 5000;
    worst = std::max(worst, std::fabs(warp.original_time(warp.warped_time_from_original(o)) - o));
    const double w = -0.3 + 2.6 * i / 5000;
    worst = std::max(worst, std::fabs(warp.warped_time_from_original(warp.original_time(w)) - w) *
                                std::min(1.0, std::fabs(warp.rate(w)) + 1e-3));
  }
  EXPECT_LT(worst, 1e-9);
  for (const auto& k : kAdversarial)
    EXPECT_EQ(warp.warped_time_from_original(k.original), k.warped);
}

TEST(ClipTimeWarp, DecreasingKeysReverseTime) {
  const auto clip = keyframed_motion(1.0);
  const ClipTimeWarp warp(clip, {{1.0, 0.0}, {0.7, 0.2}, {0.0, 2.0}});
  double prev = warp.original_time(-1.0);
  for (int i = 1; i <= 4000; ++i) {
    const double t = -1.0 + 4.0 * i / 4000;
    const double o = warp.original_time(t);
    EXPECT_LE(o, prev);
    prev = o;
    EXPECT_NEAR(warp.original_time(warp.warped_time_from_original(o)), o, 1e-9);
  }
  EXPECT_DOUBLE_EQ(warp.interval().start, 0.0);
  EXPECT_DOUBLE_EQ(warp.interval().end, 2.0);
  // Beyond the extreme keys time runs at rate -1 from them.
  EXPECT_DOUBLE_EQ(warp.original_time(-0.25), 1.25);
  EXPECT_DOUBLE_EQ(warp.original_time(2.5), -0.5);
  EXPECT_LT(pose_distance(pose_of(warp, 0.2), pose_of(*clip, 0.7)), 1e-15);
}

TEST(ClipTimeWarp, ExtremeKeysAndEvaluation) {
  const auto clip = keyframed_motion(1.0);
  const ClipTimeWarp warp(clip, {{0.5, 1.0}, {0.0, 0.0}, {1.0, 3.0}});  // any order
  EXPECT_DOUBLE_EQ(warp.original_time(-0.25), -0.25);
  EXPECT_DOUBLE_EQ(warp.original_time(3.5), 1.5);
  EXPECT_DOUBLE_EQ(warp.interval().start, 0.0);
  EXPECT_DOUBLE_EQ(warp.interval().end, 3.0);
  for (double t : {0.3, 1.0, 2.2}) {
    const double o = warp.original_time(t);
    EXPECT_LT(pose_distance(pose_of(warp, t), pose_of(*clip, o)), 1e-15);
    EXPECT_EQ(warp.defined_groups(t), clip->defined_groups(o));
    EXPECT_EQ(warp.translation(t), clip->translation(o));
  }
  const ClipTimeWarp shift(clip, {{0.0, 2.0}});
  EXPECT_DOUBLE_EQ(shift.original_time(2.5), 0.5);
  EXPECT_DOUBLE_EQ(shift.interval().start, 2.0);
  EXPECT_DOUBLE_EQ(shift.interval().end, 3.0);
  const auto scaled = make_time_scale(clip, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(static_cast<const ClipTimeWarp&>(*scaled).original_time(1.0), 0.5);
}

TEST(ClipTimeWarp, RejectsInvalidKeys) {
  const auto clip = keyframed_motion(1.0);
  EXPECT_THROW(ClipTimeWarp(nullptr, {{0.0, 0.0}}), Error);
  EXPECT_THROW(ClipTimeWarp(clip, {}), Error);
  EXPECT_THROW(ClipTimeWarp(clip, {{0.0, NAN}}), Error);
  EXPECT_THROW(ClipTimeWarp(clip, {{INFINITY, 0.0}}), Error);
  EXPECT_THROW(ClipTimeWarp(clip, {{0.0, 0.0}, {1.0, 0.0}}), Error);  // one warped time twice
  EXPECT_THROW(ClipTimeWarp(clip, {{0.0, 0.0}, {0.5, 1.0}, {0.5, 2.0}}), Error);  // flat
  try {
    ClipTimeWarp(clip, {{0.0, 0.0}, {1.0, 1.0}, {0.5, 2.0}});
    FAIL() << "non-monotone keys accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not monotone"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_time_scale(clip, 1.0, 1.0), Error);
}

}  // namespace
}  // namespace shaker::test

#include "motion/base_motion_blend.h"

#include <gtest/gtest.h>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"

namespace shaker::motion {
namespace {

// A base motion raising the left arm to `angle` degrees at key-time 'peak'.
BaseMotion raise(double angle, double peak) {
  BaseMotion b;
  b.name = "raise";
  b.key_times = {{"start", 0.0}, {"peak", peak}, {"end", 2.0}};
  const int bicep = humanoid().bodypart_index("L_Bicep");
  b.keys = {{0.0, {{bicep, {0, 0, 0}}}, {}},
            {peak, {{bicep, {0, 0, angle}}}, {}},
            {2.0, {{bicep, {0, 0, 0}}}, {}}};
  return b;
}

TEST(BlendBaseMotions, WeightOneReproducesTheBaseMotion) {
  const CharacterModel& m = humanoid();
  const BaseMotion a = raise(90, 1.0), b = raise(30, 0.5);
  const ClipPtr ca = base_motion_clip(a, m), cb = base_motion_clip(b, m);
  const WeightedClip in[] = {{ca, a.key_times, 1.0}, {cb, b.key_times, 0.0}};
  const BlendedMotion r = blend_base_motions(in, blend_key_times(in, 0.0));
  for (double t : {0.0, 0.3, 1.0, 1.7}) {
    Pose x, y;
    r.clip->pose(t, x);
    ca->pose(t, y);
    EXPECT_EQ(x.rotations[m.bodypart_index("L_Bicep")], y.rotations[m.bodypart_index("L_Bicep")]);
  }
}

TEST(BlendBaseMotions, KeyTimesAreTheWeightedMeanAndAligned) {
  const CharacterModel& m = humanoid();
  const BaseMotion a = raise(90, 1.0), b = raise(30, 0.5);
  const WeightedClip in[] = {{base_motion_clip(a, m), a.key_times, 0.25},
                             {base_motion_clip(b, m), b.key_times, 0.75}};
  const std::vector<KeyTime> k = blend_key_times(in, 3.0);
  EXPECT_DOUBLE_EQ(k[0].seconds, 3.0);
  EXPECT_DOUBLE_EQ(k[1].seconds, 3.0 + 0.25 * 1.0 + 0.75 * 0.5);
  EXPECT_DOUBLE_EQ(k[2].seconds, 5.0);
  const BlendedMotion r = blend_base_motions(in, k);
  // At the blended peak both operands are at their own peaks: 0.25 * 90 + 0.75 * 30 = 45 deg.
  Pose p;
  r.clip->pose(k[1].seconds, p);
  EXPECT_NEAR(rotation_angle(p.rotations[m.bodypart_index("L_Bicep")]) * kRadToDeg, 45.0, 1e-9);
}

TEST(BlendBaseMotions, InvalidInputs) {
  const CharacterModel& m = humanoid();
  const BaseMotion a = raise(90, 1.0);
  BaseMotion renamed = raise(30, 0.5);
  renamed.key_times[1].name = "top";
  const ClipPtr c = base_motion_clip(a, m);
  EXPECT_THROW(blend_base_motions({}, a.key_times), Error);
  const WeightedClip negative[] = {{c, a.key_times, -0.5}, {c, a.key_times, 1.5}};
  EXPECT_THROW(blend_base_motions(negative, a.key_times), Error);
  const WeightedClip short_sum[] = {{c, a.key_times, 0.5}};
  EXPECT_THROW(blend_base_motions(short_sum, a.key_times), Error);
  const WeightedClip names[] = {{c, a.key_times, 0.5}, {c, renamed.key_times, 0.5}};
  EXPECT_THROW(blend_base_motions(names, a.key_times), Error);
  const WeightedClip null_clip[] = {{nullptr, a.key_times, 1.0}};
  EXPECT_THROW(blend_base_motions(null_clip, a.key_times), Error);
  const WeightedClip ok[] = {{c, a.key_times, 1.0}};
  EXPECT_THROW(blend_base_motions(ok, std::span(a.key_times).first(2)), Error);
}

}  // namespace
}  // namespace shaker::motion

// Sampling a clip into frames for measuring.
#include <gtest/gtest.h>

#include <limits>

#include "clip/sampled_primitive.h"
#include "quality_fixtures.h"

namespace shaker::quality::test {
namespace {

// `frames` frames at `fps` from `start`, the root sliding 10 mm per frame along x.
std::shared_ptr<const SampledPrimitive> slide_clip(double fps, int frames, double start,
                                                   GroupSet groups = 0) {
  SampledFrames f;
  f.fps = fps;
  f.start = start;
  f.frame_count = frames;
  f.groups = groups ? groups : H().all_groups();
  for (int i = 0; i < frames; ++i) {
    f.root.push_back(rest().root + Vec3(0.01 * i, 0.0, 0.0));
    for (int b = 0; b < H().bodypart_count(); ++b)
      f.rotations.push_back(b == kLShin ? Vec3(0.3, 0.0, 0.0) : Vec3(0.0));
  }
  return std::make_shared<const SampledPrimitive>(H(), f);
}

TEST(QualitySampleClip, FramesOverTheIntervalFromItsStart) {
  // 1 s from t = 0.5 at 30 fps: 31 frames, frame 0 at 0.5 s; resampled at 60 fps: 61 frames
  // half a step apart.
  const auto clip = slide_clip(30.0, 31, 0.5);
  const MotionFrames m = sample_clip(*clip, 30.0);
  EXPECT_EQ(m.model, &H());
  EXPECT_EQ(m.start, 0.5);
  ASSERT_EQ(m.poses.size(), 31u);
  EXPECT_NEAR(m.poses[30].root.x, 0.30, 1e-12);
  EXPECT_NEAR(angle_between(m.poses[7].rotations[kLShin], quat_exp(Vec3(0.3, 0, 0))), 0.0, 1e-12);
  const MotionFrames fine = sample_clip(*clip, 60.0);
  ASSERT_EQ(fine.poses.size(), 61u);
  EXPECT_NEAR(fine.poses[1].root.x, 0.005, 1e-12);
  // Measured: 10 mm per frame of skate, 5 at 60 fps.
  EXPECT_NEAR(measure(m, {{"L_Foot.heel", 0, 30}}).skate_mm, 10.0, 1e-6);
  EXPECT_NEAR(measure(fine, {{"L_Foot.heel", 0, 60}}).skate_mm, 5.0, 1e-6);
}

TEST(QualitySampleClip, AOneFrameClipGivesOneFrame) {
  EXPECT_EQ(sample_clip(*slide_clip(30.0, 1, 0.0), 30.0).poses.size(), 1u);
}

TEST(QualitySampleClip, RejectsBadInput) {
  const auto clip = slide_clip(30.0, 4, 0.0);
  for (double fps : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    try {
      sample_clip(*clip, fps);
      FAIL() << fps;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                "quality: frame rate " + format_number(fps) + " is not positive and finite");
    }
  }
  try {
    sample_clip(*slide_clip(30.0, 4, 0.0, group_bit(kGroupWaist)), 30.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "quality: the clip lacks some bodypart-groups of 'humanoid' at 0 s (frame 0)");
  }
  try {
    sample_clip(*clip, 1e9);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "quality: a clip of 0.1 s at 1e+09 fps has more than 216000 frames");
  }
}

}  // namespace
}  // namespace shaker::quality::test

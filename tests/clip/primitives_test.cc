// Clip-primitives: sampled frames, keyframed curves, and the frame recorder.
#include <gtest/gtest.h>

#include "clip/recorder.h"
#include "clip_fixtures.h"
#include "core/error.h"

namespace shaker::test {
namespace {

TEST(SampledPrimitive, ExactAtFrames) {
  const auto clip = sampled_motion(30.0, 31);
  for (int i = 0; i <= 30; i += 5) {
    const double t = i / 30.0;
    const Pose p = pose_of(*clip, t);
    for (int b = 0; b < H().bodypart_count(); ++b)
      EXPECT_LT(angle_between(p.rotations[b], swing(b, t)), 1e-12) << b << " at frame " << i;
    EXPECT_LT(glm::length(p.root - walk_root(t)), 1e-15);
  }
  EXPECT_DOUBLE_EQ(clip->interval().end, 1.0);
}

TEST(SampledPrimitive, SlerpsMidway) {
  const auto clip = sampled_motion(30.0, 31);
  const double t0 = 7 / 30.0, t1 = 8 / 30.0, tm = 7.5 / 30.0;
  for (int b : {int(kLBicep), int(kRThigh), int(kHead)}) {
    const Quat a = clip->rotation(b, t0), c = clip->rotation(b, t1), m = clip->rotation(b, tm);
    const double whole = angle_between(a, c);
    ASSERT_GT(whole, 0.01);
    EXPECT_NEAR(angle_between(a, m), 0.5 * whole, 1e-12);
    EXPECT_NEAR(angle_between(m, c), 0.5 * whole, 1e-12);
  }
  EXPECT_LT(glm::length(clip->translation(tm) - 0.5 * (walk_root(t0) + walk_root(t1))), 1e-15);
  // Outside the interval the nearest frame holds.
  EXPECT_LT(glm::length(clip->translation(5.0) - walk_root(1.0)), 1e-15);
}

TEST(SampledPrimitive, RejectsInvalidInput) {
  const SampledFrames good = sampled_frames(30.0, 4);
  auto with = [&](auto edit) {
    SampledFrames f = good;
    edit(f);
    return f;
  };
  EXPECT_NO_THROW(SampledPrimitive(H(), good));
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.fps = 0.0; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.fps = -30.0; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.fps = NAN; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.start = INFINITY; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.frame_count = 0; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.root.pop_back(); })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.rotations.pop_back(); })),
               Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.groups = 0; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.groups |= 1u << 20; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.root[1].y = NAN; })), Error);
  EXPECT_THROW(SampledPrimitive(H(), with([](SampledFrames& f) { f.rotations[3].x = INFINITY; })),
               Error);
}

TEST(KeyframedPrimitive, HitsKeysExactly) {
  const auto clip = keyframed_motion(1.0, 0.125);
  for (int i = 0; i <= 8; ++i) {
    const double t = i * 0.125;
    const Pose p = pose_of(*clip, t);
    for (int b = 0; b < H().bodypart_count(); ++b)
      EXPECT_LT(angle_between(p.rotations[b], swing(b, t)), 1e-15) << b << " at " << t;
    EXPECT_LT(glm::length(p.root - walk_root(t)), 1e-15);
  }
}

// The angular velocity from the left equals the one from the right at every interior key (C1),
// which holds only when the end tangent goes through the exponential map's Jacobian.
TEST(KeyframedPrimitive, AngularVelocityContinuousAtKeys) {
  const auto clip = keyframed_motion(1.0, 0.25);
  const double h = 1e-6;
  double worst = 0.0, typical = 0.0;
  for (double tk : {0.25, 0.5, 0.75}) {
    for (int b = 0; b < H().bodypart_count(); ++b) {
      const Quat q = clip->rotation(b, tk);
      const Vec3 left = quat_log(q * glm::conjugate(clip->rotation(b, tk - h))) / h;
      const Vec3 right = quat_log(clip->rotation(b, tk + h) * glm::conjugate(q)) / h;
      worst = std::max(worst, glm::length(left - right));
      typical = std::max(typical, glm::length(right));
    }
  }
  EXPECT_GT(typical, 1.0);  // rad/s: the curves really move
  EXPECT_LT(worst, 1e-3);
}

TEST(KeyframedPrimitive, TracksTheSwingAndTheBezierCurve) {
  const auto clip = keyframed_motion(1.0, 0.125);
  // Away from the end segments (which start and end at rest), a C1 cubic through dense keys of
  // a sine stays close to the sine, and close to Shoemake's spherical Bezier with the same
  // tangents (the de Casteljau form this evaluation replaced).
  std::vector<double> times;
  for (int i = 0; i <= 8; ++i) times.push_back(i * 0.125);
  double to_swing = 0.0, to_bezier = 0.0;
  for (int b = 0; b < H().bodypart_count(); ++b) {
    std::vector<Quat> keys, aligned;
    for (double t : times) keys.push_back(swing(b, t));
    const auto ctl = spherical_controls(times, keys, aligned);
    for (int i = 0; i <= 100; ++i) {
      const double t = 0.125 + 0.75 * i / 100.0;
      const size_t s = std::min<size_t>(size_t(t / 0.125), 7);
      const double u = (t - times[s]) / 0.125;
      const Quat bez = spherical_bezier(aligned[s], ctl[s].a, ctl[s].b, aligned[s + 1], u);
      to_swing = std::max(to_swing, angle_between(clip->rotation(b, t), swing(b, t)));
      to_bezier = std::max(to_bezier, angle_between(clip->rotation(b, t), bez));
    }
  }
  EXPECT_LT(to_swing, 0.01);
  EXPECT_LT(to_bezier, 0.005);
}

TEST(KeyframedPrimitive, RejectsInvalidInput) {
  auto good = [] {
    KeyframedCurves c;
    c.groups = H().all_groups();
    c.rotations.resize(H().bodypart_count());
    c.rotations[kLBicep] = {{0.0, 1.0}, {identity_quat(), quat_exp(Vec3(0.3, 0, 0))}};
    c.root = {{0.0, 1.0}, {Vec3(0, 1, 0), Vec3(0, 1, 1)}};
    return c;
  };
  auto with = [&](auto edit) {
    KeyframedCurves c = good();
    edit(c);
    return c;
  };
  EXPECT_NO_THROW(KeyframedPrimitive(H(), good()));
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.rotations.pop_back(); })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.groups = 0; })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.groups |= 1u << 9; })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.rotations[kLBicep].times[1] = 0.0; })),
               Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.rotations[kLBicep].times[0] = NAN; })),
               Error);
  EXPECT_THROW(KeyframedPrimitive(
                   H(), with([](auto& c) { c.rotations[kLBicep].values[1] = Quat(2.0, 0, 0, 0); })),
               Error);
  EXPECT_THROW(
      KeyframedPrimitive(H(), with([](auto& c) { c.rotations[kLBicep].values.pop_back(); })),
      Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.root.values.pop_back(); })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.root.values[0].x = NAN; })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) { c.root.times = {1.0, 0.5}; })), Error);
  EXPECT_THROW(KeyframedPrimitive(H(), with([](auto& c) {
                                    c.root = {};
                                    c.rotations[kLBicep] = {};
                                  })),
               Error);
}

TEST(FrameRecorder, RoundTripsAClip) {
  const auto source = keyframed_motion(1.0, 0.125);
  FrameRecorder rec(H(), 30.0, 0.0, 31, H().all_groups());
  rec.record_clip(*source);
  const auto recorded = rec.finish();
  EXPECT_DOUBLE_EQ(recorded->interval().end, 1.0);
  for (int f = 0; f <= 30; ++f) {
    const double t = f / 30.0;
    EXPECT_LT(pose_distance(pose_of(*recorded, t), pose_of(*source, t)), 1e-12) << f;
  }
}

TEST(FrameRecorder, RejectsInvalidInput) {
  EXPECT_THROW(FrameRecorder(H(), 30.0, 0.0, 0, H().all_groups()), Error);
  EXPECT_THROW(FrameRecorder(H(), 0.0, 0.0, 10, H().all_groups()), Error);
  EXPECT_THROW(FrameRecorder(H(), NAN, 0.0, 10, H().all_groups()), Error);
  EXPECT_THROW(FrameRecorder(H(), 30.0, NAN, 10, H().all_groups()), Error);
  EXPECT_THROW(FrameRecorder(H(), 30.0, 0.0, 10, 0), Error);
  EXPECT_THROW(FrameRecorder(H(), 30.0, 0.0, 10, 1u << 12), Error);
  FrameRecorder rec(H(), 30.0, 0.0, 3, H().all_groups());
  const Pose p = H().rest_pose();
  EXPECT_THROW(rec.record(3, p), Error);
  EXPECT_THROW(rec.record(-1, p), Error);
  rec.record(0, p);
  rec.record(2, p);
  EXPECT_THROW(rec.finish(), Error);  // frame 1 missing
  rec.record(1, p);
  EXPECT_NO_THROW(rec.finish());
}

}  // namespace
}  // namespace shaker::test

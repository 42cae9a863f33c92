// The clean's floor lift (io/floor_lift.h) on a motion built in code: the humanoid standing
// still while its whole body sinks 15 mm into the floor and comes back up (a smooth dip over
// frames 20..36), the feet on the floor throughout.
#include "io/floor_lift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "cleaned_trials.h"
#include "core/error.h"
#include "fixtures/rest_frames.h"
#include "io/footsteps.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

constexpr int kFrames = 60;
constexpr double kFps = 30.0;
constexpr double kDip = 0.015;  // metres

SampledFrames sinking_stance() {
  const CharacterModel& h = humanoid();
  SampledFrames f = fixtures::rest_frames(h, kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) {
    const double s = i >= 20 && i <= 36 ? std::sin(kPi * (i - 20) / 16.0) : 0.0;
    f.root[i] -= Vec3(0.0, kDip * s * s, 0.0);
  }
  return f;
}

// Per frame, the lowest y of any solid.
std::vector<double> lowest(const SampledFrames& frames) {
  const CharacterModel& h = humanoid();
  std::vector<double> out;
  Pose pose;
  std::vector<Transform> world(h.bodypart_count());
  for (int f = 0; f < frames.frame_count; ++f) {
    sampled_pose(frames, f, h.bodypart_count(), pose);
    world_transforms(h, pose, world);
    double y = 1e9;
    for (int b = 0; b < h.bodypart_count(); ++b)
      y = std::min(y, lowest_point(h.bodypart(b), world[b]));
    out.push_back(y);
  }
  return out;
}

bool same_frame(const SampledFrames& a, const SampledFrames& b, int f) {
  const int n = humanoid().bodypart_count();
  if (a.root[f] != b.root[f]) return false;
  for (int j = 0; j < n; ++j)
    if (a.rotations[size_t(f) * n + j] != b.rotations[size_t(f) * n + j]) return false;
  return true;
}

TEST(FloorLift, LiftsASunkBodyOntoTheFloorAndLeavesTheRest) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = sinking_stance();
  const std::vector<double> before = lowest(in);
  EXPECT_NEAR(before[0], 0.0, 1e-9);  // the rest pose stands on the floor
  EXPECT_NEAR(before[28], -kDip, 1e-9);
  const FloorLift out = lift_out_of_floor(h, in, 1, &in);
  EXPECT_NEAR(out.deepest_before, kDip, 1e-9);
  int sunk = 0;
  for (double y : before) sunk += -y > kSinkTolerance;
  EXPECT_EQ(out.sunk_frames, sunk);
  EXPECT_EQ(out.stretches, 1);
  EXPECT_EQ(out.kept_stretches, 0);
  const std::vector<double> after = lowest(out.frames);
  std::cout << "[ figures  ] deepest " << 1000.0 * out.deepest_before << " -> "
            << 1000.0 * out.deepest_after << " mm over " << out.sunk_frames << " sunk frames, "
            << out.solved_frames << " solved\n";
  EXPECT_LT(out.deepest_after, 1e-5);
  // Resting on the floor, not hovering over it, and the feet where they stood.
  const HandleContacts contacts = own_contacts(h, out.frames);
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_GT(after[f], -1e-5) << f;
    EXPECT_LT(after[f], 1e-4) << f;
    EXPECT_TRUE(contacts.heel[0][f] && contacts.ball[1][f]) << f;
  }
  // The frames beyond the stretch and its eases (kFloorEase, 6 frames) are the input's.
  const int ease = int(std::lround(kFloorEase * kFps));
  for (int f = 0; f < kFrames; ++f) {
    const bool outside = f < 21 - ease || f > 35 + ease;
    if (outside) {
      EXPECT_TRUE(same_frame(in, out.frames, f)) << f;
    }
  }
  EXPECT_FALSE(same_frame(in, out.frames, 28));
}

TEST(FloorLift, IsTheSameForAnyThreadCount) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = sinking_stance();
  const FloorLift one = lift_out_of_floor(h, in, 1), two = lift_out_of_floor(h, in, 2);
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(same_frame(one.frames, two.frames, f)) << f;
}

TEST(FloorLift, LeavesAMotionAboveTheFloorAsItWas) {
  const CharacterModel& h = humanoid();
  SampledFrames in = sinking_stance();
  for (Vec3& r : in.root) r.y += 0.02;  // hovering 5 mm above the floor at the dip's bottom
  const FloorLift out = lift_out_of_floor(h, in);
  EXPECT_EQ(out.sunk_frames, 0);
  EXPECT_EQ(out.stretches, 0);
  EXPECT_EQ(out.solved_frames, 0);
  EXPECT_EQ(out.deepest_before, 0.0);
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(same_frame(in, out.frames, f)) << f;
}

TEST(FloorLift, RejectsFramesThatAreNotTheModelsPoses) {
  const CharacterModel& h = humanoid();
  const SampledFrames good = sinking_stance();
  SampledFrames short_rotations = good, few_groups = good, no_rate = good, shorter = good;
  short_rotations.rotations.pop_back();
  few_groups.groups = group_bit(0);
  no_rate.fps = 0.0;
  shorter.frame_count = 10;
  shorter.root.resize(10);
  shorter.rotations.resize(size_t(10) * h.bodypart_count());
  for (const SampledFrames* bad : {&short_rotations, &few_groups, &no_rate}) {
    EXPECT_THROW(lift_out_of_floor(h, *bad), Error);
    EXPECT_THROW(lift_out_of_floor(h, good, 1, bad), Error);
  }
  try {
    lift_out_of_floor(h, good, 1, &shorter);
    ADD_FAILURE() << "a reference of 10 frames for 60 was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "floor lift: the reference has 10 frames, the motion 60");
  }
}

// The humanoid standing still, its right toes bent down into the floor over frames 20..22 (at
// `angle`); the reference steps its root 10 mm up and back at frame 50, so that every handle's
// worst pop over the motion is past kLiftPop and a lift may take its ratios up to that.
SampledFrames pressed_toes(double angle) {
  const CharacterModel& h = humanoid();
  SampledFrames f = fixtures::rest_frames(h, kFrames, kFps);
  const int toes = h.bodypart_index("R_Toes");
  for (int i = 20; i <= 22; ++i)
    f.rotations[size_t(i) * h.bodypart_count() + toes] = quat_log(axis_angle(Vec3(1, 0, 0), angle));
  return f;
}

// A lift that raises the foot by each frame's depth steps it up in a frame (a pop of its heel and
// ball); spread over the ease it rises and settles, and the toes come out of the floor.
TEST(FloorLift, SpreadsARaiseOverTheEaseWhereFollowingTheDepthPops) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = pressed_toes(0.5);
  const double depth = -lowest(in)[21];
  EXPECT_NEAR(depth, 0.0219, 1e-4);  // the toes' tip
  SampledFrames reference = in;
  reference.root[50].y += 0.01;
  const FloorLift out = lift_out_of_floor(h, in, 1, &reference);
  std::cout << "[ figures  ] pressed toes " << 1000.0 * out.deepest_before << " -> "
            << 1000.0 * out.deepest_after << " mm, " << out.stretches << " lifted, "
            << out.kept_stretches << " left\n";
  EXPECT_NEAR(out.deepest_before, depth, 1e-9);
  EXPECT_EQ(out.stretches, 1);
  EXPECT_EQ(out.kept_stretches, 0);
  EXPECT_LT(out.deepest_after, 1e-4);
  // No handle pops past kLiftPop.
  for (const quality::HandlePop& p : quality::handle_pop_ratios(quality_frames(h, out.frames)))
    EXPECT_LE(p.pop_ratio, kLiftPop + 1e-6) << p.handle << " at frame " << p.frame;
}

// A lift may not give a handle a new pop, nor raise its worst over the motion; past kLiftPop a
// rise of a few hundredths within the worst is allowed (49_02 at 120 fps: 3.927 -> 3.931).
// A capture's first frames sunk beside its worst step (49_04 at 30 fps: the left foot 7.8 mm in
// the floor on frames 0..2, the right heel's 52.6 mm step at frame 4): every lift moving the root
// moved that heel within the solve's tolerance and raised its pop ratio by ~3e-6, and the stretch
// was left sunk. Lifted limb by limb, the root left as it is, it is lifted and the step stays.
TEST(FloorLift, LiftsAStretchBesideTheWorstStepWithoutTheRoot) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("49_04", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const ImportedMotion& m = t->imported;
  const CleanedPlants& p = t->cleaned;
  std::cout << "[ figures  ] 49_04 at 30 fps: deepest " << 1000.0 * p.floor.deepest_before << " -> "
            << 1000.0 * p.floor.deepest_after << " mm, " << p.floor.kept_stretches
            << " stretches left sunk\n";
  EXPECT_EQ(p.floor.kept_stretches, 0);
  EXPECT_LT(p.floor.deepest_after, kSinkTolerance);
  EXPECT_GT(p.floor.deepest_before, 0.007);
  const auto heel = [&](const SampledFrames& f) {
    for (const quality::HandlePop& r : quality::handle_pop_ratios(quality_frames(h, f)))
      if (r.handle == "R_Foot.heel") return r;
    return quality::HandlePop{};
  };
  EXPECT_EQ(heel(p.frames()).frame, 4);
  EXPECT_LE(heel(p.frames()).pop_ratio, heel(m.frames).pop_ratio);
}

TEST(FloorLift, PopBoundAllowsASmallRiseWithinTheMotionsWorst) {
  EXPECT_DOUBLE_EQ(lift_pop_bound(1.5, 8.0), kLiftPop);  // up to kLiftPop where the motion pops
  EXPECT_DOUBLE_EQ(lift_pop_bound(1.5, 1.9), 1.9);       // or to its own worst, if that is less
  EXPECT_DOUBLE_EQ(lift_pop_bound(1.9, 1.9), 1.9);       // never past the worst
  EXPECT_DOUBLE_EQ(lift_pop_bound(3.9266, 51.9), 3.9266 + kLiftPopSlack);
  EXPECT_DOUBLE_EQ(lift_pop_bound(9.75, 9.8), 9.8);
  EXPECT_DOUBLE_EQ(lift_pop_bound(9.8, 9.8), 9.8);
  EXPECT_DOUBLE_EQ(kLiftPopSlack, 0.2);
}

}  // namespace
}  // namespace shaker

// The releases of a foot's nails ramped (io/nail_ramps.h) on a motion built in code: the actor
// stands still, walks off at 5 mm a frame, stands again and walks off again, rigidly (no leg
// moves), with its left heel nailed while it stands; where it walks off it first jumps 20 mm
// (a nail letting go where the capture's foot has moved on) or not at all.
#include "io/nail_ramps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "cleaned_trials.h"
#include "core/error.h"
#include "fixtures/error_of.h"
#include "fixtures/rest_frames.h"
#include "ik/constraint_engine.h"
#include "io/footsteps.h"
#include "io/import_quality.h"
#include "io/pin_plants.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

constexpr int kFrames = 45;
constexpr double kFps = 30.0;
constexpr double kSpeed = 0.005;  // metres a frame while it moves
constexpr double kJump = 0.02;    // metres it jumps as it walks off
constexpr double kRelease = kJump + kSpeed;

// Still on frames 0..14 and 20..30, moving on 15..19 and 31..44, jumping `jump` into 15 and 31.
double travel(int f, double jump) {
  if (f <= 14) return 0.0;
  if (f <= 19) return jump + kSpeed * (f - 14);
  if (f <= 30) return jump + kSpeed * 5;
  return 2 * jump + kSpeed * (5 + f - 30);
}

SampledFrames stand_and_go(double jump = kJump) {
  const CharacterModel& h = humanoid();
  SampledFrames f = fixtures::rest_frames(h, kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) f.root[i] += Vec3(0, 0, travel(i, jump));
  return f;
}

const std::vector<NailRun> kHeelNails = {{.handle = 0, .first = 0, .last = 14},
                                         {.handle = 0, .first = 20, .last = 30}};

// A handle's step into each frame (0 for frame 0), metres.
std::vector<double> handle_steps(const SampledFrames& f, const std::string& handle) {
  const CharacterModel& h = humanoid();
  std::vector<double> steps(f.frame_count, 0.0);
  Pose pose;
  Vec3 last{0.0};
  for (int i = 0; i < f.frame_count; ++i) {
    sampled_pose(f, i, h.bodypart_count(), pose);
    const Vec3 p = handle_position(h, pose, h.handle(handle));
    if (i > 0) steps[i] = glm::length(p - last);
    last = p;
  }
  return steps;
}

// The left heel's.
std::vector<double> heel_steps(const SampledFrames& f) { return handle_steps(f, "L_Foot.heel"); }

// The left leg without the root, as --clean moves it.
GroupSet left_leg(const CharacterModel& h) {
  return ik::chain_groups(h, kLFoot) & ~group_bit(root_group(h));
}

bool same_frame(const SampledFrames& a, const SampledFrames& b, int f) {
  const int n = humanoid().bodypart_count();
  for (int j = 0; j < n; ++j)
    if (a.rotations[size_t(f) * n + j] != b.rotations[size_t(f) * n + j]) return false;
  return a.root[f] == b.root[f];
}

TEST(NailRamps, AReleasedHeelLeavesAtRestAndJoinsThePathAtItsSpeed) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go();
  const GroupSet leg = left_leg(h);
  const RampedNails out = ramp_releases(h, in, 0, kHeelNails, leg);
  EXPECT_EQ(out.ramps, 2);
  EXPECT_EQ(out.dropped, 0);
  const std::vector<double> before = heel_steps(in), after = heel_steps(out.frames);
  EXPECT_NEAR(before[15], kRelease, 1e-9);  // unramped, the heel jumps in one frame
  EXPECT_NEAR(before[31], kRelease, 1e-9);
  // Between the two nails (five free frames) the ramp takes two, and the heel is on the path
  // again from frame 17; after the second, five (kNailRamp at 30 fps), on the path from frame 36.
  EXPECT_LT(after[15], 0.3 * kRelease);
  EXPECT_LT(after[31], 0.1 * kRelease);
  // Its speed rises through the ramp, and no step of it is as long as the jump it spreads.
  for (int f = 31; f < 34; ++f) EXPECT_GT(after[f + 1], after[f]) << "frame " << f;
  for (int f = 0; f < kFrames; ++f) EXPECT_LT(after[f], 0.7 * kRelease) << "frame " << f;
  for (int f : {0, 14, 17, 18, 19, 20, 30, 36, 44})
    EXPECT_TRUE(same_frame(in, out.frames, f)) << "frame " << f;
  EXPECT_FALSE(same_frame(in, out.frames, 15));
  // The same on two threads, bit for bit.
  const RampedNails two = ramp_releases(h, in, 0, kHeelNails, leg, 2);
  EXPECT_EQ(two.frames.rotations, out.frames.rotations);
  EXPECT_EQ(two.frames.root, out.frames.root);
}

// Walking off without a jump, the heel takes the path's speed in one frame, no longer a step than
// the ones after it (pop ratio 1); a ramp leaving at rest would fall behind and outrun the path to
// join it, a pop (1.2 and 1.5).
TEST(NailRamps, ARampOutrunningTheReleaseIsLeftOut) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go(0.0);
  const RampedNails out = ramp_releases(h, in, 0, kHeelNails, left_leg(h));
  EXPECT_EQ(out.ramps, 0);
  EXPECT_EQ(out.dropped, 2);
  EXPECT_EQ(out.frames.rotations, in.rotations);
}

// Walking off with a 2 mm jump, the release is a 7 mm step after 5 mm ones (pop ratio 1.4). The
// second release's ramp catches up in a step longer than that, yet pops less (the quality
// module's pop ratio, 1.24): it is kept. The first's, squeezed into half of a five-frame gap,
// pops more (1.6) and is left out.
TEST(NailRamps, ARampPoppingLessThanItsReleaseIsKeptThoughItStepsFurther) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go(0.002);
  const RampedNails out = ramp_releases(h, in, 0, kHeelNails, left_leg(h));
  EXPECT_EQ(out.release, (std::vector<Release>{Release::kDropped, Release::kRamped}));
  const std::vector<double> before = heel_steps(in), after = heel_steps(out.frames);
  EXPECT_NEAR(before[31], 0.007, 1e-9);
  EXPECT_NEAR(after[15], before[15], 1e-9);
  // The one left out is the pinned frames exactly, though the ramps were solved together.
  for (int f = 15; f <= 17; ++f) EXPECT_TRUE(same_frame(in, out.frames, f)) << "frame " << f;
  double longest = 0.0;
  for (int f = 31; f < 38; ++f) longest = std::max(longest, after[f]);
  std::cout << "[ figures  ] longest step of the kept ramp " << 1000.0 * longest
            << " mm against the release's 7\n";
  EXPECT_GT(longest, before[31]);
  EXPECT_LT(after[31], 0.1 * before[31]);
}

// A nail whose release another pass eased keeps its frames from ramps but is not ramped itself.
TEST(NailRamps, ANailNotToBeRampedIsNot) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go();
  std::vector<NailRun> nails = kHeelNails;
  nails[1].ramped = false;
  const RampedNails out = ramp_releases(h, in, 0, nails, left_leg(h));
  EXPECT_EQ(out.ramps, 1);
  EXPECT_EQ(out.dropped, 0);
  EXPECT_EQ(out.release, (std::vector<Release>{Release::kRamped, Release::kStep}));
  const std::vector<double> before = heel_steps(in), after = heel_steps(out.frames);
  EXPECT_LT(after[15], 0.3 * kRelease);
  for (int f = 18; f < kFrames; ++f) EXPECT_NEAR(after[f], before[f], 1e-9) << "frame " << f;
}

// A ramp whose sole would reach further below the floor than the caller allows is left out: the
// actor standing 10 mm low, any ramp of its heel keeps the sole 10 mm in the floor.
TEST(NailRamps, ARampBelowTheDeepestAllowedIsLeftOut) {
  const CharacterModel& h = humanoid();
  SampledFrames in = stand_and_go();
  for (Vec3& r : in.root) r.y -= 0.01;
  std::vector<NailRun> nails = kHeelNails;
  for (NailRun& n : nails) n.deepest = 0.002;
  const RampedNails deep = ramp_releases(h, in, 0, nails, left_leg(h));
  EXPECT_EQ(deep.ramps, 0);
  EXPECT_EQ(deep.dropped, 2);
  EXPECT_EQ(deep.release, std::vector<Release>(2, Release::kDropped));
  EXPECT_EQ(ramp_releases(h, in, 0, kHeelNails, left_leg(h)).ramps, 2);
}

TEST(NailRamps, WithoutRoomOrNailsTheFramesStay) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go();
  const GroupSet leg = left_leg(h);
  const RampedNails none = ramp_releases(h, in, 0, {}, leg);
  EXPECT_EQ(none.ramps, 0);
  EXPECT_EQ(none.frames.rotations, in.rotations);
  // A nail to the last frame but one leaves no frame for a ramp to join the path on.
  const RampedNails end = ramp_releases(h, in, 1, {{.handle = 1, .first = 30, .last = 43}}, leg);
  EXPECT_EQ(end.ramps, 0);
  EXPECT_EQ(end.frames.root, in.root);
}

// A heel the leg cannot follow held low (06_14 at 30 fps: its left ball nailed 36 mm behind the
// capture's as the hip moves on 20 mm a frame) rises before its release instead: its ramp fitted
// again from inside the nail, toward the path's end point. Dropped, the heel stepped 11 mm at
// frame 61 after steps under 0.02 mm (pop ratio 7.08 against the capture's worst 3.91).
TEST(NailRamps, AHeelTheLegCannotFollowLowRisesBeforeItsRelease) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("06_14", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const CleanedPlants& p = t->cleaned;
  const std::vector<double> steps = heel_steps(p.frames());
  double longest = 0.0;
  for (int f = 55; f <= 65; ++f) longest = std::max(longest, steps[f]);
  double pop = 0.0;
  for (const quality::HandlePop& r : quality::handle_pop_ratios(quality_frames(h, p.frames())))
    if (r.handle == "L_Foot.heel") pop = r.pop_ratio;
  std::cout << "[ figures  ] 06_14 at 30 fps: left heel's longest step on frames 55..65 "
            << 1000.0 * longest << " mm, its pop ratio " << pop << "\n";
  EXPECT_LT(longest, 0.007);    // 6.7 mm, 4.6 at frame 61
  EXPECT_LT(pop, 3.0);          // 2.08
  EXPECT_GT(steps[57], 0.002);  // rising before the nail's last frame, 60
}

// A first pass's ball nail letting go a frame before the second pass's heel nail (13_26 at 30
// fps, the left foot at frame 451): no ramp fits after it, so it leads in, turning about the heel
// from inside its own nail. Freed at once, the ball snapped 11.2 mm sideways at frame 452 after
// steps of 0.01 mm.
TEST(NailRamps, ABallFreedAFrameBeforeTheHeelLeadsIn) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("13_26", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CleanedPlants& p = t->cleaned;
  const std::vector<double> steps = handle_steps(p.frames(), "L_Foot.ball");
  double longest = 0.0;
  for (int f = 446; f <= 453; ++f) longest = std::max(longest, steps[f]);
  std::cout << "[ figures  ] 13_26 at 30 fps: left ball's longest step on frames 446..453 "
            << 1000.0 * longest << " mm\n";
  EXPECT_LT(longest, 0.0035);    // 3.0 mm
  EXPECT_GT(steps[449], 0.001);  // turning before its nail's last frame, 451
}

using fixtures::error_of;

TEST(NailRamps, RefusesAnotherFootOrNailsOutsideTheFrames) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = stand_and_go();
  const GroupSet leg = left_leg(h);
  EXPECT_EQ(error_of([&] { ramp_releases(h, in, 2, kHeelNails, leg); }),
            "nail ramps: foot 2 is neither 0 (left) nor 1 (right)");
  EXPECT_EQ(
      error_of([&] { ramp_releases(h, in, 0, {{.handle = 0, .first = 40, .last = 45}}, leg); }),
      "nail ramps: a nail of handle 0 over frames 40..45 is not a heel (0) or ball (1) "
      "nail within the 45 frames");
  EXPECT_EQ(error_of([&] { ramp_releases(h, in, 0, {{.handle = 2, .first = 0, .last = 5}}, leg); }),
            "nail ramps: a nail of handle 2 over frames 0..5 is not a heel (0) or ball (1) nail "
            "within the 45 frames");
  EXPECT_EQ(error_of([&] { ramp_releases(h, in, 0, {{.handle = 0, .first = 5, .last = 5}}, leg); }),
            "nail ramps: a nail of handle 0 over frames 5..5 is not a heel (0) or ball (1) nail "
            "within the 45 frames");
}

}  // namespace
}  // namespace shaker

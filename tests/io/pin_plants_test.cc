// --clean's plant pinning and the style export on a motion built in code: a stance that drifts
// forward (both feet skating 3.3 mm a frame, slow enough to count as planted) while the left
// leg takes one step in place.
#include "io/pin_plants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "cleaned_trials.h"
#include "core/error.h"
#include "fixtures/error_of.h"
#include "fixtures/rest_frames.h"
#include "io/heel_pitch.h"
#include "io/style_export.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"
#include "style/style_parser.h"
#include "style/style_writer.h"

namespace shaker {
namespace {

constexpr int kFrames = 45;
constexpr double kFps = 30.0;

SampledFrames drifting_step() {
  const CharacterModel& h = humanoid();
  const int n = h.bodypart_count();
  SampledFrames f = fixtures::rest_frames(h, kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) {
    f.root[i] += Vec3(0.1 * i / kFps, 0.0, 0.0);
    if (i >= 15 && i <= 27) {
      const double s = std::sin(kPi * (i - 15) / 12.0);
      f.rotations[size_t(i) * n + kLThigh] = Vec3(-0.6 * s, 0.0, 0.0);
      f.rotations[size_t(i) * n + kLShin] = Vec3(1.0 * s, 0.0, 0.0);
    }
  }
  return f;
}

using fixtures::error_of;

TEST(PinPlants, NailsBothFeetWhereTheyPlantAndKeepsTheSwing) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = drifting_step();
  const std::vector<FootPlant> plants = detect_footsteps(h, in);
  // Right foot planted throughout, the left before and after its step.
  ASSERT_EQ(plants.size(), 3u);
  EXPECT_EQ(plants[0].foot, 0);
  EXPECT_EQ(plants[0].first_frame, 0);
  EXPECT_EQ(plants[1].foot, 1);
  EXPECT_EQ(plants[1].last_frame, kFrames - 1);
  EXPECT_EQ(plants[2].last_frame, kFrames - 1);
  EXPECT_NEAR(max_plant_skate(h, in, plants), 0.1 / kFps, 1e-9);

  const PinnedPlants out = pin_plants(h, in, plants);
  EXPECT_EQ(out.nails, 6);
  EXPECT_TRUE(out.unsolved_frames.empty());
  EXPECT_LT(out.max_residual, 1e-4);
  ASSERT_EQ(out.frames.frame_count, kFrames);
  // On the input's contacts: the frames its nails hold.
  const double skate = max_plant_skate(h, out.frames, plants, handle_contacts(h, in));
  std::cout << "[ figures  ] skate " << 1000.0 * skate << " mm (from " << 100.0 / kFps
            << "), residual " << 1000.0 * out.max_residual << " mm, warp keys " << out.warp_keys
            << "\n";
  EXPECT_LT(skate, 1e-4);
  // On the result's own contacts, a frame the easing brought slow enough to touch skates; the
  // second pass of clean_plants pins those too.
  std::cout << "[ figures  ] on the result's own contacts: "
            << 1000.0 * max_plant_skate(h, out.frames, plants) << " mm, after clean_plants "
            << 1000.0 * max_plant_skate(h, clean_plants(h, in, plants).frames(), plants) << " mm\n";
  EXPECT_LT(max_plant_skate(h, clean_plants(h, in, plants).frames(), plants), 1e-4);
  // The left foot still lifts in the middle of its step.
  Pose p;
  sampled_pose(out.frames, 21, h.bodypart_count(), p);
  EXPECT_GT(handle_position(h, p, h.handle("L_Foot.heel")).y, 0.1);
  // The same on two threads, bit for bit.
  const PinnedPlants two = pin_plants(h, in, plants, 2);
  EXPECT_EQ(two.frames.rotations, out.frames.rotations);
  EXPECT_EQ(two.frames.root, out.frames.root);
}

// 16_11 at 30 fps: the capture pass nails the right ball over frames 51..64; the second pass
// nails the right heel over 47..59 and not the ball. Free, the ball took the leg's new
// displacement as the heel let go (its pop ratio 4.12 over the uncleaned at frame 59); held again
// through the heel's nail, chained to it, it stays put to its own last frame.
TEST(PinPlants, SecondPassHoldsTheFirstsBallThroughItsHeelNail) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("16_11", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const CleanedPlants& c = t->cleaned;
  const std::vector<NailRun>& runs = c.own.feet[1].runs;
  const auto held = std::find_if(runs.begin(), runs.end(), [](const NailRun& r) {
    return r.handle == 1 && r.first <= 59 && r.last >= 60;
  });
  ASSERT_NE(held, runs.end()) << "no right ball nail held through frame 59";
  EXPECT_EQ(c.own.held, 1);  // counted for --clean's report, as the only one held
  EXPECT_EQ(c.capture.held, 0);
  EXPECT_EQ(held->first, 51);
  EXPECT_EQ(held->last, 64);
  EXPECT_TRUE(std::any_of(runs.begin(), runs.end(), [](const NailRun& r) {
    return r.handle == 0 && r.first == 47 && r.last == 59;
  }));
  Pose p;
  sampled_pose(c.frames(), held->first, h.bodypart_count(), p);
  const Vec3 at = handle_position(h, p, h.handle("R_Foot.ball"));
  double moved = 0.0;
  for (int f = held->first; f <= held->last; ++f) {
    sampled_pose(c.frames(), f, h.bodypart_count(), p);
    moved = std::max(moved, glm::length(handle_position(h, p, h.handle("R_Foot.ball")) - at));
  }
  std::cout << "[ figures  ] right ball held " << held->first << ".." << held->last << ", moved "
            << 1000.0 * moved << " mm\n";
  EXPECT_LT(moved, 1e-4);
}

// The actor slides forward 20 mm a frame to frame 9, spikes 30 mm on into frame 10 and back to
// 2 mm at frame 11, then stands: frame 10 reads as a touch (its speed is over frames 9..11),
// bridged over frame 11 to the stance from frame 12. A run begun on that spike nailed the left
// foot where the spike had it, 28 mm from where it stands (131_01's left ball at 30 fps); begun
// at frame 12, the foot is held where it stands.
TEST(PinPlants, ARunOfTouchesDoesNotBeginOnASpike) {
  const CharacterModel& h = humanoid();
  SampledFrames in = fixtures::rest_frames(h, 24, kFps);
  for (int i = 0; i < 24; ++i) {
    const double x = i <= 9 ? 0.02 * (i - 9) : i == 10 ? 0.03 : 0.002;
    in.root[i] += Vec3(x, 0.0, 0.0);
  }
  const HandleContacts touch = handle_contacts(h, in);
  ASSERT_TRUE(touch.heel[0][10] && !touch.heel[0][9] && !touch.heel[0][11] && touch.heel[0][12]);
  const PinnedPlants out = pin_plants(h, in, {{0, 8, 23, 0.0, 0.0, 0.0}});
  ASSERT_EQ(out.feet[0].runs.size(), 2u);
  for (const NailRun& r : out.feet[0].runs) {
    EXPECT_EQ(r.first, 12) << "handle " << r.handle;
    EXPECT_EQ(r.last, 23) << "handle " << r.handle;
  }
  double off = 0.0;
  Pose p, q;
  for (int f = 12; f < 24; ++f) {
    sampled_pose(in, f, h.bodypart_count(), p);
    sampled_pose(out.frames, f, h.bodypart_count(), q);
    for (const char* name : {"L_Foot.heel", "L_Foot.ball"})
      off = std::max(off, glm::length(handle_position(h, q, h.handle(name)) -
                                      handle_position(h, p, h.handle(name))));
  }
  std::cout << "[ figures  ] left foot held " << 1000.0 * off << " mm from where it stands\n";
  EXPECT_LT(off, 1e-4);
}

// The left leg turns 3 degrees a frame at the hip over frames 10..15 and then stands turned: the
// ball swings 8 mm a frame, too fast to touch on frames 10..14, while the heel, close to the
// leg's axis, touches throughout. Held through those frames, the ball has one nail over the
// whole plant and the foot stands flat where it stood (33_01's right ball at 30 fps).
TEST(PinPlants, ABallHeldWhileItsHeelTouchesThroughAShortGap) {
  const CharacterModel& h = humanoid();
  const int n = h.bodypart_count();
  SampledFrames in = fixtures::rest_frames(h, 24, kFps);
  for (int i = 10; i < 24; ++i)
    in.rotations[size_t(i) * n + kLThigh] = Vec3(0.0, 3.0 * kDegToRad * std::min(i - 9, 6), 0.0);
  const HandleContacts touch = handle_contacts(h, in);
  for (int f = 0; f < 24; ++f) EXPECT_TRUE(touch.heel[0][f]) << "frame " << f;
  for (int f = 10; f <= 14; ++f) EXPECT_FALSE(touch.ball[0][f]) << "frame " << f;
  const PinnedPlants out = pin_plants(h, in, {{0, 0, 23, 0.0, 0.0, 0.0}});
  std::vector<NailRun> balls;
  for (const NailRun& r : out.feet[0].runs)
    if (r.handle == 1) balls.push_back(r);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].first, 0);
  EXPECT_EQ(balls[0].last, 23);
  Pose p;
  sampled_pose(out.frames, 0, n, p);
  const Vec3 at = handle_position(h, p, h.handle("L_Foot.ball"));
  double moved = 0.0;
  for (int f = 1; f < 24; ++f) {
    sampled_pose(out.frames, f, n, p);
    moved = std::max(moved, glm::length(handle_position(h, p, h.handle("L_Foot.ball")) - at));
  }
  std::cout << "[ figures  ] left ball moved " << 1000.0 * moved << " mm\n";
  EXPECT_LT(moved, 1e-4);
}

// 79_91 at 120 fps: the second pass nails the left heel over frames 0..298 and the ball over
// 92..406 and 424..496; the first pass's heel nail over 363..496 is held again (hold_earlier). The
// leg alone misses a frame of the second pass's own nails (233..235), away from that held nail:
// let go with every held nail there, the heel was left free where the first pass held it (pop
// rise 0.96); it is held through the pass that takes the root along.
TEST(PinPlants, SecondPassKeepsTheHeldNailsTheLegMeets) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("79_91", 120.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const CleanedPlants& c = t->cleaned;
  EXPECT_TRUE(c.own.unsolved_frames.empty());
  const std::vector<NailRun>& runs = c.own.feet[0].runs;
  const auto held = std::find_if(runs.begin(), runs.end(), [](const NailRun& r) {
    return r.handle == 0 && r.first == 363 && r.last == 496;
  });
  ASSERT_NE(held, runs.end()) << "the first pass's left heel nail 363..496 is not held";
  Pose p;
  sampled_pose(c.own.frames, 363, h.bodypart_count(), p);
  const Vec3 at = handle_position(h, p, h.handle("L_Foot.heel"));
  double moved = 0.0;
  for (int f = 364; f <= 496; ++f) {
    sampled_pose(c.own.frames, f, h.bodypart_count(), p);
    moved = std::max(moved, glm::length(handle_position(h, p, h.handle("L_Foot.heel")) - at));
  }
  std::cout << "[ figures  ] left heel held 363..496, moved " << 1000.0 * moved << " mm\n";
  EXPECT_LT(moved, 1e-4);
}

// Skate counts a handle's move only between frames where it touches in the given contacts.
// 02_06 at 30 fps: the right heel nailed over frames 454..503 with the ball free from 463; the
// leg's solve swung the ball about the heel 12.2 mm in one frame at frame 491 (steps of 2.2 and
// 1.6 around it; the capture's 5.0). Smoothed about the nailed heel (io/heel_pitch.h), the ball
// steps at most a few mm and the heel stays on its nail.
TEST(PinPlants, SecondPassSmoothsTheBallAboutANailedHeel) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("02_06", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const SampledFrames& own = t->cleaned.own.frames;
  auto at = [&](const char* handle, int f) {
    Pose p;
    sampled_pose(own, f, h.bodypart_count(), p);
    return handle_position(h, p, h.handle(handle));
  };
  double step = 0.0, heel = 0.0;
  for (int f = 464; f <= 502; ++f) {
    step = std::max(step, glm::length(at("R_Foot.ball", f) - at("R_Foot.ball", f - 1)));
    heel = std::max(heel, glm::length(at("R_Foot.heel", f) - at("R_Foot.heel", 463)));
  }
  std::cout << "[ figures  ] right ball's largest step over 464..502 " << 1000.0 * step
            << " mm, the heel off its nail " << 1000.0 * heel << " mm\n";
  EXPECT_LT(step, 4e-3);
  EXPECT_LT(heel, 2e-4);
}

// 79_71 at 30 fps: the result's left heel lets go at frame 46 and touches again at 53, 2.9 mm
// from where it left, having risen 3.4 mm: nailed again there, the frames between were a pop at
// frame 52 (2.3 mm between steps of 0.8 and 1.2). The second pass bridges the gap.
TEST(PinPlants, SecondPassBridgesAHeelsLowGap) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("79_71", 30.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const std::vector<NailRun>& runs = t->cleaned.own.feet[0].runs;
  EXPECT_TRUE(std::any_of(runs.begin(), runs.end(), [](const NailRun& r) {
    return r.handle == 0 && r.first <= 46 && r.last >= 53;
  })) << "the left heel is not nailed through frames 46..53";
  auto at = [&](int f) {
    Pose p;
    sampled_pose(t->cleaned.own.frames, f, h.bodypart_count(), p);
    return handle_position(h, p, h.handle("L_Foot.heel"));
  };
  double step = 0.0;
  for (int f = 45; f <= 54; ++f) step = std::max(step, glm::length(at(f) - at(f - 1)));
  std::cout << "[ figures  ] left heel's largest step over 45..54 " << 1000.0 * step << " mm\n";
  EXPECT_LT(step, 5e-4);
}

// 02_04 at 120 fps: the first pass lets the left heel go at frame 376 and the ball at 374, as the
// capture lifts off; on its frames the heel, peeling, reads slow for frame 379 alone (steps 3.36
// in, 1.17 and 2.31 out). Bridged to it, the second pass nailed the heel to 379 and the foot,
// turning about it, peeled the ball up 3.10 and 4.72 mm a frame (the capture's 2.02 and 0.86).
// The run does not end on that touch: the heel is let go where the first pass let it go, and the
// ball steps as the capture's.
TEST(PinPlants, SecondPassDoesNotBridgeToALoneTouch) {
  const std::optional<test::CleanedCapture> t = test::cleaned_shared_trial("02_04", 120.0);
  if (!t) GTEST_SKIP() << "the shared CMU trials are absent";
  const CharacterModel& h = humanoid();
  const CleanedPlants& c = t->cleaned;
  ASSERT_TRUE(handle_contacts(h, c.capture.frames).heel[0][379]);
  auto heel_until = [](const FootPinning& p) {
    for (const NailRun& r : p.runs)
      if (r.handle == 0 && r.first <= 370 && r.last >= 370) return r.last;
    return -1;
  };
  EXPECT_EQ(heel_until(c.capture.feet[0]), 376);
  EXPECT_EQ(heel_until(c.own.feet[0]), 376);
  auto ball = [&](const SampledFrames& frames, int f) {
    Pose p;
    sampled_pose(frames, f, h.bodypart_count(), p);
    return handle_position(h, p, h.handle("L_Foot.ball"));
  };
  double step = 0.0, capture = 0.0;
  for (int f = 376; f <= 383; ++f) {
    step = std::max(step, glm::length(ball(c.own.frames, f) - ball(c.own.frames, f - 1)));
    capture = std::max(capture,
                       glm::length(ball(t->imported.frames, f) - ball(t->imported.frames, f - 1)));
  }
  std::cout << "[ figures  ] left ball's largest step over 376..383 " << 1000.0 * step
            << " mm, the capture's " << 1000.0 * capture << " mm\n";
  EXPECT_LT(step, capture + 2e-4);
}

TEST(PinPlants, SkateIsMeasuredWhereAHandleTouches) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = drifting_step();
  const std::vector<FootPlant> plants = detect_footsteps(h, in);
  HandleContacts touch = handle_contacts(h, in);
  ASSERT_EQ(touch.heel[1].size(), size_t(kFrames));
  EXPECT_TRUE(touch.heel[1][0] && touch.ball[1][kFrames - 1]);
  EXPECT_FALSE(touch.heel[0][21]);  // the left foot in the air
  EXPECT_NEAR(max_plant_skate(h, in, plants, touch), 0.1 / kFps, 1e-9);
  for (int s = 0; s < 2; ++s) {
    touch.heel[s].assign(kFrames, 0);
    touch.ball[s].assign(kFrames, 0);
  }
  EXPECT_EQ(max_plant_skate(h, in, plants, touch), 0.0);
  // One frame touching at a time has no move to count either.
  for (int f = 0; f < kFrames; f += 2) touch.ball[1][f] = 1;
  EXPECT_EQ(max_plant_skate(h, in, plants, touch), 0.0);
  touch.ball[1].resize(kFrames - 1);
  EXPECT_EQ(error_of([&] { max_plant_skate(h, in, plants, touch); }),
            "max_plant_skate: right ball contacts of 44 frames for a motion of 45");
}

TEST(PinPlants, WithoutPlantsOrWithOneFrameTheFramesStay) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = drifting_step();
  const PinnedPlants none = pin_plants(h, in, {});
  EXPECT_EQ(none.nails, 0);
  EXPECT_EQ(none.frames.rotations, in.rotations);
  EXPECT_EQ(none.frames.root, in.root);
  SampledFrames one = in;
  one.frame_count = 1;
  one.root.resize(1);
  one.rotations.resize(h.bodypart_count());
  EXPECT_EQ(pin_plants(h, one, {{0, 0, 0, 0.0, 0.0, 0.0}}).frames.root, one.root);
}

TEST(PinPlants, RefusesPlantsOutsideTheFrames) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = drifting_step();
  EXPECT_EQ(error_of([&] {
              pin_plants(h, in, {{0, 40, 45, 0.0, 0.0, 0.0}});
            }),
            "pin plants: plant of foot 0 over frames 40..45 does not lie within the 45 frames");
  EXPECT_EQ(error_of([&] {
              pin_plants(h, in, {{2, 0, 4, 0.0, 0.0, 0.0}});
            }),
            "pin plants: plant of foot 2 over frames 0..4 does not lie within the 45 frames");
  EXPECT_EQ(error_of([&] {
              max_plant_skate(h, in, {{0, -1, 4, 0.0, 0.0, 0.0}});
            }),
            "max_plant_skate: plant of frames -1..4 lies outside the 45 frames");
  EXPECT_EQ(error_of([&] { smooth_heel_pitch(h, in, 2, {}, kNoGroups); }),
            "heel pitch: foot 2 is neither 0 (left) nor 1 (right)");
  EXPECT_EQ(error_of([&] { smooth_heel_pitch(h, in, 0, {{.first = 40, .last = 45}}, kNoGroups); }),
            "heel pitch: a nail of handle 0 over frames 40..45 is not a heel (0) or ball (1) nail "
            "within the 45 frames");
}

TEST(StyleExport, WrittenStyleLoadsBackWithTheFramesAndFootsteps) {
  const CharacterModel& h = humanoid();
  const SampledFrames in = drifting_step();
  const std::vector<FootPlant> plants = detect_footsteps(h, in);
  const Style s = imported_style(h, in, plants, style_name_from("02_04"));
  EXPECT_EQ(s.name, "bvh_02_04");
  const std::string text = write_style(s, h);
  EXPECT_NE(text.find("  key-times start 0 end 1.4666666666666666\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  footstep R_Foot lift-off none heel-strike 0 toe-strike 0\n"),
            std::string::npos);
  const Style back = parse_style(text, "written.style", h);
  EXPECT_EQ(back, s);
  ASSERT_EQ(back.base_motions.size(), 1u);
  const BaseMotion& b = back.base_motions[0];
  EXPECT_EQ(b.sampled.frames.size(), size_t(kFrames));
  // Left foot: lifts at frame 18 or so (its toes stay down while the heel rises), strikes again
  // toes first at 26 or so, the heel two frames later.
  ASSERT_EQ(b.footsteps.size(), 2u);
  EXPECT_EQ(b.footsteps[0].foot, kLFoot);
  EXPECT_EQ(b.footsteps[0].lift_off, plants[0].last_frame / kFps);
  EXPECT_EQ(b.footsteps[0].heel_strike, plants[2].heel_strike);
  EXPECT_LT(plants[2].toe_strike, plants[2].heel_strike);
  EXPECT_GT(*b.footsteps[0].heel_strike - *b.footsteps[0].lift_off, 0.3);
  // The loaded base motion poses the body where the frames do.
  const ClipPtr clip = base_motion_clip(b, h);
  double worst = 0.0, worst_root = 0.0;
  Pose a, c;
  for (int f = 0; f < kFrames; ++f) {
    sampled_pose(in, f, h.bodypart_count(), a);
    clip->pose(f / kFps, c);
    for (int j = 0; j < h.bodypart_count(); ++j)
      worst = std::max(worst, angle_between(a.rotations[j], c.rotations[j]));
    worst_root = std::max(worst_root, double(glm::length(a.root - c.root)));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_root, 1e-12);
}

TEST(StyleExport, NamesFromFileStems) {
  EXPECT_EQ(style_name_from("walk-01"), "walk-01");
  EXPECT_EQ(style_name_from("13_26"), "bvh_13_26");
  EXPECT_EQ(style_name_from("my take.v2"), "my_take_v2");
  EXPECT_EQ(style_name_from(""), "bvh_");
  EXPECT_EQ(style_name_from(std::string(100, 'a')).size(), 64u);
  const CharacterModel& h = humanoid();
  EXPECT_EQ(error_of([&] { imported_style(h, drifting_step(), {}, "1st"); }),
            "imported style: expected a style name, found '1st'");
}

}  // namespace
}  // namespace shaker

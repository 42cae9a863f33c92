// The clean's pop repair (io/pop_repair.h) on motions built in code: an "uncleaned" motion and a
// "cleaned" one whose change from it steps in a single frame, as a nail switching does.
#include "io/pop_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "core/error.h"
#include "fixtures/rest_frames.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/import_quality.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

constexpr int kFrames = 60;
constexpr double kFps = 30.0;
constexpr int kStep = 40;  // the frame the clean's change steps at

double ratio(const SampledFrames& f, const std::string& handle) {
  const CharacterModel& h = humanoid();
  for (const quality::HandlePop& p : quality::handle_pop_ratios(quality_frames(h, f)))
    if (p.handle == handle) return p.pop_ratio;
  return -1.0;
}

// Walking on the spot's worth of travel: the root 10 mm a frame along x (0.3 m/s, too fast for
// the feet to count as contacts), with one 20 mm jerk forward at frame 10 so that every handle's
// uncleaned pop ratio is near 3.
SampledFrames gliding() {
  SampledFrames f = fixtures::rest_frames(humanoid(), kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) f.root[i].x += 0.01 * i + (i >= 10 ? 0.02 : 0.0);
  return f;
}

// The right elbow bent 20 degrees from kStep on: the right hand steps ~10 cm in one frame.
SampledFrames elbow_step(const SampledFrames& in) {
  const CharacterModel& h = humanoid();
  SampledFrames f = in;
  const int forearm = h.bodypart_index("R_Forearm"), n = h.bodypart_count();
  for (int i = kStep; i < kFrames; ++i)
    f.rotations[size_t(i) * n + forearm] = Vec3(-20.0 * kDegToRad, 0.0, 0.0);
  return f;
}

TEST(PopRepair, EasesAStepTheCleanMade) {
  const SampledFrames uncleaned = gliding(), cleaned = elbow_step(uncleaned);
  const double unc = ratio(uncleaned, "R_Hand.fingertip"),
               before = ratio(cleaned, "R_Hand.fingertip");
  const PopRepair r = repair_pops(humanoid(), cleaned, uncleaned);
  const double after = ratio(r.frames, "R_Hand.fingertip");
  std::cout << "[ figures  ] R_Hand.fingertip pop " << unc << " uncleaned, " << before << " -> "
            << after << " repaired; " << r.windows_kept << " of " << r.windows_tried
            << " windows kept, " << r.handles_repaired << " of " << r.handles_popping
            << " handles repaired, largest rise " << r.worst_rise_before << " -> "
            << r.worst_rise_after << "\n";
  EXPECT_NEAR(unc, 3.0, 0.05);
  EXPECT_GT(before, 8.0);  // ~0.1 m against the 10 mm steps around it
  EXPECT_LE(after, unc);
  EXPECT_EQ(r.handles_popping, 2);  // the right palm and fingertip
  EXPECT_EQ(r.handles_repaired, 2);
  EXPECT_GE(r.windows_kept, 1);
  EXPECT_LE(r.worst_rise_after, 0.0);
  // The elbow's bend still there after the window: the change eased in, not undone.
  const int n = humanoid().bodypart_count(), forearm = humanoid().bodypart_index("R_Forearm");
  EXPECT_NEAR(r.frames.rotations[size_t(kFrames - 1) * n + forearm].x, -20.0 * kDegToRad, 1e-12);
  EXPECT_EQ(r.frames.root, cleaned.root);  // the root's change was already smooth (none)
  for (int i = 0; i < kStep - 12; ++i)
    EXPECT_EQ(r.frames.rotations[size_t(i) * n + forearm], Vec3(0.0)) << i;
}

TEST(PopRepair, LeavesAMotionWithoutNewPopsAsItIs) {
  const SampledFrames uncleaned = gliding();
  const PopRepair r = repair_pops(humanoid(), uncleaned, uncleaned);
  EXPECT_EQ(r.windows_tried, 0);
  EXPECT_EQ(r.frames.root, uncleaned.root);
  EXPECT_EQ(r.frames.rotations, uncleaned.rotations);
}

// Gliding, the uncleaned body dips 30 mm into the floor over frames 39..43, which the clean lifts
// out exactly (a smooth change), and the clean's root steps 60 mm forward at kStep inside the dip:
// every window eased around the step bends the lift with it and puts the body back into the
// floor (and easing one limb alone leaves the root's step).
TEST(PopRepair, RefusesAWindowThatSinksIntoTheFloor) {
  const CharacterModel& h = humanoid();
  SampledFrames uncleaned = gliding();
  for (int i = 39; i <= 43; ++i) {
    const double s = std::sin(kPi * (i - 39) / 4.0);
    uncleaned.root[i].y -= 0.03 * s * s;
  }
  SampledFrames cleaned = uncleaned;
  cleaned.root = gliding().root;
  for (int i = kStep; i < kFrames; ++i) cleaned.root[i].x += 0.06;
  PopRepairOptions eased;  // the eased windows alone (smoothed, the arm alone moves)
  eased.resolve = false;
  eased.smooth = false;
  const PopRepair refused = repair_pops(h, cleaned, uncleaned, eased);
  PopRepairOptions deep = eased;
  deep.sink = 0.05;
  const PopRepair sunk = repair_pops(h, cleaned, uncleaned, deep);
  std::cout << "[ figures  ] R_Hand.fingertip pop " << ratio(uncleaned, "R_Hand.fingertip")
            << " uncleaned, " << ratio(cleaned, "R_Hand.fingertip") << " cleaned; kept "
            << refused.windows_kept << " of " << refused.windows_tried
            << " windows; with 50 mm allowed " << sunk.windows_kept << ", fingertip "
            << ratio(sunk.frames, "R_Hand.fingertip") << "\n";
  EXPECT_GT(refused.windows_tried, 0);
  EXPECT_EQ(refused.windows_kept, 0);
  EXPECT_EQ(refused.frames.root, cleaned.root);
  EXPECT_EQ(refused.frames.rotations, cleaned.rotations);
  EXPECT_GE(sunk.windows_kept, 1);  // the pop itself would have been eased
}

// Standing, the uncleaned feet slide along x 1 mm a frame over frames 20..45 with a 3 mm jerk at
// frame 30 (contacts that skate; every handle's pop ratio near 3); the clean holds them still
// until kStep, then puts them where the capture's end (28 mm in one frame). The eased window
// slides the feet on their own contacts again as they set off and arrive.
TEST(PopRepair, RefusesAWindowThatSkatesPastTheBudget) {
  const CharacterModel& h = humanoid();
  SampledFrames uncleaned = fixtures::rest_frames(h, kFrames, kFps);
  for (int i = 0; i < kFrames; ++i)
    uncleaned.root[i].x += 0.001 * std::clamp(i - 20, 0, 25) + (i >= 30 ? 0.003 : 0.0);
  SampledFrames cleaned = uncleaned;
  for (int i = 0; i < kFrames; ++i)
    cleaned.root[i].x = h.rest_pose().root.x + (i >= kStep ? 0.028 : 0.0);
  PopRepairOptions eased;  // the eased windows alone: re-solved, the pins hold
  eased.resolve = false;
  eased.smooth = false;
  PopRepairOptions loose = eased;  // any one step: the mean's budget alone
  loose.skate_step = 0.05;
  const PopRepair kept = repair_pops(h, cleaned, uncleaned, loose);
  PopRepairOptions strict = loose;
  strict.skate = 1e-6;
  const PopRepair stepping = repair_pops(h, cleaned, uncleaned, eased);  // kRepairSkateStep
  const PopRepair refused = repair_pops(h, cleaned, uncleaned, strict);
  std::cout << "[ figures  ] L_Foot.heel pop " << ratio(uncleaned, "L_Foot.heel") << " uncleaned, "
            << ratio(cleaned, "L_Foot.heel") << " cleaned, " << ratio(kept.frames, "L_Foot.heel")
            << " repaired (" << kept.windows_kept << " of " << kept.windows_tried
            << " windows), skate " << 1000.0 * kept.skate_before << " -> "
            << 1000.0 * kept.skate_after << " mm; at a 0.001 mm budget " << refused.windows_kept
            << " of " << refused.windows_tried << "\n";
  EXPECT_GE(kept.windows_kept, 1);
  EXPECT_GT(kept.skate_after, kept.skate_before);
  EXPECT_LE(kept.skate_after, kRepairSkate);
  EXPECT_GT(refused.windows_tried, 0);
  EXPECT_EQ(refused.windows_kept, 0);
  EXPECT_EQ(refused.frames.root, cleaned.root);
  EXPECT_EQ(stepping.windows_kept, 0);  // each of its windows slides a foot 0.05 mm or more
  EXPECT_EQ(stepping.frames.root, cleaned.root);
}

const char* const kFootHandles[] = {"L_Foot.heel", "L_Foot.ball", "R_Foot.heel", "R_Foot.ball"};

// The farthest any heel or ball of `f` is from where `g` has it on the same frame, metres.
double feet_apart(const SampledFrames& f, const SampledFrames& g) {
  const CharacterModel& h = humanoid();
  double worst = 0.0;
  Pose a, b;
  for (int i = 0; i < f.frame_count; ++i) {
    sampled_pose(f, i, h.bodypart_count(), a);
    sampled_pose(g, i, h.bodypart_count(), b);
    for (const char* name : kFootHandles) {
      const Handle& hd = h.handle(name);
      worst = std::max(worst, glm::length(handle_position(h, a, hd) - handle_position(h, b, hd)));
    }
  }
  return worst;
}

// `rough` with each heel and ball nailed where `at` has it on every frame, each leg moving alone
// (as io/pin_plants.h nails them).
SampledFrames pinned(const SampledFrames& rough, const SampledFrames& at) {
  const CharacterModel& h = humanoid();
  std::vector<ik::TimedConstraint> nails;
  Pose pose;
  sampled_pose(at, 0, h.bodypart_count(), pose);
  for (const char* name : kFootHandles) {
    const ik::ActorPoint p = ik::actor_point(h, name);
    const GroupSet leg = group_bit(h.bodypart(p.bodypart).group);
    nails.push_back(
        {std::make_shared<ik::NailConstraint>(p, world_point(h, pose, p.bodypart, p.local)),
         {0.0, (kFrames - 1) / kFps},
         leg});
  }
  ik::ConstraintEngineOptions o;
  o.fps = kFps;
  return ik::run_constraint_engine(std::make_shared<SampledPrimitive>(h, rough), nails, {}, o)
      .final_cut->frames();
}

// Standing still, the clean drops the body 30 mm at kStep with both feet pinned through the
// constraint engine (the knees bending under it): every hand steps 30 mm in one frame.
// Easing the drop eases the knees' bend with it, which sinks the pinned feet into the floor
// (refused); the eased window re-solved with the feet held (io/pop_resolve.h) is kept.
TEST(PopRepair, ReSolvesAWindowWithThePinsHeld) {
  const CharacterModel& h = humanoid();
  const SampledFrames uncleaned = fixtures::rest_frames(h, kFrames, kFps);
  SampledFrames dropped = uncleaned;
  for (int i = kStep; i < kFrames; ++i) dropped.root[i].y -= 0.03;
  const SampledFrames cleaned = pinned(dropped, uncleaned);
  PopRepairOptions eased;
  eased.resolve = false;
  eased.smooth = false;
  const PopRepair refused = repair_pops(h, cleaned, uncleaned, eased);
  const PopRepair r = repair_pops(h, cleaned, uncleaned);
  const double before = ratio(cleaned, "R_Hand.fingertip"),
               after = ratio(r.frames, "R_Hand.fingertip");
  const double alone = ratio(refused.frames, "R_Hand.fingertip");
  std::cout << "[ figures  ] R_Hand.fingertip pop " << ratio(uncleaned, "R_Hand.fingertip")
            << " uncleaned, " << before << " cleaned, " << alone << " eased alone ("
            << refused.windows_kept << " of " << refused.windows_tried << " windows kept), "
            << after << " with the re-solve (" << r.resolved_kept << " of " << r.resolved_tried
            << " re-solved kept, " << r.windows_kept << " of " << r.windows_tried
            << " eased); feet moved " << 1000.0 * feet_apart(cleaned, uncleaned)
            << " mm by the clean, " << 1000.0 * feet_apart(r.frames, cleaned)
            << " by the re-solve; largest rise " << r.worst_rise_before << " -> "
            << r.worst_rise_after << "\n";
  EXPECT_NEAR(before, 30.0, 0.5);  // 30 mm against steps of none (the 1 mm floor)
  EXPECT_NEAR(alone, 30.0, 0.5);   // every eased window around the drop sinks the feet
  EXPECT_GE(r.resolved_kept, 1);
  EXPECT_NEAR(after, 1.19, 0.05);  // the drop eased over its window's steps
  EXPECT_LT(feet_apart(cleaned, uncleaned), 0.05e-3);
  EXPECT_LT(feet_apart(r.frames, cleaned), 0.05e-3);  // the pins held
  const int n = h.bodypart_count(), shin = h.bodypart_index("L_Shin");
  EXPECT_EQ(r.frames.root.back(), cleaned.root.back());  // the drop eased in, not undone
  EXPECT_EQ(r.frames.rotations[size_t(kFrames - 1) * n + shin],
            cleaned.rotations[size_t(kFrames - 1) * n + shin]);
}

// The same drop with no eased window re-solved: the body stays dropped where the clean put it
// and only the popping handle's path is smoothed over the window, its arm following it with the
// feet held (io/pop_resolve.h `path`); with the smoothed kind off too, nothing repairs it. The
// uncleaned body shifts 1 mm at frame 10 (every handle's ratio 1): standing dead still, the feet's
// ratio would be 0 and the micrometres the held feet move by rise past it.
TEST(PopRepair, SmoothsThePoppingHandlesPathWithThePinsHeld) {
  const CharacterModel& h = humanoid();
  SampledFrames uncleaned = fixtures::rest_frames(h, kFrames, kFps);
  for (int i = 10; i < kFrames; ++i) uncleaned.root[i].x += 0.001;
  SampledFrames dropped = uncleaned;
  for (int i = kStep; i < kFrames; ++i) dropped.root[i].y -= 0.03;
  const SampledFrames cleaned = pinned(dropped, uncleaned);
  PopRepairOptions smoothed;
  smoothed.resolve = false;
  PopRepairOptions none = smoothed;
  none.smooth = false;
  const PopRepair r = repair_pops(h, cleaned, uncleaned, smoothed);
  const PopRepair refused = repair_pops(h, cleaned, uncleaned, none);
  const double before = ratio(cleaned, "R_Hand.fingertip"),
               after = ratio(r.frames, "R_Hand.fingertip"),
               alone = ratio(refused.frames, "R_Hand.fingertip");
  std::cout << "[ figures  ] R_Hand.fingertip pop " << ratio(uncleaned, "R_Hand.fingertip")
            << " uncleaned, " << before << " cleaned, " << after << " smoothed (" << r.smoothed_kept
            << " of " << r.smoothed_tried << " smoothed kept, " << r.windows_kept << " of "
            << r.windows_tried << " eased), " << alone << " without (" << refused.windows_kept
            << " of " << refused.windows_tried << "); feet moved "
            << 1000.0 * feet_apart(r.frames, cleaned) << " mm by the smoothing; largest rise "
            << r.worst_rise_before << " -> " << r.worst_rise_after << "\n";
  EXPECT_NEAR(ratio(uncleaned, "R_Hand.fingertip"), 1.0, 1e-6);
  EXPECT_NEAR(before, 30.0, 0.5);
  EXPECT_NEAR(alone, 30.0, 0.5);  // every eased window sinks the feet, and none is re-solved
  EXPECT_EQ(refused.smoothed_tried, 0);
  EXPECT_EQ(r.resolved_tried, 0);
  EXPECT_GE(r.smoothed_kept, 1);
  EXPECT_NEAR(after, 1.25, 0.05);                     // the drop spread over the window's steps
  EXPECT_LT(feet_apart(r.frames, cleaned), 0.05e-3);  // the pins held
  EXPECT_EQ(r.frames.root, cleaned.root);  // the drop kept: only the arm follows its path
}

TEST(PopRepair, MismatchedMotionsAreAClearError) {
  const SampledFrames uncleaned = gliding();
  SampledFrames shorter = fixtures::rest_frames(humanoid(), kFrames - 1, kFps);
  try {
    repair_pops(humanoid(), shorter, uncleaned);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "pop repair: the cleaned motion has 59 frames at 30.000000 fps, the uncleaned "
                 "one 60 at 30.000000");
  }
  SampledFrames broken = uncleaned;
  broken.rotations.pop_back();
  EXPECT_THROW(repair_pops(humanoid(), uncleaned, broken), Error);
}

}  // namespace
}  // namespace shaker

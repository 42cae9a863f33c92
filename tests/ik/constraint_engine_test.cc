// The constraint engine of thesis 7.3.2: the reach of 7.3.1 without a single-frame leap, the
// multi-threaded final-cut bit-identical to the single-threaded one, and every invalid input.
#include "ik/constraint_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "core/error.h"
#include "fixtures/example_motions.h"
#include "ik/position_constraints.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::ik {
namespace {

const CharacterModel& H() { return humanoid(); }

Vec3 handle_at(const Clip& clip, const ActorPoint& p, double t) {
  Pose pose = H().rest_pose();
  clip.pose(t, pose);
  Transform w[kMaxBodyparts];
  world_transforms(H(), pose, std::span<Transform>(w, H().bodypart_count()));
  return w[p.bodypart].apply(p.local);
}

double largest_step(const std::vector<Vec3>& path) {
  double s = 0.0;
  for (size_t i = 1; i < path.size(); ++i) s = std::max(s, glm::length(path[i] - path[i - 1]));
  return s;
}

// Thesis 7.3.1: the reach's target moves 0.15 m further away at the goal frame.
TEST(ConstraintEngine, ReachExampleHasNoLeapAndMeetsTheTarget) {
  const ClipPtr rough = example_reach(H());
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const double fps = 30.0;
  const Vec3 p0 = handle_at(*rough, palm, kReachGoal);
  const Vec3 shoulder = handle_at(*rough, ActorPoint{0, kRBicep, Vec3(0.0)}, kReachGoal);
  Vec3 away = p0 - shoulder;
  away.y = 0.0;
  const Vec3 target = p0 + 0.15 * glm::normalize(away);

  const GroupSet arm = chain_groups(H(), kRHand);
  const TimedConstraint nail{
      std::make_shared<NailConstraint>(palm, target), {kReachGoal, kReachGoal}, arm};
  const BracketKey brackets[] = {{kReachStart, arm}, {kReachSettle, arm}};
  ConstraintEngineOptions opt;
  opt.fps = fps;
  const ConstraintEngineResult r = run_constraint_engine(rough, std::span(&nail, 1), brackets, opt);
  ASSERT_TRUE(r.final_cut);
  EXPECT_EQ(r.warp_keys, 3);
  EXPECT_EQ(r.constrained_frames, 1);
  EXPECT_TRUE(r.unsolved_frames.empty());

  const int frames = r.final_cut->frames().frame_count;
  ASSERT_EQ(frames, int(kReachEnd * fps) + 1);
  std::vector<Vec3> before, after;
  for (int f = 0; f < frames; ++f) {
    before.push_back(handle_at(*rough, palm, f / fps));
    after.push_back(handle_at(*r.final_cut, palm, f / fps));
  }
  const int goal = int(std::lround(kReachGoal * fps));
  const double miss_mm = 1000.0 * glm::length(after[goal] - target);
  const double step0 = largest_step(before), step1 = largest_step(after);
  std::printf("reach: target miss %.4f mm, largest hand step %.2f mm (original %.2f mm, x%.3f)\n",
              miss_mm, 1000.0 * step1, 1000.0 * step0, step1 / step0);
  EXPECT_LT(miss_mm, 1.0);
  EXPECT_LE(step1, 1.25 * step0);
  // Per-frame IK alone would leap: the hand would be where the original put it one frame
  // before the goal and at the target at the goal.
  EXPECT_GT(glm::length(target - before[goal - 1]), 1.25 * step0);

  // Unchanged outside the bracketed interval.
  const int first = int(std::lround(kReachStart * fps)),
            last = int(std::lround(kReachSettle * fps));
  Pose a = H().rest_pose(), b = a;
  double outside = 0.0, inside = 0.0;
  for (int f = 0; f < frames; ++f) {
    rough->pose(f / fps, a);
    r.final_cut->pose(f / fps, b);
    double d = glm::length(a.root - b.root);
    for (int i = 0; i < H().bodypart_count(); ++i)
      d = std::max(d, angle_between(a.rotations[i], b.rotations[i]));
    double& worst = f <= first || f >= last ? outside : inside;
    worst = std::max(worst, d);
    EXPECT_TRUE(pose_within_limits(H(), b, 1e-6)) << "frame " << f;
  }
  EXPECT_LT(outside, 1e-6);
  EXPECT_GT(inside, 0.05);
}

TEST(ConstraintEngine, MultiThreadedFinalCutIsBitIdentical) {
  const ExampleScene s = example_planted_scene(H(), 4.0);
  ConstraintEngineOptions one, many;
  many.threads = 4;
  const ConstraintEngineResult a = run_constraint_engine(s.rough_cut, s.constraints, {}, one);
  const ConstraintEngineResult b = run_constraint_engine(s.rough_cut, s.constraints, {}, many);
  const SampledFrames& fa = a.final_cut->frames();
  const SampledFrames& fb = b.final_cut->frames();
  ASSERT_EQ(fa.frame_count, 120);
  ASSERT_EQ(fa.frame_count, fb.frame_count);
  EXPECT_EQ(a.constrained_frames, 120);
  EXPECT_EQ(a.unsolved_frames, b.unsolved_frames);
  EXPECT_TRUE(a.unsolved_frames.empty());
  EXPECT_LT(a.max_residual, 1e-4);
  int differing = 0;
  for (size_t i = 0; i < fa.root.size(); ++i)
    differing += std::memcmp(&fa.root[i], &fb.root[i], sizeof(Vec3)) != 0;
  for (size_t i = 0; i < fa.rotations.size(); ++i)
    differing += std::memcmp(&fa.rotations[i], &fb.rotations[i], sizeof(Vec3)) != 0;
  EXPECT_EQ(differing, 0);
  // The feet stay planted and every pose within the limits.
  Pose rest = H().rest_pose(), p = rest;
  Transform w0[kMaxBodyparts], w1[kMaxBodyparts];
  world_transforms(H(), rest, std::span<Transform>(w0, H().bodypart_count()));
  for (int f = 0; f < fa.frame_count; ++f) {
    a.final_cut->pose(a.final_cut->frame_time(f), p);
    world_transforms(H(), p, std::span<Transform>(w1, H().bodypart_count()));
    for (int foot : {int(kLFoot), int(kRFoot)}) {
      const Vec3 ball = H().bodypart(foot + 1).offset;
      EXPECT_LT(glm::length(w1[foot].apply(ball) - w0[foot].apply(ball)), 1e-3) << "frame " << f;
    }
    EXPECT_TRUE(pose_within_limits(H(), p, 1e-6)) << "frame " << f;
  }
}

TEST(ConstraintEngine, RejectsBadInput) {
  const ClipPtr rough = example_reach(H());
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const GroupSet arm = chain_groups(H(), kRHand);
  const auto nail = std::make_shared<NailConstraint>(palm, Vec3(0, 1, 0.5));
  auto run = [&](TimedConstraint c, BracketKey k, ConstraintEngineOptions o = {}) {
    run_constraint_engine(rough, std::span(&c, 1), std::span(&k, 1), o);
  };
  const BracketKey ok_key{1.0, arm};
  EXPECT_THROW(run_constraint_engine(nullptr, {}, {}), Error);
  EXPECT_THROW(run({nullptr, {1, 1}, arm}, ok_key), Error);
  EXPECT_THROW(run({nail, {2, 1}, arm}, ok_key), Error);
  EXPECT_THROW(run({nail, {NAN, 1}, arm}, ok_key), Error);
  EXPECT_THROW(run({nail, {5, 6}, arm}, ok_key), Error);  // after the rough-cut's end
  EXPECT_THROW(run({nail, {1, 1}, kNoGroups}, ok_key), Error);
  EXPECT_THROW(run({nail, {1, 1}, GroupSet(1) << 20}, ok_key), Error);
  EXPECT_THROW(run({std::make_shared<NailConstraint>(ActorPoint{1, kRHand, Vec3(0.0)}, Vec3(0.0)),
                    {1, 1},
                    arm},
                   ok_key),
               Error);  // another actor
  EXPECT_THROW(run({nail, {1, 1}, arm}, {9.0, arm}), Error);
  EXPECT_THROW(run({nail, {1, 1}, arm}, {1.0, GroupSet(1) << 20}), Error);
  ConstraintEngineOptions bad;
  bad.fps = 0.0;
  EXPECT_THROW(run({nail, {1, 1}, arm}, ok_key, bad), Error);
  bad.fps = 30.0;
  bad.threads = -1;
  EXPECT_THROW(run({nail, {1, 1}, arm}, ok_key, bad), Error);
  EXPECT_THROW(chain_groups(H(), 99), Error);
}

TEST(ConstraintEngine, ChainGroupsRunToTheRoot) {
  EXPECT_EQ(chain_groups(H(), kRHand),
            group_bit(kGroupRightArm) | group_bit(kGroupTorso) | group_bit(kGroupWaist));
  EXPECT_EQ(chain_groups(H(), kLToes), group_bit(kGroupLeftLeg) | group_bit(kGroupWaist));
  EXPECT_EQ(chain_groups(H(), kWaist), group_bit(kGroupWaist));
}

}  // namespace
}  // namespace shaker::ik

namespace shaker::ik {
namespace {

// ease_from_start: the warp leaves the first frame with no displacement velocity, so a motion
// continued from a frozen one (a re-synthesis) does not jerk at its first frame.
TEST(ConstraintEngine, EaseFromStartLeavesTheFirstFrameWithoutDisplacementVelocity) {
  const ClipPtr rough = example_reach(H());
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const Vec3 target = handle_at(*rough, palm, kReachGoal) + Vec3(0.0, 0.1, 0.0);
  const GroupSet arm = chain_groups(H(), kRHand);
  const TimedConstraint nail{
      std::make_shared<NailConstraint>(palm, target), {kReachGoal, kReachGoal}, arm};
  const double start = rough->interval().start;
  const BracketKey brackets[] = {{start, H().all_groups()}};
  // The palm's displacement from the rough-cut one frame in, and the miss at the goal.
  auto run = [&](bool ease, double& miss_mm) {
    ConstraintEngineOptions opt;
    opt.ease_from_start = ease;
    const ConstraintEngineResult r =
        run_constraint_engine(rough, std::span(&nail, 1), brackets, opt);
    miss_mm = 1000.0 * glm::length(handle_at(*r.final_cut, palm, kReachGoal) - target);
    EXPECT_EQ(handle_at(*r.final_cut, palm, start), handle_at(*rough, palm, start));
    const double t1 = start + 1.0 / opt.fps;
    return glm::length(handle_at(*r.final_cut, palm, t1) - handle_at(*rough, palm, t1));
  };
  double miss_plain = 0.0, miss_eased = 0.0;
  const double plain = run(false, miss_plain), eased = run(true, miss_eased);
  EXPECT_GT(plain, 1e-4);  // 0.1 mm: the smooth warp starts moving at once
  EXPECT_LT(eased, 0.25 * plain);
  EXPECT_LT(miss_plain, 1.0);
  EXPECT_LT(miss_eased, 1.0);
}

}  // namespace
}  // namespace shaker::ik

// The solver (thesis 4.3.6.1–4.3.6.5): convergence, joint limits, out-of-reach goals,
// priorities, and one state vector over two actors.
#include "ik/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "core/error.h"
#include "ik/orientation_constraints.h"
#include "ik/pose_distance.h"
#include "ik/position_constraints.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "test_util.h"

namespace shaker::ik {
namespace {

const CharacterModel& H() { return humanoid(); }

Pose pose_of(const std::vector<double>& dofs) {
  Pose p;
  dofs_to_pose(H(), dofs, p);
  return p;
}

Vec3 point(const Pose& p, const ActorPoint& b) {
  Transform w[kMaxBodyparts];
  world_transforms(H(), p, std::span<Transform>(w, H().bodypart_count()));
  return w[b.bodypart].apply(b.local);
}

bool finite_pose(const Pose& p) {
  bool ok = is_finite(p.root);
  for (int i = 0; i < H().bodypart_count(); ++i) ok = ok && is_finite(p.rotations[i]);
  return ok;
}

// Both feet held where they stand in `p` (priority 0), for actor `actor`.
std::vector<ConstraintPtr> planted_feet(const Pose& p, int actor = 0) {
  std::vector<ConstraintPtr> cs;
  Transform w[kMaxBodyparts];
  world_transforms(H(), p, std::span<Transform>(w, H().bodypart_count()));
  for (const char* foot : {"L_Foot.ball", "R_Foot.ball"}) {
    const ActorPoint b = actor_point(H(), foot, actor);
    cs.push_back(std::make_shared<NailConstraint>(b, w[b.bodypart].apply(b.local), 0));
    cs.push_back(std::make_shared<OrientationConstraint>(BodyFrame{actor, b.bodypart},
                                                         w[b.bodypart].rotation, 0));
  }
  return cs;
}

// Targets taken from other random poses are reachable; from random starts the solver meets
// them, with both mass matrices.
TEST(Solver, ConvergesOnReachableTargetsFromRandomStarts) {
  std::mt19937 rng(11);
  const ActorPoint palm = actor_point(H(), "R_Hand.palm"), lpalm = actor_point(H(), "L_Hand.palm");
  for (MassMatrixKind kind : {MassMatrixKind::kDiagonal, MassMatrixKind::kFull}) {
    SolverOptions o;
    o.mass_matrix = kind;
    Solver solver(o);
    int solved = 0;
    const int trials = 20;
    for (int trial = 0; trial < trials; ++trial) {
      const Pose start = pose_of(testing::random_dofs(H(), rng, 0.6));
      Pose goal = pose_of(testing::random_dofs(H(), rng, 0.6));
      goal.root = start.root;
      goal.rotations[kWaist] = start.rotations[kWaist];
      std::vector<ConstraintPtr> cs = planted_feet(start);
      cs.push_back(std::make_shared<NailConstraint>(palm, point(goal, palm), 1));
      cs.push_back(std::make_shared<NailConstraint>(lpalm, point(goal, lpalm), 1));
      IkActor a;
      a.model = &H();
      a.pose = start;
      const IkResult r = solver.solve(std::span(&a, 1), cs);
      ASSERT_TRUE(finite_pose(a.pose));
      EXPECT_TRUE(pose_within_limits(H(), a.pose));
      if (r.solved) {
        ++solved;
        EXPECT_LT(glm::length(point(a.pose, palm) - point(goal, palm)), 1e-4);
      }
      // The feet never give way, solved or not.
      EXPECT_LT(r.residuals[0], 1e-4);
      EXPECT_LT(r.residuals[2], 1e-4);
    }
    EXPECT_GE(solved, trials - 1) << (kind == MassMatrixKind::kFull ? "full" : "diagonal");
  }
}

// Random sweeps of targets near and beyond the arm's reach, from starts with the shoulder's
// ball joint on the edge of its swing cone (and twist at a bound): no returned pose leaves the
// limits.
TEST(Solver, NeverViolatesLimits) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Solver solver;
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const ActorPoint eyes = actor_point(H(), "Head.eyes");
  int on_a_limit = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> d = testing::random_dofs(H(), rng, 1.0);
    for (int part : {int(kRBicep), int(kLBicep), int(kLThigh)}) {
      const Joint& j = H().bodypart(part).joint;
      double* b = d.data() + H().first_dof(part);
      const double th = 3.14159265 * u(rng);
      const double sx = std::cos(th) >= 0 ? j.limits[1].max : -j.limits[1].min;
      const double sz = std::sin(th) >= 0 ? j.limits[2].max : -j.limits[2].min;
      b[0] = trial % 2 ? j.limits[0].max : j.limits[0].min;
      b[1] = sx * std::cos(th);
      b[2] = sz * std::sin(th);
      ASSERT_TRUE(joint_within_limits(j, std::span<const double>(b, 3), 1e-9));
    }
    const Pose start = pose_of(d);
    const Vec3 shoulder = point(start, ActorPoint{0, kRBicep, Vec3(0.0)});
    const Vec3 target =
        shoulder + (0.4 + 0.6 * (u(rng) + 1.0)) * glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    std::vector<ConstraintPtr> cs = planted_feet(start);
    cs.push_back(std::make_shared<NailConstraint>(palm, target, 1));
    cs.push_back(std::make_shared<AimConstraint>(eyes, Vec3(0, 0, 1), target, 2));
    IkActor a;
    a.model = &H();
    a.pose = start;
    const IkResult r = solver.solve(std::span(&a, 1), cs);
    ASSERT_TRUE(finite_pose(a.pose));
    EXPECT_TRUE(pose_within_limits(H(), a.pose)) << "trial " << trial;
    on_a_limit += !r.active_limits.empty();
  }
  EXPECT_GT(on_a_limit, 5);  // the sweep does drive joints onto their limits
}

// A target 3 m away: a finite pose, reported unsolved, joint speeds bounded on the way, the
// feet held exactly, and the solver stops once it makes no progress.
TEST(Solver, OutOfReachTargetEndsUnsolvedWithBoundedSteps) {
  SolverOptions o;
  Solver solver(o);
  const Pose rest = H().rest_pose();
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  std::vector<ConstraintPtr> cs = planted_feet(rest);
  const Vec3 target(-0.5, 1.4, 3.0);
  cs.push_back(std::make_shared<NailConstraint>(palm, target, 1));
  IkActor a;
  a.model = &H();
  a.pose = rest;
  const IkResult r = solver.solve(std::span(&a, 1), cs);
  ASSERT_TRUE(finite_pose(a.pose));
  EXPECT_FALSE(r.solved);
  EXPECT_FALSE(r.satisfied[4]);
  for (int i = 0; i < 4; ++i) EXPECT_LT(r.residuals[i], 1e-5) << i;  // held exactly
  std::printf("out of reach: residuals %g %g %g %g %g iterations %d max_step %g\n", r.residuals[0],
              r.residuals[1], r.residuals[2], r.residuals[3], r.residuals[4], r.iterations,
              r.max_step);
  EXPECT_LE(r.max_step, o.max_rotation_step + 1e-12);
  EXPECT_LT(r.iterations, o.max_iterations);
  EXPECT_TRUE(pose_within_limits(H(), a.pose));
  EXPECT_FALSE(r.active_limits.empty());
  // As close as the body allows: the palm has come well towards the target.
  const double before = glm::length(point(rest, palm) - target);
  const double after = glm::length(point(a.pose, palm) - target);
  EXPECT_LT(after, before - 0.3);
  EXPECT_GT(r.residuals[4], 0.1);
}

// Thesis 4.3.6.1: one state vector over two actors; a point-to-point constraint between their
// hands solved with only actor 0 live, then with both.
TEST(Solver, TwoActorPointToPointWithOneOrBothSidesLive) {
  const Pose rest = H().rest_pose();
  Pose other = rest;
  other.root = Vec3(0.2, 1.0, 0.9);
  other.rotations[kWaist] = axis_angle(Vec3(0, 1, 0), 3.14159265);  // facing actor 0
  const ActorPoint mine = actor_point(H(), "R_Hand.palm", 0);
  const ActorPoint theirs = actor_point(H(), "R_Hand.palm", 1);
  for (bool both : {false, true}) {
    std::vector<ConstraintPtr> cs = planted_feet(rest, 0);
    for (const ConstraintPtr& c : planted_feet(other, 1)) cs.push_back(c);
    cs.push_back(std::make_shared<PointToPointConstraint>(mine, theirs, 1));
    std::vector<IkActor> actors(2);
    actors[0].model = actors[1].model = &H();
    actors[0].pose = rest;
    actors[1].pose = other;
    if (!both) actors[1].live.assign(H().dof_count(), 0);
    Solver solver;
    const IkResult r = solver.solve(actors, cs);
    EXPECT_TRUE(r.solved) << (both ? "both" : "one");
    const Vec3 a = point(actors[0].pose, mine);
    Transform w[kMaxBodyparts];
    world_transforms(H(), actors[1].pose, std::span<Transform>(w, H().bodypart_count()));
    const Vec3 b = w[kRHand].apply(theirs.local);
    EXPECT_LT(glm::length(a - b), 1e-4);
    // How far each actor's hand moved from where it started.
    Transform w0[kMaxBodyparts];
    world_transforms(H(), other, std::span<Transform>(w0, H().bodypart_count()));
    const double moved1 = glm::length(b - w0[kRHand].apply(theirs.local));
    const double moved0 = glm::length(a - point(rest, mine));
    EXPECT_GT(moved0, 0.1);
    if (both) {
      EXPECT_GT(moved1, 0.1);  // they meet part-way
    } else {
      EXPECT_EQ(moved1, 0.0);
      for (int i = 0; i < H().bodypart_count(); ++i)
        EXPECT_EQ(angle_between(actors[1].pose.rotations[i], other.rotations[i]), 0.0);
    }
    EXPECT_TRUE(pose_within_limits(H(), actors[0].pose));
    EXPECT_TRUE(pose_within_limits(H(), actors[1].pose));
  }
}

// A satisfied start pose comes back unchanged (what the constraint engine relies on).
TEST(Solver, SatisfiedStartPoseIsReturnedUnchanged) {
  const Pose rest = H().rest_pose();
  Solver solver;
  IkActor a;
  a.model = &H();
  a.pose = rest;
  const IkResult r = solver.solve(std::span(&a, 1), planted_feet(rest));
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.iterations, 0);
  for (int i = 0; i < H().bodypart_count(); ++i)
    EXPECT_LT(angle_between(a.pose.rotations[i], rest.rotations[i]), 1e-12);
}

// One solver over problems of different row layouts (the workspace keeps each Jacobian row's
// written span and zeroes only that): every solve is bit-identical to a fresh solver's, with
// floor rows that are zero (a heel far above its half-plane) and ones that are not.
TEST(Solver, ReusedSolverMatchesAFreshOneBitForBit) {
  std::mt19937 rng(29);
  const Pose rest = H().rest_pose();
  const ActorPoint palm = actor_point(H(), "R_Hand.palm"), heel = actor_point(H(), "L_Foot.heel");
  Solver reused;
  int moved = 0;
  for (int trial = 0; trial < 6; ++trial) {
    Pose start = pose_of(testing::random_dofs(H(), rng, 0.4));
    start.root = rest.root;
    std::vector<ConstraintPtr> cs = planted_feet(start);
    if (trial % 2 == 0) cs.clear();
    cs.push_back(std::make_shared<NailConstraint>(palm, point(start, palm) + Vec3(0.0, 0.1, 0.1),
                                                  trial % 3 == 0 ? 0 : 1));
    // A plane 1 m below the heel (a zero row) on odd trials, 2 cm above it (active) on even ones.
    const double floor = point(start, heel).y + (trial % 2 ? -1.0 : 0.02);
    cs.push_back(std::make_shared<HalfPlaneConstraint>(heel, Vec3(0, 1, 0), floor, 1));
    IkActor a, b;
    a.model = b.model = &H();
    a.pose = b.pose = start;
    const IkResult ra = reused.solve(std::span(&a, 1), cs);
    Solver fresh;
    const IkResult rb = fresh.solve(std::span(&b, 1), cs);
    EXPECT_EQ(ra.iterations, rb.iterations) << "trial " << trial;
    EXPECT_GT(ra.iterations, 0) << "trial " << trial;
    EXPECT_EQ(std::memcmp(&a.pose, &b.pose, sizeof(Pose)), 0) << "trial " << trial;
    moved += angle_between(a.pose.rotations[kWaist], start.rotations[kWaist]) > 1e-6;
  }
  EXPECT_GT(moved, 0);
}

// Minimal deviation (thesis 4.4.1): with a reference pose the solution is pulled towards it in
// the constraint's null space; without one it stays near the start. Both meet the goal.
TEST(Solver, ReferencePosePullsTheSolutionTowardsIt) {
  std::mt19937 rng(13);
  const Pose rest = H().rest_pose();
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  for (int trial = 0; trial < 4; ++trial) {
    Pose start = pose_of(testing::random_dofs(H(), rng, 0.5));
    start.root = rest.root;
    start.rotations[kWaist] = rest.rotations[kWaist];
    const std::vector<ConstraintPtr> cs = {
        std::make_shared<NailConstraint>(palm, point(start, palm) + Vec3(0.05, 0.05, 0.1))};
    double distance[2];
    for (int with = 0; with < 2; ++with) {
      IkActor a;
      a.model = &H();
      a.pose = start;
      a.reference = with ? &rest : nullptr;
      Solver solver;
      const IkResult r = solver.solve(std::span(&a, 1), cs);
      EXPECT_TRUE(r.solved) << "trial " << trial << (with ? " with" : " without");
      distance[with] = pose_distance(H(), a.pose, rest);
    }
    EXPECT_LT(distance[1], 0.8 * distance[0]) << "trial " << trial;
  }
}

// A body facing -Z has its root rotation vector near length pi, where the same orientation has
// two rotation vectors pointing opposite ways. The reference 1 degree of yaw past the wrap from
// the start is 1 degree away, not nearly 360: the solution stays beside both.
TEST(Solver, ReferenceAcrossThePiWrapIsTheNearbyOrientation) {
  const Pose rest = H().rest_pose();
  Pose start = rest, reference = rest;
  start.rotations[kWaist] = glm::angleAxis(kPi - 0.5 * kDegToRad, Vec3(0, 1, 0));
  reference.rotations[kWaist] = glm::angleAxis(kPi + 0.5 * kDegToRad, Vec3(0, 1, 0));
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const std::vector<ConstraintPtr> cs = {
      std::make_shared<NailConstraint>(palm, point(start, palm) + Vec3(0.05, 0.05, 0.05))};
  IkActor a;
  a.model = &H();
  a.pose = start;
  a.reference = &reference;
  Solver solver;
  EXPECT_TRUE(solver.solve(std::span(&a, 1), cs).solved);
  EXPECT_LT(angle_between(a.pose.rotations[kWaist], start.rotations[kWaist]) * kRadToDeg, 3.0);
  EXPECT_LT(angle_between(a.pose.rotations[kWaist], reference.rotations[kWaist]) * kRadToDeg, 3.0);
}

// The arm driven straight towards a point just beyond its length (a singular configuration,
// 4.3.6.4): the solver detects the ill-conditioning and relaxes instead of thrashing, and ends
// finite, within the limits, reported unsolved, as close as the straight arm gets.
TEST(Solver, RelaxesNearASingularStraightArm) {
  const Pose rest = H().rest_pose();
  const ActorPoint palm = actor_point(H(), "R_Hand.palm");
  const Vec3 shoulder = point(rest, ActorPoint{0, kRBicep, Vec3(0.0)});
  const double length = glm::length(point(rest, palm) - shoulder);
  IkActor a;
  a.model = &H();
  a.pose = rest;
  // Only the arm below the shoulder girdle: the palm then reaches no further than `length`.
  a.live.assign(H().dof_count(), 0);
  for (int part : {int(kRBicep), int(kRForearm), int(kRHand)}) {
    for (int d = 0; d < dof_count(H().bodypart(part).joint.type); ++d)
      a.live[H().first_dof(part) + d] = 1;
  }
  const std::vector<ConstraintPtr> cs = {
      std::make_shared<NailConstraint>(palm, shoulder + Vec3(0.0, 0.0, 1.03 * length), 0)};
  SolverOptions o;
  Solver solver(o);
  const IkResult r = solver.solve(std::span(&a, 1), cs);
  ASSERT_TRUE(finite_pose(a.pose));
  EXPECT_TRUE(r.relaxed);
  EXPECT_FALSE(r.solved);
  EXPECT_LT(r.iterations, o.max_iterations);
  EXPECT_LE(r.max_step, o.max_rotation_step + 1e-12);
  EXPECT_TRUE(pose_within_limits(H(), a.pose));
  // The miss is the 3 % the target lies beyond the straight arm.
  EXPECT_NEAR(glm::length(point(a.pose, palm) - (shoulder + Vec3(0.0, 0.0, 1.03 * length))),
              0.03 * length, 0.005 * length);
}

TEST(Solver, RejectsBadInput) {
  Solver solver;
  const std::vector<ConstraintPtr> none;
  EXPECT_THROW(solver.solve({}, none), Error);
  IkActor a;
  EXPECT_THROW(solver.solve(std::span(&a, 1), none), Error);  // no model
  a.model = &H();
  a.pose = H().rest_pose();
  a.live.assign(3, 1);
  EXPECT_THROW(solver.solve(std::span(&a, 1), none), Error);  // wrong live mask
  a.live.clear();
  a.pose.root.y = NAN;
  EXPECT_THROW(solver.solve(std::span(&a, 1), none), Error);
  a.pose = H().rest_pose();
  const std::vector<ConstraintPtr> null_one = {nullptr};
  EXPECT_THROW(solver.solve(std::span(&a, 1), null_one), Error);
  const std::vector<ConstraintPtr> other_actor = {
      std::make_shared<NailConstraint>(ActorPoint{1, kRHand, Vec3(0.0)}, Vec3(0.0))};
  EXPECT_THROW(solver.solve(std::span(&a, 1), other_actor), Error);
}

}  // namespace
}  // namespace shaker::ik

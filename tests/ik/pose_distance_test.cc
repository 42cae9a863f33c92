// Pose distance Ê_dm (thesis 4.4, eq. 4.17) and its own-muscles per-group variant (6.1.3.4).
#include "ik/pose_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.h"
#include "skeleton/dofs.h"
#include "skeleton/humanoid.h"
#include "test_util.h"

namespace shaker::ik {
namespace {

const CharacterModel& H() { return humanoid(); }

Pose random_pose(std::mt19937& rng) {
  const std::vector<double> d = testing::random_dofs(H(), rng, 1.0);
  Pose p;
  dofs_to_pose(H(), d, p);
  return p;
}

TEST(PoseDistance, ZeroForEqualPoses) {
  std::mt19937 rng(1);
  for (int i = 0; i < 5; ++i) {
    const Pose p = random_pose(rng);
    EXPECT_NEAR(pose_distance(H(), p, p), 0.0, 1e-6);
    std::vector<double> g(H().group_count());
    group_pose_distances(H(), p, p, g);
    for (double x : g) EXPECT_NEAR(x, 0.0, 1e-6);
  }
}

TEST(PoseDistance, Symmetric) {
  std::mt19937 rng(2);
  for (int i = 0; i < 5; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const double ab = pose_distance(H(), a, b);
    EXPECT_GT(ab, 1.0);
    EXPECT_NEAR(ab, pose_distance(H(), b, a), 1e-9 * ab);
    std::vector<double> gab(H().group_count()), gba(H().group_count());
    group_pose_distances(H(), a, b, gab);
    group_pose_distances(H(), b, a, gba);
    for (int g = 0; g < H().group_count(); ++g) EXPECT_NEAR(gab[g], gba[g], 1e-9 * ab);
  }
}

TEST(PoseDistance, RigidTranslationIsTotalMassTimesDistance) {
  ASSERT_NEAR(H().total_mass(), 75.0, 1e-9);
  std::mt19937 rng(3);
  const Pose a = random_pose(rng);
  for (double d : {0.01, 0.5, 2.0}) {
    Pose b = a;
    b.root += Vec3(0.6, 0.0, -0.8) * d;  // a unit direction times d
    EXPECT_NEAR(pose_distance(H(), a, b), 75.0 * d, 1e-9 * 75.0 * d);
  }
}

// The closed form against a Monte-Carlo integral of m · RMS displacement over the solid.
TEST(PoseDistance, BodypartDisplacementMatchesSampledPoints) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int part = 0; part < H().bodypart_count(); ++part) {
    const Bodypart& b = H().bodypart(part);
    if (b.shape.kind == ShapeKind::kCapsule) continue;
    const Transform ta{Vec3(0.1, 1.0, -0.2), quat_exp(Vec3(0.3, -0.4, 0.2))};
    const Transform tb{Vec3(0.15, 0.9, -0.1), quat_exp(Vec3(-0.2, 0.5, 0.1))};
    double sum = 0.0;
    int n = 0;
    while (n < 200000) {
      const Vec3 r(u(rng), u(rng), u(rng));
      if (b.shape.kind == ShapeKind::kEllipsoid && glm::dot(r, r) > 1.0) continue;
      const Vec3 p = b.shape.centre + 0.5 * b.shape.extent * r;
      const Vec3 d = ta.apply(p) - tb.apply(p);
      sum += glm::dot(d, d);
      ++n;
    }
    const double sampled = b.mass * std::sqrt(sum / n);
    EXPECT_NEAR(bodypart_displacement(b, ta, tb), sampled, 0.01 * sampled) << b.name;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// A group's own muscles: moving only the groups above it (waist, torso) leaves the arms',
// legs' and head's own distances at zero, while the whole body moves.
TEST(PoseDistance, OwnMusclesIgnoreMotionOfTheGroupsAbove) {
  std::mt19937 rng(5);
  const Pose a = random_pose(rng);
  Pose b = a;
  b.root += Vec3(0.3, 0.1, 0.0);
  b.rotations[kWaist] = quat_exp(Vec3(0.2, 0.7, -0.1)) * a.rotations[kWaist];
  b.rotations[kAbdomen] = quat_exp(Vec3(0.3, 0.0, 0.2)) * a.rotations[kAbdomen];
  b.rotations[kChest] = quat_exp(Vec3(0.0, 0.2, 0.1)) * a.rotations[kChest];
  std::vector<double> g(H().group_count());
  group_pose_distances(H(), a, b, g);
  EXPECT_GT(pose_distance(H(), a, b), 10.0);
  EXPECT_GT(g[kGroupWaist], 1.0);
  EXPECT_GT(g[kGroupTorso], 1.0);
  for (int k : {int(kGroupHeadNeck), int(kGroupLeftLeg), int(kGroupRightLeg), int(kGroupLeftArm),
                int(kGroupRightArm)}) {
    EXPECT_NEAR(g[k], 0.0, 1e-6) << H().group_name(k);
  }
  // Moving the right forearm counts for the right arm only.
  Pose c = b;
  c.rotations[kRForearm] = quat_exp(Vec3(0.0, 0.0, 0.8)) * b.rotations[kRForearm];
  group_pose_distances(H(), b, c, g);
  for (int k = 0; k < H().group_count(); ++k) {
    if (k == kGroupRightArm) {
      EXPECT_GT(g[k], 0.1);
    } else {
      EXPECT_NEAR(g[k], 0.0, 1e-6) << H().group_name(k);
    }
  }
}

TEST(PoseDistance, RejectsAShortOutput) {
  const Pose p = H().rest_pose();
  std::vector<double> g(H().group_count() - 1);
  EXPECT_THROW(group_pose_distances(H(), p, p, g), Error);
  Pose bad = p;
  bad.root.x = NAN;
  EXPECT_THROW(pose_distance(H(), p, bad), Error);
  bad = p;
  bad.rotations[kRHand].w = INFINITY;
  std::vector<double> all(H().group_count());
  EXPECT_THROW(group_pose_distances(H(), bad, p, all), Error);
}

}  // namespace
}  // namespace shaker::ik

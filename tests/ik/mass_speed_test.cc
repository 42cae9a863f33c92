// Mass speed and the mass-speed-limit analyser (thesis 6.1.3.4) on fast synthetic swings.
#include "ik/mass_speed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "skeleton/humanoid.h"

namespace shaker::ik {
namespace {

const CharacterModel& H() { return humanoid(); }

// The rest pose with the root sliding along +X at `speed` m/s for one second.
ClipPtr slide(double speed) {
  KeyframedCurves c;
  c.groups = H().all_groups();
  c.rotations.resize(H().bodypart_count());
  const Vec3 r0 = H().rest_pose().root;
  c.root.times = {0.0, 1.0};
  c.root.values = {r0, r0 + Vec3(speed, 0.0, 0.0)};
  return std::make_shared<KeyframedPrimitive>(H(), std::move(c));
}

// A swing of one bodypart about its local Z by `angle` radians over `seconds`, and back.
ClipPtr swing(int bodypart, double angle, double seconds) {
  KeyframedCurves c;
  c.groups = H().all_groups();
  c.rotations.resize(H().bodypart_count());
  c.rotations[bodypart].times = {0.0, seconds, 2.0 * seconds};
  c.rotations[bodypart].values = {identity_quat(), axis_angle(Vec3(0, 0, 1), angle),
                                  identity_quat()};
  return std::make_shared<KeyframedPrimitive>(H(), std::move(c));
}

TEST(MassSpeed, RootSlideMovesOnlyTheWaistGroupsOwnMass) {
  const ClipPtr c = slide(2.0);
  std::vector<double> s(H().group_count());
  mass_speed(*c, 0.0, 1.0, s);
  double waist_mass = 0.0;
  for (int i : H().group_members(kGroupWaist)) waist_mass += H().bodypart(i).mass;
  EXPECT_NEAR(s[kGroupWaist], waist_mass * 2.0, 1e-9);
  for (int g = 0; g < H().group_count(); ++g) {
    if (g != kGroupWaist) {
      EXPECT_NEAR(s[g], 0.0, 1e-9) << H().group_name(g);
    }
  }
}

TEST(MassSpeed, AnalyserFindsEachGroupsFastestMotion) {
  // Motion 0 swings the right forearm quickly, motion 1 the left thigh and, more slowly, the
  // right forearm: the right arm's limit comes from motion 0, the left leg's from motion 1.
  std::vector<ClipPtr> motions = {swing(kRForearm, 1.5, 0.25), swing(kLThigh, 1.0, 0.3)};
  {
    KeyframedCurves c;
    c.groups = H().all_groups();
    c.rotations.resize(H().bodypart_count());
    c.rotations[kLThigh].times = {0.0, 0.3, 0.6};
    c.rotations[kLThigh].values = {identity_quat(), axis_angle(Vec3(1, 0, 0), 1.0),
                                   identity_quat()};
    c.rotations[kRForearm].times = {0.0, 0.6};
    c.rotations[kRForearm].values = {identity_quat(), axis_angle(Vec3(0, 0, 1), 0.3)};
    motions[1] = std::make_shared<KeyframedPrimitive>(H(), std::move(c));
  }
  const MassSpeedLimits r = analyse_mass_speed_limits(motions, 60.0);
  ASSERT_EQ(int(r.limit.size()), H().group_count());
  EXPECT_EQ(r.motion[kGroupRightArm], 0);
  EXPECT_EQ(r.motion[kGroupLeftLeg], 1);
  EXPECT_GT(r.limit[kGroupRightArm], 0.5);
  EXPECT_GT(r.limit[kGroupLeftLeg], 2.0);
  // Groups no motion moves keep a zero limit.
  EXPECT_NEAR(r.limit[kGroupLeftArm], 0.0, 1e-9);
  EXPECT_NEAR(r.limit[kGroupHeadNeck], 0.0, 1e-9);
  // The peak of a spherical-cubic swing out and back lies inside the motion, away from its
  // turning point.
  EXPECT_GT(r.at_time[kGroupRightArm], 0.0);
  EXPECT_LT(r.at_time[kGroupRightArm], 0.5);
  // A frame-to-frame speed can never exceed the steepest instantaneous one: cross-check the
  // right arm against a fine sampling of the same motion.
  double fine = 0.0;
  std::vector<double> s(H().group_count());
  for (int f = 0; f < 500; ++f) {
    mass_speed(*motions[0], f * 0.001, 0.001, s);
    fine = std::max(fine, s[kGroupRightArm]);
  }
  EXPECT_LE(r.limit[kGroupRightArm], fine * 1.001);
  EXPECT_GT(r.limit[kGroupRightArm], 0.9 * fine);
}

TEST(MassSpeed, RejectsBadInput) {
  std::vector<double> s(H().group_count());
  const ClipPtr c = slide(1.0);
  EXPECT_THROW(mass_speed(*c, 0.0, 0.0, s), Error);
  EXPECT_THROW(mass_speed(*c, NAN, 0.1, s), Error);
  std::vector<double> short_out(2);
  EXPECT_THROW(mass_speed(*c, 0.0, 0.1, short_out), Error);
  EXPECT_THROW(analyse_mass_speed_limits({}, 30.0), Error);
  const std::vector<ClipPtr> one = {c};
  EXPECT_THROW(analyse_mass_speed_limits(one, 0.0), Error);
  EXPECT_THROW(analyse_mass_speed_limits(one, INFINITY), Error);
  // Shorter than a frame at 30 fps.
  KeyframedCurves k;
  k.groups = H().all_groups();
  k.rotations.resize(H().bodypart_count());
  k.root.times = {0.0, 0.01};
  k.root.values = {H().rest_pose().root, H().rest_pose().root};
  const std::vector<ClipPtr> tiny = {std::make_shared<KeyframedPrimitive>(H(), std::move(k))};
  EXPECT_THROW(analyse_mass_speed_limits(tiny, 30.0), Error);
  // Motions of another character model.
  const CharacterModel other("other", H().bodyparts(), H().group_names(), {});
  KeyframedCurves o;
  o.groups = other.all_groups();
  o.rotations.resize(other.bodypart_count());
  o.root.times = {0.0, 1.0};
  o.root.values = {Vec3(0.0), Vec3(0.0)};
  const std::vector<ClipPtr> mixed = {c, std::make_shared<KeyframedPrimitive>(other, std::move(o))};
  EXPECT_THROW(analyse_mass_speed_limits(mixed, 30.0), Error);
}

}  // namespace
}  // namespace shaker::ik

// Clip-mix: blend and differential modes, per-group weights, below-levels per operand.
#include "clip/mix.h"

#include <gtest/gtest.h>

#include "clip/hold.h"
#include "clip_fixtures.h"
#include "core/error.h"
#include "skeleton/rigid_body.h"

namespace shaker::test {
namespace {

TEST(ClipMix, WeightsZeroAndOneReproduceTheOperands) {
  const auto a = keyframed_motion(1.0), b = keyframed_motion(1.0, 0.125, 2.2);
  const ClipMix zero(a, b, uniform_weights(H(), 0.0)), one(a, b, uniform_weights(H(), 1.0));
  for (double t : {0.0, 0.35, 1.0}) {
    EXPECT_EQ(pose_distance(pose_of(zero, t), pose_of(*a, t)), 0.0);
    EXPECT_EQ(pose_distance(pose_of(one, t), pose_of(*b, t)), 0.0);
  }
}

TEST(ClipMix, PerGroupWeights) {
  const auto a = keyframed_motion(1.0), b = keyframed_motion(1.0, 0.125, 2.2);
  std::vector<double> w = uniform_weights(H(), 0.0);
  w[kGroupRightArm] = 1.0;
  w[kGroupTorso] = 0.3;
  const ClipMix mix(a, b, w);
  const Pose p = pose_of(mix, 0.4), pa = pose_of(*a, 0.4), pb = pose_of(*b, 0.4);
  EXPECT_EQ(pose_distance(p, pb, group_bit(kGroupRightArm)), 0.0);
  const GroupSet rest = H().all_groups() & ~group_bit(kGroupRightArm) & ~group_bit(kGroupTorso);
  EXPECT_EQ(pose_distance(p, pa, rest), 0.0);
  const double whole = angle_between(pa.rotations[kChest], pb.rotations[kChest]);
  EXPECT_NEAR(angle_between(pa.rotations[kChest], p.rotations[kChest]), 0.3 * whole, 1e-12);
}

TEST(ClipMix, PartialSecondOperand) {
  const auto walk = keyframed_motion(1.0);
  const auto wave = keyframed_motion(1.0, 0.125, 1.0, group_bit(kGroupLeftArm));
  std::vector<double> w = uniform_weights(H(), 1.0);
  const ClipMix mix(walk, wave, w);
  EXPECT_EQ(mix.defined_groups(0.5), H().all_groups());
  const Pose p = pose_of(mix, 0.5);
  EXPECT_EQ(pose_distance(p, pose_of(*wave, 0.5), group_bit(kGroupLeftArm)), 0.0);
  EXPECT_EQ(pose_distance(p, pose_of(*walk, 0.5), H().all_groups() & ~group_bit(kGroupLeftArm)),
            0.0);
  // A group only the second defines, with weight 0, is not defined by the mix.
  const ClipMix none(wave, walk, uniform_weights(H(), 0.0));
  EXPECT_EQ(none.defined_groups(0.5), group_bit(kGroupLeftArm));
}

TEST(ClipMix, DifferentialAddsOnlyTheChangeFromTheReference) {
  const auto base = keyframed_motion(1.0);
  const auto shiver = keyframed_motion(1.0, 0.125, 0.9);  // poses far from the base's
  MixOptions o;
  o.mode = MixMode::kDifferential;
  o.reference_time = 0.25;
  const ClipMix mix(base, shiver, uniform_weights(H(), 1.0), o);
  // At the reference time the difference is zero: exactly the base.
  EXPECT_LT(pose_distance(pose_of(mix, 0.25), pose_of(*base, 0.25)), 1e-15);
  for (double t : {0.0, 0.6, 0.9}) {
    const Pose p = pose_of(mix, t), b = pose_of(*base, t);
    const Pose s = pose_of(*shiver, t), r = pose_of(*shiver, 0.25);
    for (int k = 0; k < H().bodypart_count(); ++k) {
      const Quat expect = s.rotations[k] * glm::conjugate(r.rotations[k]) * b.rotations[k];
      EXPECT_LT(angle_between(p.rotations[k], expect), 1e-12);
    }
    EXPECT_LT(glm::length(p.root - (b.root + s.root - r.root)), 1e-15);
  }
  // A held second operand has no change: the base comes through untouched.
  const ClipMix still(base, make_hold(shiver, 0.7, {0.0, 1.0}), uniform_weights(H(), 1.0), o);
  EXPECT_LT(pose_distance(pose_of(still, 0.6), pose_of(*base, 0.6)), 1e-15);
  // Half weight: half the change's angle.
  const ClipMix half(base, shiver, uniform_weights(H(), 0.5), o);
  const Pose ph = pose_of(half, 0.6), pb = pose_of(*base, 0.6);
  const Pose ps = pose_of(*shiver, 0.6), pr = pose_of(*shiver, 0.25);
  EXPECT_NEAR(angle_between(ph.rotations[kHead], pb.rotations[kHead]),
              0.5 * angle_between(ps.rotations[kHead], pr.rotations[kHead]), 1e-12);
  EXPECT_LT(glm::length(ph.root - (pb.root + 0.5 * (ps.root - pr.root))), 1e-15);
}

// Reports the below-level it was read with in its root translation's x.
class LevelProbe final : public Clip {
 public:
  LevelProbe() : Clip(H()) {}
  TimeInterval interval() const override { return {0.0, 1.0}; }
  GroupSet defined_groups(double, const BelowLevels*) const override {
    return model().all_groups();
  }
  void evaluate(double, GroupSet groups, Pose& out, const BelowLevels* below) const override {
    for (int b = 0; b < model().bodypart_count(); ++b) {
      if (has_group(groups, model().bodypart(b).group)) out.rotations[b] = identity_quat();
    }
    if (has_group(groups, root_group(model())))
      out.root = Vec3(below ? below->level[0] : -100, 0.0, 0.0);
  }
};

TEST(ClipMix, PassesPerOperandBelowLevels) {
  const auto probe = std::make_shared<const LevelProbe>();
  BelowLevels first, second, caller;
  first.level[0] = 3;
  second.level[0] = 7;
  caller.level[0] = 11;
  MixOptions o;
  o.below_first = first;
  o.below_second = second;
  const ClipMix own(probe, probe, uniform_weights(H(), 0.5), o);
  Pose p;
  own.evaluate(0.5, H().all_groups(), p, &caller);
  EXPECT_DOUBLE_EQ(p.root.x, 5.0);  // (3 + 7) / 2
  const ClipMix passthrough(probe, probe, uniform_weights(H(), 0.5));
  passthrough.evaluate(0.5, H().all_groups(), p, &caller);
  EXPECT_DOUBLE_EQ(p.root.x, 11.0);
}

TEST(ClipMix, RejectsInvalidInput) {
  const auto a = keyframed_motion(1.0);
  const auto w = uniform_weights(H(), 0.5);
  EXPECT_THROW(ClipMix(nullptr, a, w), Error);
  EXPECT_THROW(ClipMix(a, nullptr, w), Error);
  EXPECT_THROW(ClipMix(a, a, std::vector<double>(3, 0.5)), Error);
  static const CharacterModel ball = make_ball("ball", 0.1, 0.5);
  KeyframedCurves c;
  c.groups = ball.all_groups();
  c.rotations.resize(1);
  c.root = {{0.0, 1.0}, {Vec3(0.0), Vec3(1.0)}};
  EXPECT_THROW(ClipMix(a, std::make_shared<const KeyframedPrimitive>(ball, c), w), Error);
  for (double bad : {-0.1, 1.5, double(NAN)}) {
    auto v = w;
    v[kGroupHeadNeck] = bad;
    EXPECT_THROW(ClipMix(a, a, v), Error) << bad;
  }
  MixOptions d;
  d.mode = MixMode::kDifferential;
  d.reference_time = NAN;
  EXPECT_THROW(ClipMix(a, a, w, d), Error);
  d.reference_time = 0.0;
  const auto arm = keyframed_motion(1.0, 0.125, 0.0, group_bit(kGroupLeftArm));
  EXPECT_THROW(ClipMix(a, arm, w, d), Error);  // weighted groups the second lacks
  auto only_arm = uniform_weights(H(), 0.0);
  only_arm[kGroupLeftArm] = 1.0;
  EXPECT_NO_THROW(ClipMix(a, arm, only_arm, d));
}

}  // namespace
}  // namespace shaker::test

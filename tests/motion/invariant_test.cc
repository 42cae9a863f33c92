#include "motion/invariant.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

ActionInvariant nail(const std::string& handle, double from, double to) {
  const CharacterModel& m = humanoid();
  const Handle& h = m.handle(handle);
  ActionInvariant inv;
  inv.name = handle + " plant";
  inv.handle = {handle, h.bodypart, h.point};
  inv.point = {0.09, 0.02, 0.14};
  inv.from = from;
  inv.to = to;
  return inv;
}

const std::vector<KeyTime> kTimes = {
    {"start", 1.0}, {"touch", 2.0}, {"release", 4.0}, {"end", 5.0}};

TEST(Invariants, BridgeConvertsCanonicalTimeAndGroups) {
  const CharacterModel& m = humanoid();
  const ActionInvariant inv[] = {nail("L_Foot.ball", 0.5, 2.5)};
  const std::vector<ik::TimedConstraint> c = to_timed_constraints(m, inv, kTimes);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].active.start, 1.5);
  EXPECT_DOUBLE_EQ(c[0].active.end, 4.5);
  EXPECT_EQ(c[0].groups, ik::chain_groups(m, m.bodypart_index("L_Foot")));
  EXPECT_EQ(c[0].constraint->rows(), 3);
  EXPECT_EQ(c[0].constraint->priority(), 0);
}

TEST(Invariants, EveryKindBecomesItsConstraint) {
  const CharacterModel& m = humanoid();
  std::vector<ActionInvariant> all;
  for (InvariantKind k : {InvariantKind::kNail, InvariantKind::kOrientation, InvariantKind::kAim,
                          InvariantKind::kAboveFloor, InvariantKind::kTouch}) {
    ActionInvariant inv = nail("R_Hand.palm", 0, 3);
    inv.kind = k;
    inv.name = invariant_kind_name(k);
    if (k == InvariantKind::kTouch || k == InvariantKind::kAim) {
      inv.target = BodyPoint{"", m.bodypart_index("Head"), {0, 0.1, 0}};
    }
    all = {inv};
    const std::vector<ik::TimedConstraint> c = to_timed_constraints(m, all, kTimes);
    const int rows[] = {3, 3, 2, 1, 3};
    EXPECT_EQ(c[0].constraint->rows(), rows[int(k)]) << inv.name;
  }
}

TEST(Invariants, AtMostOneOfAKindOnAPointAtAnyInstant) {
  const CharacterModel& m = humanoid();
  const ActionInvariant overlapping[] = {nail("L_Foot.ball", 0, 2), nail("L_Foot.ball", 1.5, 3)};
  EXPECT_THROW(check_invariants(m, overlapping, 4), Error);
  // Touching intervals hand over; different kinds on one point coexist.
  ActionInvariant above = nail("L_Foot.ball", 0, 3);
  above.kind = InvariantKind::kAboveFloor;
  const ActionInvariant fine[] = {nail("L_Foot.ball", 0, 2), nail("L_Foot.ball", 2, 3), above};
  EXPECT_NO_THROW(check_invariants(m, fine, 4));
}

TEST(Invariants, InvalidInputs) {
  const CharacterModel& m = humanoid();
  const auto rejects = [&](ActionInvariant inv) {
    const ActionInvariant one[] = {inv};
    EXPECT_THROW(check_invariants(m, one, 4), Error) << inv.name;
  };
  rejects(nail("L_Foot.ball", -0.1, 1));
  rejects(nail("L_Foot.ball", 0, 3.5));
  rejects(nail("L_Foot.ball", 2, 1));
  rejects(nail("L_Foot.ball", std::nan(""), 1));
  ActionInvariant bad_part = nail("L_Foot.ball", 0, 1);
  bad_part.handle.bodypart = 99;
  rejects(bad_part);
  ActionInvariant touch = nail("L_Foot.ball", 0, 1);
  touch.kind = InvariantKind::kTouch;
  rejects(touch);
  ActionInvariant inf = nail("L_Foot.ball", 0, 1);
  inf.point.x = INFINITY;
  rejects(inf);
}

TEST(Invariants, MirrorSwapsSidesAndReflectsValues) {
  const CharacterModel& m = humanoid();
  ActionInvariant inv = nail("L_Foot.ball", 0, 1);
  inv.axis = {0.3, 0, 1};
  const ActionInvariant r = mirror_invariant(m, inv);
  EXPECT_EQ(r.handle.handle, "R_Foot.ball");
  EXPECT_EQ(r.handle.bodypart, m.bodypart_index("R_Foot"));
  EXPECT_EQ(r.point, Vec3(-0.09, 0.02, 0.14));
  EXPECT_EQ(r.axis, Vec3(-0.3, 0, 1));
  EXPECT_EQ(mirror_invariant(m, r).handle.handle, "L_Foot.ball");
}

}  // namespace
}  // namespace shaker::motion

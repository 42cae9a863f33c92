#include "motion/footsteps.h"

#include <gtest/gtest.h>

#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"

namespace shaker::motion {
namespace {

BaseMotion stepping() {
  const CharacterModel& m = humanoid();
  BaseMotion b;
  b.name = "step";
  b.key_times = {{"start", 0.0}, {"lift", 0.5}, {"land", 1.0}, {"end", 2.0}};
  b.keys = {{0.0, {{0, {0, 1, 0, 0, 0, 0}}}, {}}, {2.0, {{0, {0, 1, 0, 0, 0, 0}}}, {}}};
  const int l = m.bodypart_index("L_Foot"), r = m.bodypart_index("R_Foot");
  b.footsteps = {{l, 0.5, 1.0, 1.5}, {r, std::nullopt, 0.0, 0.0}};
  return b;
}

TEST(Footsteps, PhasesFollowTheAnnotations) {
  const CharacterModel& m = humanoid();
  const std::vector<FootPhase> p = foot_phases(stepping());
  const int l = m.bodypart_index("L_Foot"), r = m.bodypart_index("R_Foot");
  const std::vector<FootPhase> want = {{l, FootState::kFlat, 0.0, 1.0},
                                       {l, FootState::kFree, 1.0, 2.0},
                                       {l, FootState::kHeelLock, 2.0, 2.5},
                                       {l, FootState::kFlat, 2.5, 3.0},
                                       {r, FootState::kFlat, 0.0, 3.0}};
  EXPECT_EQ(p, want);
  const std::vector<FootPhase> mirrored = mirror_phases(m, p);
  EXPECT_EQ(mirrored[0].foot, r);
  EXPECT_EQ(mirrored[4].foot, l);
}

TEST(Footsteps, PlantsAreOnTheFloorWhereTheFeetAre) {
  const CharacterModel& m = humanoid();
  const BaseMotion b = stepping();
  const ClipPtr c = base_motion_clip(b, m);
  const std::vector<FootPhase> p = foot_phases(b);
  const std::vector<ActionInvariant> inv = footstep_invariants(m, *c, b.key_times, p);
  // Flat: ball nail + heel nail + toes flat; heel-lock: heel nail. Three flat phases, one
  // heel-lock.
  ASSERT_EQ(inv.size(), 3u * 3u + 1u);
  EXPECT_EQ(inv[0].name, "L_Foot.ball plant");
  EXPECT_TRUE(inv[0].plant);
  EXPECT_NEAR(inv[0].point.x, 0.09, 1e-12);
  EXPECT_NEAR(inv[0].point.y, 0.02, 1e-12);
  EXPECT_NEAR(inv[0].point.z, 0.14, 1e-12);
  EXPECT_EQ(inv[1].name, "L_Foot.heel plant");
  EXPECT_NEAR(inv[1].point.y, 0.02, 1e-12);
  EXPECT_NEAR(inv[1].point.z, -0.05, 1e-12);
  EXPECT_EQ(inv[2].kind, InvariantKind::kOrientation);
  EXPECT_EQ(inv[3].name, "L_Foot.heel plant");
  EXPECT_EQ(inv[3].kind, InvariantKind::kNail);
  EXPECT_DOUBLE_EQ(inv[3].from, 2.0);
  EXPECT_DOUBLE_EQ(inv[3].to, 2.5);
  EXPECT_NO_THROW(check_invariants(m, inv, 4));
}

TEST(Footsteps, StanceOverridePlantsTheFirstPhaseWhereTheActorStands) {
  const CharacterModel& m = humanoid();
  const BaseMotion b = stepping();
  const ClipPtr c = base_motion_clip(b, m);
  const PlantOverride o[] = {{m.bodypart_index("R_Foot"), {-0.2, 0.5, 0.3}, {-0.2, 0.5, 0.1}, 0.3}};
  const std::vector<ActionInvariant> inv =
      footstep_invariants(m, *c, b.key_times, foot_phases(b), o);
  // The right foot's one flat phase comes last: ball, heel, toes.
  const ActionInvariant& right = inv[inv.size() - 3];
  EXPECT_EQ(right.name, "R_Foot.ball plant");
  EXPECT_EQ(right.point.x, -0.2);
  EXPECT_NEAR(right.point.y, 0.02, 1e-12);  // put on the floor
  EXPECT_EQ(right.point.z, 0.3);
  EXPECT_EQ(inv[inv.size() - 2].point.z, 0.1);
  EXPECT_NEAR(rotation_angle(inv.back().orientation), 0.3, 1e-12);
}

}  // namespace
}  // namespace shaker::motion

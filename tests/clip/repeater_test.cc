// Clip-repeater: cycles stitched continuously, the root walking on.
#include "clip/repeater.h"

#include <gtest/gtest.h>

#include "clip_fixtures.h"
#include "core/error.h"

namespace shaker::test {
namespace {

// One second of a gait whose swings repeat every 0.8 s but drift by 0.3 rad/s, so consecutive
// cycles do not meet without the overlap blend; the root walks 1 m/s along z.
std::shared_ptr<const KeyframedPrimitive> drifting_cycle() {
  const CharacterModel& h = H();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  for (int i = 0; i <= 20; ++i) {
    const double t = i * 0.05;
    c.root.times.push_back(t);
    c.root.values.push_back(Vec3(0.0, 1.0 + 0.02 * std::cos(2.0 * kPi * t / 0.4), t));
    for (int b = 0; b < h.bodypart_count(); ++b) {
      c.rotations[b].times.push_back(t);
      c.rotations[b].values.push_back(
          quat_exp(axis_of(b) * (0.4 * std::sin(2.0 * kPi * t / 0.8 + b) + 0.3 * t)));
    }
  }
  return std::make_shared<const KeyframedPrimitive>(h, std::move(c));
}

TEST(ClipRepeater, ContinuousAtTheSeams) {
  const auto cycle = drifting_cycle();
  RepeaterOptions o;
  o.cycles = 3;
  o.overlap = 0.2;
  const ClipRepeater rep(cycle, o);
  EXPECT_DOUBLE_EQ(rep.period(), 0.8);
  EXPECT_DOUBLE_EQ(rep.interval().end, 2.6);
  const double eps = 1e-9;
  for (double seam : {0.8, 1.0, 1.6, 1.8}) {
    EXPECT_LT(pose_distance(pose_of(rep, seam - eps), pose_of(rep, seam + eps)), 1e-7) << seam;
  }
  // Without the blend the cycles would jump by the drift, 0.3 rad/s * 0.8 s.
  EXPECT_NEAR(angle_between(cycle->rotation(kHead, 0.8), cycle->rotation(kHead, 0.0)), 0.24,
              0.02 + 1e-9);
  // Inside a cycle, away from overlaps, it is the operand shifted by whole periods.
  EXPECT_LT(pose_distance(pose_of(rep, 1.3), pose_of(*cycle, 0.5), ~group_bit(kGroupWaist)), 1e-15);
}

TEST(ClipRepeater, AdvancesTheRootEachCycle) {
  const auto cycle = drifting_cycle();
  RepeaterOptions o;
  o.cycles = 3;
  o.overlap = 0.2;
  const ClipRepeater rep(cycle, o);
  EXPECT_NEAR(rep.advance().z, 0.8, 1e-12);
  EXPECT_EQ(rep.advance().y, 0.0);
  EXPECT_NEAR(rep.translation(1.3).z, 1.3, 1e-12);
  EXPECT_NEAR(rep.translation(2.6).z, 2.6, 1e-12);
  EXPECT_NEAR(rep.translation(2.1).y, cycle->translation(0.5).y, 1e-15);
  // The walk is continuous through every overlap (root z = t).
  for (int i = 0; i <= 260; ++i) EXPECT_NEAR(rep.translation(i * 0.01).z, i * 0.01, 1e-12);
}

TEST(ClipRepeater, UntilATime) {
  RepeaterOptions o;
  o.until = 5.0;
  o.overlap = 0.2;
  const ClipRepeater rep(drifting_cycle(), o);
  EXPECT_EQ(rep.cycles(), 6);  // 1 + ceil((5 - 1) / 0.8)
  EXPECT_DOUBLE_EQ(rep.interval().end, 5.0);
  EXPECT_NEAR(rep.translation(4.9).z, 4.9, 1e-12);
}

TEST(ClipRepeater, RejectsInvalidInput) {
  const auto cycle = drifting_cycle();
  auto with = [](auto edit) {
    RepeaterOptions o;
    o.cycles = 2;
    edit(o);
    return o;
  };
  EXPECT_THROW(ClipRepeater(nullptr, with([](auto&) {})), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.cycles = -1; })), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.cycles = 0; })), Error);   // neither
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.until = 3.0; })), Error);  // both
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.overlap = -0.1; })), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.overlap = 0.6; })), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.overlap = NAN; })), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.cycles = 0, o.until = -1.0; })), Error);
  EXPECT_THROW(ClipRepeater(cycle, with([](auto& o) { o.cycles = 0, o.until = INFINITY; })), Error);
  KeyframedCurves c;
  c.groups = H().all_groups();
  c.rotations.resize(H().bodypart_count());
  c.root = {{0.5}, {Vec3(0.0, 1.0, 0.0)}};
  EXPECT_THROW(ClipRepeater(std::make_shared<const KeyframedPrimitive>(H(), c), with([](auto&) {})),
               Error);  // a single instant
}

}  // namespace
}  // namespace shaker::test

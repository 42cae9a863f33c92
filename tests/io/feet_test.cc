// The foot operations of retargeting: the two-bone leg fit, pitching the foot to a ball height,
// toes kept out of the floor, and the capture floor found from the source's feet.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "io/floor_level.h"
#include "io/footsteps.h"
#include "io/leg_fit.h"
#include "skeleton/humanoid.h"

namespace shaker {
namespace {

TEST(LegFit, PutsTheAnkleOnTheGoalWithTheKneeInItsRange) {
  const CharacterModel& h = humanoid();
  const Bodypart& shin = h.bodypart(kLShin);
  const Bodypart& foot = h.bodypart(kLFoot);
  const Vec3 hip(0.09, 0.9, 0.0);
  for (const Vec3 goal : {Vec3(0.09, 0.2, 0.1), Vec3(0.2, 0.3, -0.2), Vec3(0.09, 0.5, 0.3)}) {
    const LegFit fit = fit_leg(identity_quat(), hip, goal, shin.offset, foot.offset, shin.joint);
    EXPECT_GE(fit.knee, shin.joint.limits[0].min);
    EXPECT_LE(fit.knee, shin.joint.limits[0].max);
    const Vec3 ankle =
        hip + fit.thigh_world * (shin.offset + axis_angle(Vec3(1, 0, 0), fit.knee) * foot.offset);
    EXPECT_LT(glm::length(ankle - goal), 1e-9) << goal.y;
  }
  // Out of reach: the leg straight (knee 0) and pointing at the goal.
  const Vec3 far(0.09, -1.0, 0.0);
  const LegFit fit = fit_leg(identity_quat(), hip, far, shin.offset, foot.offset, shin.joint);
  EXPECT_NEAR(fit.knee, 0.0, 1e-12);
  const Vec3 dir = glm::normalize(fit.thigh_world * (shin.offset + foot.offset));
  EXPECT_LT(glm::length(dir - glm::normalize(far - hip)), 1e-9);
}

TEST(PitchFoot, BringsTheBallToTheHeightOrAsCloseAsItCan) {
  const Vec3 ankle(0.1, 0.12, 0.0), ball(0.0, -0.05, 0.14);
  const Quat heading = axis_angle(Vec3(0, 1, 0), 0.7);  // a turned foot keeps its heading
  for (const double want : {0.02, 0.07, 0.12, 0.2}) {
    const Quat q = pitch_foot(heading, ankle, ball, want).foot_world;
    EXPECT_NEAR((ankle + q * ball).y, want, 1e-9) << want;
    // Only a pitch about the foot's own x axis: that axis is unchanged.
    EXPECT_LT(glm::length(q * Vec3(1, 0, 0) - heading * Vec3(1, 0, 0)), 1e-9);
  }
  // The ball 14.9 cm from the ankle cannot be 30 cm below it: the foot points straight down.
  const Quat q = pitch_foot(heading, ankle, ball, ankle.y - 0.3).foot_world;
  EXPECT_NEAR((ankle + q * ball).y, ankle.y - glm::length(ball), 1e-9);
  // Already there: no turn.
  const FootPitch same = pitch_foot(heading, ankle, ball, (ankle + heading * ball).y);
  EXPECT_LT(angle_between(same.foot_world, heading), 1e-7);
  EXPECT_NEAR(same.turn, 0.0, 1e-7);
}

// A ball straight below the ankle reaches half its depth at +-60 degrees of pitch, about as far
// from none either way: the turn follows the previous frame's rather than flipping to whichever
// is nearer none by a hair (07_01's right foot flipped 42 degrees mid-swing so).
TEST(PitchFoot, KeepsToTheSolutionOfThePreviousFrame) {
  const Vec3 ankle(0.0, 0.2, 0.0), ball(0.0, -0.15, 0.001);
  const double want = ankle.y - 0.075;
  const FootPitch none = pitch_foot(identity_quat(), ankle, ball, want);
  const FootPitch down = pitch_foot(identity_quat(), ankle, ball, want, -1.0);
  const FootPitch up = pitch_foot(identity_quat(), ankle, ball, want, 1.0);
  EXPECT_NEAR(std::abs(none.turn) * kRadToDeg, 60.0, 0.5);
  EXPECT_NEAR(down.turn * kRadToDeg, -60.0, 0.5);
  EXPECT_NEAR(up.turn * kRadToDeg, 60.0, 0.5);
  for (const FootPitch& p : {none, down, up}) {
    EXPECT_NEAR((ankle + p.foot_world * ball).y, want, 1e-9);
    EXPECT_LT(angle_between(p.foot_world, axis_angle(Vec3(1, 0, 0), p.turn)), 1e-9);
  }
  // A solution far farther from none than the other is not followed: the ball level with the
  // ankle at no turn or half a turn, the foot stays unturned even after a frame turned 178 degrees.
  const FootPitch back = pitch_foot(identity_quat(), ankle, Vec3(0.0, 0.0, 0.15), ankle.y, 3.1);
  EXPECT_NEAR(back.turn, 0.0, 1e-6);
}

TEST(ToesAboveFloor, BendsTheToesUpOnlyAsFarAsNeeded) {
  const CharacterModel& h = humanoid();
  const Bodypart& toes = h.bodypart(kLToes);
  // A foot pitched toes-down 30 degrees with its ball 2.5 cm above the floor.
  const Quat pitch = axis_angle(Vec3(1, 0, 0), 30.0 * kDegToRad);
  const Vec3 ankle(0.0, 0.025 - (pitch * toes.offset).y, 0.0);
  const Transform foot{ankle, pitch};
  auto low = [&](double a) {
    return lowest_point(toes,
                        Transform{foot.apply(toes.offset), pitch * axis_angle(Vec3(1, 0, 0), a)});
  };
  ASSERT_LT(low(0.0), 0.0);
  const double a = toes_above_floor(toes, foot, 0.0);
  EXPECT_NEAR(low(a), 0.0, 1e-9);
  EXPECT_LT(a, 0.0);  // -x lifts the toes
  EXPECT_GE(a, toes.joint.limits[0].min);
  // Toes already clear of the floor stay as they are.
  const Transform high{ankle + Vec3(0, 0.2, 0), pitch};
  EXPECT_EQ(toes_above_floor(toes, high, 0.25), 0.25);
  // A foot sunk in the floor: the limit that lifts the toes most.
  const Transform sunk{Vec3(0, -0.5, 0), pitch};
  EXPECT_EQ(toes_above_floor(toes, sunk, 0.0), toes.joint.limits[0].min);
}

TEST(SourceFloor, LevelsATiltedFloorAndFindsTheContactHeights) {
  // Two feet walking 3 m along +z on a floor rising 3 cm a metre: each planted for 60 frames
  // (heel 8 cm and ball 3 cm above the floor), then swinging 20 cm higher at 1.2 m/s.
  std::array<std::vector<Vec3>, 2> heel, ball;
  const double fps = 120.0, slope = 0.03;
  for (int s = 0; s < 2; ++s) {
    double z = s * 0.35;
    for (int f = 0; f < 1200; ++f) {
      const bool swing = (f / 60 + s) % 2 == 1;
      if (swing) z += 1.2 / fps;
      const double floor = 0.5 + slope * z, up = swing ? 0.2 : 0.0;
      heel[s].push_back(Vec3(0.1 * (s ? -1 : 1), floor + 0.08 + up, z));
      ball[s].push_back(Vec3(0.1 * (s ? -1 : 1), floor + 0.03 + up, z + 0.15));
    }
  }
  const SourceFloor fl = fit_source_floor(heel, ball, fps);
  EXPECT_NEAR(fl.tilt_degrees, std::atan(slope) / kDegToRad, 1e-3);
  // Levelled, the plants all stand at one height (rotation about the origin: 0.5 / cos).
  const double floor0 = 0.5 * std::cos(std::atan(slope));
  EXPECT_NEAR(fl.heel_height, floor0 + 0.08 * std::cos(std::atan(slope)), 1e-3);
  EXPECT_NEAR(fl.ball_height, floor0 + 0.03 * std::cos(std::atan(slope)), 5e-3);
  // Contacts spread over less than a metre show no tilt: none is invented.
  std::array<std::vector<Vec3>, 2> h2, b2;
  for (int s = 0; s < 2; ++s)
    for (int f = 0; f < 200; ++f) {
      h2[s].push_back(Vec3(0.1 * s, 0.08 + 0.001 * f, 0.0));
      b2[s].push_back(Vec3(0.1 * s, 0.03, 0.15));
    }
  const SourceFloor flat = fit_source_floor(h2, b2, fps);
  EXPECT_EQ(flat.tilt_degrees, 0.0);
  EXPECT_NEAR(flat.ball_height, 0.03, 1e-12);
}

// One foot's markers standing higher than the other's is no sideways tilt (fitted as one
// plane, the 1.2 cm of 07_01's feet tilted its walk 3.5 degrees about its own line): each foot
// keeps its own floor heights and the walk's own slope along its line is found.
TEST(SourceFloor, EachFootStandsOnItsOwnHeightAndOnlyTheWalkSlopes) {
  std::array<std::vector<Vec3>, 2> heel, ball;
  const double fps = 120.0, slope = 0.01, step = 0.012;  // the right foot 1.2 cm higher
  for (int s = 0; s < 2; ++s) {
    double z = s * 0.35;
    for (int f = 0; f < 1200; ++f) {
      const bool swing = (f / 60 + s) % 2 == 1;
      if (swing) z += 1.2 / fps;
      const double floor = slope * z + s * step, up = swing ? 0.2 : 0.0;
      heel[s].push_back(Vec3(0.1 * (s ? -1 : 1), floor + 0.08 + up, z));
      ball[s].push_back(Vec3(0.1 * (s ? -1 : 1), floor + 0.03 + up, z + 0.15));
    }
  }
  const SourceFloor fl = fit_source_floor(heel, ball, fps);
  EXPECT_NEAR(fl.tilt_degrees, std::atan(slope) / kDegToRad, 0.02);
  // Levelled about the walk's line only: the right foot stays 1.2 cm higher.
  EXPECT_NEAR(fl.heel_heights[1] - fl.heel_heights[0], step, 1e-3);
  EXPECT_NEAR(fl.ball_heights[1] - fl.ball_heights[0], step, 1e-3);
  EXPECT_NEAR(fl.heel_height, 0.5 * (fl.heel_heights[0] + fl.heel_heights[1]), 1e-12);
}

}  // namespace
}  // namespace shaker

// The shipped check-watch style is physically sensible: at 'look' the left wrist is in front of
// the chest at chest height, near the eyes, the gaze is on the watch, the watch face turns
// towards the eyes, every angle of the whole motion is within limits and the feet stay planted.
#include <gtest/gtest.h>

#include <cmath>

#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "style/base_motion_clip.h"
#include "style/canonical_time.h"
#include "style_test_util.h"

namespace shaker {
namespace {

const std::string kCheckWatch = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";

double degrees_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) *
         kRadToDeg;
}

class CheckWatch : public ::testing::Test {
 protected:
  const CharacterModel& h = humanoid();
  const Style style = load_style(kCheckWatch, h);
  const BaseMotion& check = style.base_motions.at(0);
  const ClipPtr clip = base_motion_clip(check, h);

  Pose pose_at(double t) const {
    Pose p = h.rest_pose();
    clip->pose(t, p);
    return p;
  }
  Vec3 watch(const Pose& p) const {
    const Annotation* a = check.find_annotation("watch");
    return world_point(h, p, a->bodypart, Vec3(a->values[0], a->values[1], a->values[2]));
  }
};

TEST_F(CheckWatch, AnnotationsDescribeALeftHandedStandingGesture) {
  EXPECT_EQ(style.motion_model, "check-watch");
  EXPECT_EQ(check.name, "check");
  EXPECT_EQ(check.handedness, Handedness::kLeft);
  ASSERT_EQ(check.key_times.size(), 5u);
  const char* names[] = {"start", "raise", "look", "lower", "end"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(check.key_times[size_t(i)].name, names[i]);
  ASSERT_EQ(check.footsteps.size(), 2u);
  for (const Footstep& f : check.footsteps) {
    EXPECT_FALSE(f.lift_off);  // never lifts
    EXPECT_EQ(f.heel_strike, 0.0);
    EXPECT_EQ(f.toe_strike, 0.0);
  }
  const Annotation* w = check.find_annotation("watch");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->bodypart, kLForearm);
}

TEST_F(CheckWatch, AtLookTheWatchIsInFrontOfTheChestAndInView) {
  const Pose p = pose_at(key_time_seconds(check, "look"));
  const Vec3 wrist = world_point(h, p, kLHand, Vec3(0.0));
  const Vec3 chest = world_point(h, p, kChest, Vec3(0.0));
  const Vec3 eyes = handle_position(h, p, h.handle("Head.eyes"));
  const Vec3 w = watch(p);
  EXPECT_GT(wrist.z - chest.z, 0.15);
  EXPECT_GT(wrist.y, 1.1);
  EXPECT_LT(wrist.y, 1.4);
  EXPECT_LT(std::fabs(wrist.x), 0.2);  // in front of the body, not out to the side
  EXPECT_GT(glm::length(wrist - eyes), 0.25);
  EXPECT_LT(glm::length(wrist - eyes), 0.45);
  EXPECT_GT(glm::length(w - eyes), 0.25);
  EXPECT_LT(glm::length(w - eyes), 0.45);
  // The gaze (+Z of the Head frame, from the eyes) is on the watch.
  Transform world[kMaxBodyparts];
  world_transforms(h, p, std::span<Transform>(world, size_t(h.bodypart_count())));
  const Vec3 gaze = world[kHead].rotation * Vec3(0, 0, 1);
  EXPECT_LT(degrees_between(gaze, w - eyes), 20.0);
  // The wrist is turned so the watch face (the forearm's +X at rest) faces the eyes.
  const Vec3 face = world[kLForearm].rotation * Vec3(1, 0, 0);
  EXPECT_LT(degrees_between(face, eyes - w), 30.0);
  // The forearm lies roughly level across the chest (elbow out, wrist in).
  const Vec3 elbow = world_point(h, p, kLForearm, Vec3(0.0));
  EXPECT_LT(std::fabs(wrist.y - elbow.y), 0.1);
  EXPECT_LT(wrist.x, elbow.x - 0.15);
}

TEST_F(CheckWatch, TheHoldKeepsTheWatchStill) {
  const Vec3 at_look = watch(pose_at(key_time_seconds(check, "look")));
  for (double c = 2.0; c <= 3.0; c += 0.05) {
    const Vec3 w = watch(pose_at(canonical_to_seconds(check.key_times, c)));
    EXPECT_LT(glm::length(w - at_look), 0.02) << "canonical time " << c;
  }
}

TEST_F(CheckWatch, StartsAndEndsAtRest) {
  const Pose rest = h.rest_pose();
  for (double t : {0.0, 3.0}) {
    const Pose p = pose_at(t);
    for (int i = 0; i < h.bodypart_count(); ++i) {
      EXPECT_LT(angle_between(p.rotations[i], rest.rotations[i]), 1e-12) << h.bodypart(i).name;
    }
    EXPECT_EQ(p.root, rest.root);
  }
  // Half way through raising, the wrist is on its way up.
  const double rest_wrist = world_point(h, rest, kLHand, Vec3(0.0)).y;
  const double mid = world_point(h, pose_at(0.4), kLHand, Vec3(0.0)).y;
  EXPECT_GT(mid, rest_wrist + 0.05);
}

TEST_F(CheckWatch, EveryFrameIsWithinLimitsAndTheFeetStayPlanted) {
  const Pose rest = h.rest_pose();
  const Vec3 heel[2] = {handle_position(h, rest, h.handle("L_Foot.heel")),
                        handle_position(h, rest, h.handle("R_Foot.heel"))};
  const Vec3 ball[2] = {handle_position(h, rest, h.handle("L_Foot.ball")),
                        handle_position(h, rest, h.handle("R_Foot.ball"))};
  int frames = 0;
  for (int f = 0; f <= int(std::lround(3.0 * check.fps)); ++f, ++frames) {
    const Pose p = pose_at(f / check.fps);
    EXPECT_TRUE(pose_within_limits(h, p, 1e-9)) << "frame " << f;
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "L_Foot" : "R_Foot";
      EXPECT_LT(glm::length(handle_position(h, p, h.handle(std::string(side) + ".heel")) - heel[s]),
                1e-12);
      EXPECT_LT(glm::length(handle_position(h, p, h.handle(std::string(side) + ".ball")) - ball[s]),
                1e-12);
    }
  }
  EXPECT_EQ(frames, 91);
}

}  // namespace
}  // namespace shaker

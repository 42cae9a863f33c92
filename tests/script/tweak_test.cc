// Tweaks (thesis 7.4.2): keyframes, IK constraints, time and warp adjustments attached to an
// action in canonical time — they follow it when its timing changes, a tweak-only edit re-runs
// only the clean-up, and every invalid tweak is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "core/error.h"
#include "director_fixture.h"
#include "script/tweak_cleanup.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script::test {
namespace {

constexpr double kFps = 30.0;

Script tweaked(const std::vector<std::string>& actions, const std::vector<std::string>& tweaks) {
  Script s = script_of(actions);
  for (const std::string& t : tweaks) s.tweaks.push_back(parse_tweak(t, humanoid()));
  return s;
}

Vec3 point_at(const Clip& c, const std::string& handle, double t) {
  const Handle& h = humanoid().handle(handle);
  return world_point(humanoid(), pose_at(c, t), h.bodypart, h.point);
}

double on_frame(double t) { return std::round(t * kFps) / kFps; }

double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

const int kBicep = humanoid().bodypart_index("R_Bicep");

// The keyed joint's angle from what the rough-cut has, turned by 10 degrees about Z.
double key_error_deg(const Directed& d, double canonical) {
  const double t = on_frame(d.state.performance.actions[0].clock().seconds(canonical));
  const Quat want = pose_at(*d.state.performance.rough_cut, t).rotations[size_t(kBicep)] *
                    quat_exp(glm::radians(Vec3{0.0, 0.0, 10.0}));
  return degrees(
      angle_between(pose_at(*d.state.final_cut->clip, t).rotations[size_t(kBicep)], want));
}

std::string point_text(const Vec3& p) {
  return std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z);
}

TEST(Tweak, AKeyAndANailFollowTheirActionWhenItsDurationDoubles) {
  // The left palm 5 cm above where the walk carries it at canonical 2.5, nailed there at that
  // instant; the right upper arm turned 10 degrees at canonical 1.5.
  const Directed plain = direct_script(script_of({"walk path=0,3 speed=1.6"}));
  const double at = plain.state.performance.actions[0].clock().seconds(2.5);
  const Vec3 raised =
      point_at(*plain.state.performance.rough_cut, "L_Hand.palm", on_frame(at)) + Vec3{0, 0.05, 0};
  const std::vector<std::string> tweaks = {"key:1:1.5:R_Bicep:rotate=0,0,10",
                                           "nail:1:2.5:L_Hand.palm:point=" + point_text(raised)};
  const Directed fast = direct_script(tweaked({"walk path=0,3 speed=1.6"}, tweaks));
  const Directed slow = direct_script(tweaked({"walk path=0,3 speed=0.8"}, tweaks));
  const PerformedAction& f = fast.state.performance.actions[0];
  const PerformedAction& s = slow.state.performance.actions[0];
  EXPECT_GT(s.interval.duration(), 1.6 * f.interval.duration());
  EXPECT_GT(s.clock().seconds(1.5), f.clock().seconds(1.5) + 0.3);  // the key moved with it
  EXPECT_LT(key_error_deg(fast, 1.5), 0.1);
  EXPECT_LT(key_error_deg(slow, 1.5), 0.1);
  for (const Directed* d : {&fast, &slow}) {
    const double t = on_frame(d->state.performance.actions[0].clock().seconds(2.5));
    const Vec3 target = *d->script.tweaks[1].point;
    EXPECT_LT(glm::length(point_at(*d->state.final_cut->clip, "L_Hand.palm", t) - target), 0.001)
        << t;
    // Only the tweak holds it there: the rough-cut's palm is 5 cm away (or the slow walk's
    // elsewhere) at that instant.
    EXPECT_GT(glm::length(point_at(*d->state.performance.rough_cut, "L_Hand.palm", t) - target),
              0.02);
  }
}

TEST(Tweak, ATweakOnlyEditRunsNoMotionModelAndPlacesNothing) {
  Script s = script_of({"shrug", "reach target=-0.35,1.0,0.4 hand=right"});
  const motion::EmptyWorld world;
  DirectorState state;
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 2);
  const double t = on_frame(state.performance.actions[0].clock().seconds(1.5));
  const Pose before = pose_at(*state.final_cut->clip, t);
  s.tweaks.push_back(parse_tweak("warp:1:1.5:Head_Neck:rotate=15,0,0", humanoid()));
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 0);
  EXPECT_EQ(state.stats.placed, 0);
  EXPECT_EQ(state.stats.solved, 1);
  // The neck (Head_Neck's first joint) turned 15 degrees from the untweaked final-cut.
  const size_t neck = size_t(humanoid().bodypart_index("Neck"));
  EXPECT_NEAR(degrees(angle_between(pose_at(*state.final_cut->clip, t).rotations[neck],
                                    before.rotations[neck])),
              15.0, 0.5);
  direct(s, library(), world, state);  // nothing changed: nothing runs
  EXPECT_EQ(state.stats.solved, 0);
  s.tweaks.clear();
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 0);
  EXPECT_EQ(state.stats.solved, 1);
}

TEST(Tweak, ANailHoldsItsHandleOverItsSpanWithNoPopAndNoSkate) {
  // The right palm at the shrug's up (canonical 1) held 4 cm further forward until its down.
  const Directed plain = direct_script(script_of({"shrug"}));
  const PerformedAction& a = plain.state.performance.actions[0];
  const Vec3 at =
      point_at(*plain.state.performance.rough_cut, "R_Hand.palm", a.clock().seconds(1.0)) +
      Vec3{0.0, 0.0, 0.04};
  const std::string nail = "nail:1:1..2:R_Hand.palm:point=" + std::to_string(at.x) + "," +
                           std::to_string(at.y) + "," + std::to_string(at.z);
  const Directed d = direct_script(tweaked({"shrug"}, {nail}));
  const Vec3 target = *d.script.tweaks[0].point;
  const motion::ActionClock clock = d.state.performance.actions[0].clock();
  const double from = clock.seconds(1.0), to = clock.seconds(2.0);
  for (int f = int(std::ceil(from * kFps - 1e-9)); f / kFps <= to + 1e-9; ++f)
    EXPECT_LT(glm::length(point_at(*d.state.final_cut->clip, "R_Hand.palm", f / kFps) - target),
              0.001)
        << f;
  for (double b : {from, to}) {
    const quality::ActorMeasureInputs part =
        quality::slice_measure_inputs(d.inputs, {b - 0.2, b + 0.2});
    EXPECT_LT(quality::measure_motion(part.motion, part.plants, part.goals).pop_ratio, 2.0) << b;
  }
  EXPECT_LT(d.metrics.skate_mm, 1.0);
}

TEST(Tweak, ATimeAdjustmentShiftsAnInstantAndScalesASpan) {
  Script s = tweaked({"shrug"}, {"time:1:1:shift=0.2"});
  DirectorState state;
  const motion::EmptyWorld world;
  direct(s, library(), world, state);
  const PerformedAction& a = state.performance.actions[0];
  CleanupAdditions add = tweak_cleanup(s.actor, state.performance, s.tweaks, kFps);
  const double up = a.clock().seconds(1.0);
  EXPECT_NEAR(add.to_final_time(up), up + 0.2, 1e-9);
  EXPECT_NEAR(add.to_final_time(a.clock().seconds(0.0)), a.clock().seconds(0.0), 1e-9);
  EXPECT_NEAR(add.to_final_time(a.clock().seconds(2.0)), a.clock().seconds(2.0), 1e-9);
  // What the rough-cut had at the up, the final-cut has 0.2 s later (the head, unconstrained).
  const int head = humanoid().bodypart_index("Head");
  EXPECT_LT(
      degrees(angle_between(
          pose_at(*add.rough_cut, on_frame(up + 0.2)).rotations[size_t(head)],
          pose_at(*state.performance.rough_cut, on_frame(up + 0.2) - 0.2).rotations[size_t(head)])),
      0.01);
  s.tweaks = {parse_tweak("time:1:1..2:scale=2", humanoid())};
  direct(s, library(), world, state);
  EXPECT_EQ(state.stats.executed, 0);
  const double span = a.clock().seconds(2.0) - a.clock().seconds(1.0);
  EXPECT_NEAR(state.final_cut->clip->interval().end,
              on_frame(state.performance.rough_cut->interval().end + span), 1.0 / kFps);
}

TEST(Tweak, AWarpAdjustmentPassesThroughItsOffsetAndFadesAtTheKeyTimes) {
  const Script s = tweaked({"shrug"}, {"warp:1:1.5:Head:rotate=20,0,0"});
  DirectorState state;
  const motion::EmptyWorld world;
  direct(s, library(), world, state);
  const PerformedAction& a = state.performance.actions[0];
  const CleanupAdditions add = tweak_cleanup(s.actor, state.performance, s.tweaks, kFps);
  const int head = humanoid().bodypart_index("Head");
  const double t = on_frame(a.clock().seconds(1.5));
  const Quat want = pose_at(*state.performance.rough_cut, t).rotations[size_t(head)] *
                    quat_exp(glm::radians(Vec3{20.0, 0.0, 0.0}));
  EXPECT_LT(degrees(angle_between(pose_at(*add.rough_cut, t).rotations[size_t(head)], want)), 1e-6);
  for (double c : {1.0, 2.0}) {
    const double k = a.clock().seconds(c);
    EXPECT_EQ(pose_at(*add.rough_cut, k).rotations[size_t(head)],
              pose_at(*state.performance.rough_cut, k).rotations[size_t(head)])
        << c;
  }
}

TEST(Tweak, TheSameTweaksGiveTheSameBytesTwice) {
  const std::vector<std::string> tweaks = {
      "key:1:1.5:R_Bicep:rotate=0,0,10", "nail:2:1..2:L_Hand.palm",
      "warp:1:1:Waist:offset=0,-0.03,0", "time:2:0.5..1:scale=1.5"};
  const std::vector<std::string> actions = {"shrug", "peer target=1.5,1.6,2"};
  const Directed a = direct_script(tweaked(actions, tweaks));
  const Directed b = direct_script(tweaked(actions, tweaks));
  const SampledFrames& x = a.state.final_cut->clip->frames();
  const SampledFrames& y = b.state.final_cut->clip->frames();
  ASSERT_EQ(x.frame_count, y.frame_count);
  EXPECT_EQ(std::memcmp(x.root.data(), y.root.data(), x.root.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(x.rotations.data(), y.rotations.data(), x.rotations.size() * sizeof(Vec3)),
            0);
}

TEST(Tweak, EveryInvalidTweakIsAClearError) {
  const CharacterModel& m = humanoid();
  expect_error([&] { parse_tweak("kee:1:1:R_Bicep:rotate=0,0,1", m); }, "did you mean 'key'");
  expect_error([&] { parse_tweak("nail:1:1:R_Hand.plam", m); }, "did you mean 'R_Hand.palm'");
  expect_error([&] { parse_tweak("key:1:1:Right_Arn:rotate=0,0,1", m); },
               "did you mean 'Right_Arm'");
  expect_error([&] { parse_tweak("key:1:1:R_Bicep:rotat=0,0,1", m); }, "did you mean 'rotate'");
  expect_error([&] { parse_tweak("key:1:nan:R_Bicep", m); }, "expected a number");
  expect_error([&] { parse_tweak("key:1:1:R_Bicep:rotate=0,nan,0", m); }, "expected a number");
  expect_error([&] { parse_tweak("key:0:1:R_Bicep", m); }, "expected an action number from 1");
  expect_error([&] { parse_tweak("key:1", m); }, "expected KIND:ACTION:AT");
  expect_error([&] { parse_tweak("key:1:1", m); }, "needs a target, a joint or a bodypart-group");
  expect_error([&] { parse_tweak("nail:1:1", m); }, "needs a target, a handle");
  expect_error([&] { parse_tweak("nail:1:2..1:R_Hand.palm", m); }, "ends before it starts");
  expect_error([&] { parse_tweak("key:1:1..2:R_Bicep", m); }, "an instant");
  expect_error([&] { parse_tweak("key:1:1:R_Bicep:offset=0,1,0", m); }, "moves the root");
  expect_error([&] { parse_tweak("time:1:1:R_Bicep:shift=0.1", m); }, "takes no target");
  expect_error([&] { parse_tweak("time:1:1", m); }, "one of shift=S");
  expect_error([&] { parse_tweak("time:1:1:scale=2", m); }, "needs a span");
  expect_error([&] { parse_tweak("time:1:1..2:scale=-1", m); }, "above 0");
  Tweak nan;
  nan.target = "R_Bicep";
  nan.at = std::nan("");
  expect_error([&] { check_tweak(nan, m); }, "not finite");
  expect_error([] { direct_script(tweaked({"shrug"}, {"key:1:9:R_Bicep:rotate=0,0,5"})); },
               "tweak 1 (key): canonical time 9 is outside action 1 ('shrug')'s 0..3");
  expect_error([] { direct_script(tweaked({"shrug"}, {"nail:3:1:R_Hand.palm"})); },
               "attached to action 3, which the script lacks");
  expect_error([] { direct_script(tweaked({"shrug"}, {"time:1:1:shift=5"})); },
               "run time backwards");
}

}  // namespace
}  // namespace shaker::script::test

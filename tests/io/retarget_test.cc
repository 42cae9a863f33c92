#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "fixtures/error_of.h"
#include "fixtures/rest_frames.h"
#include "io/bvh_writer.h"
#include "io/footsteps.h"
#include "io/frame_placement.h"
#include "io/import_bvh.h"
#include "io/resample.h"
#include "io/style_export.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/style_validator.h"

namespace shaker {
namespace {

// The planted-sole correction eases out over ease_frames beside each plant (raised cosine from
// the plant's edge frame), none inside a plant or beyond; two plants that near both add.
TEST(EasedSoleRaise, FadesFromEachPlantEdge) {
  const std::vector<char> planted = {0, 0, 0, 1, 1, 0, 0, 0, 0, 1};
  const std::vector<double> raise = {0, 0, 0, 0.02, 0.03, 0, 0, 0, 0, -0.04};
  const std::vector<double> e = eased_sole_raise(planted, raise, 2);
  ASSERT_EQ(e.size(), planted.size());
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_NEAR(e[1], 0.02 * 0.25, 1e-15);
  EXPECT_NEAR(e[2], 0.02 * 0.75, 1e-15);
  EXPECT_DOUBLE_EQ(e[3], 0.0);
  EXPECT_DOUBLE_EQ(e[4], 0.0);
  EXPECT_NEAR(e[5], 0.03 * 0.75, 1e-15);
  EXPECT_NEAR(e[6], 0.03 * 0.25, 1e-15);
  EXPECT_NEAR(e[7], -0.04 * 0.25, 1e-15);
  EXPECT_NEAR(e[8], -0.04 * 0.75, 1e-15);
  EXPECT_DOUBLE_EQ(e[9], 0.0);
  EXPECT_TRUE(eased_sole_raise({}, {}, 3).empty());
}

const std::string kFixtures = std::string(SHAKER_SOURCE_DIR) + "/tests/io/fixtures/";

using fixtures::error_of;

Pose frame_pose(const SampledFrames& f, int frame) {
  Pose p;
  sampled_pose(f, frame, humanoid().bodypart_count(), p);
  return p;
}

TEST(JointMap, RecognisesTheFixtureAsCgspeedMotionBuilder) {
  const BvhMotion m = read_bvh_file(kFixtures + "cgspeed_small.bvh");
  EXPECT_EQ(recognise_joint_map(m).name, "cgspeed-motionbuilder");
  EXPECT_EQ(shipped_joint_maps().size(), 5u);
}

TEST(JointMap, UnknownSkeletonNamesWhatEachMapLacks) {
  const BvhMotion m = parse_bvh(
      "HIERARCHY\nROOT pelvis\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame "
      "Time: 1\n0\n",
      "x.bvh");
  const std::string e = error_of([&] { recognise_joint_map(m); });
  EXPECT_NE(e.find("x.bvh: no shipped joint map fits this skeleton (root 'pelvis')"),
            std::string::npos);
  EXPECT_NE(e.find("cgspeed-motionbuilder lacks 21 joints (Hips, Spine, Spine1, Neck, ...)"),
            std::string::npos);
}

TEST(JointMap, ParsesUserMapFiles) {
  const JointMap m =
      parse_joint_map("# mine\nname my-rig\nWaist Hips  # pelvis\n\nL_Thigh LUp\n", "m.map");
  EXPECT_EQ(m.name, "my-rig");
  ASSERT_EQ(m.entries.size(), 2u);
  EXPECT_EQ(m.entries[1].first, "L_Thigh");
  EXPECT_EQ(m.entries[1].second, "LUp");
  EXPECT_EQ(error_of([] { parse_joint_map("Waist\n", "m.map"); }),
            "m.map:1:1: expected 'BODYPART SOURCE_JOINT' (or 'name MAP_NAME'), found 1 words");
  EXPECT_EQ(error_of([] { parse_joint_map("# nothing\n", "m.map"); }),
            "m.map: the map has no entries");
  // A name stands for the file in later messages: over 64 bytes it is refused, its echo cut.
  const std::string long_name = "name " + std::string(100000, 'n') + "\nWaist Hips\n";
  const std::string e = error_of([&] { parse_joint_map(long_name, "m.map"); });
  EXPECT_EQ(e.rfind("m.map:1:6: expected a map name of at most 64 bytes, found 100000 ('nnnn", 0),
            0u)
      << e.substr(0, 200);
  EXPECT_LT(e.size(), 200u);
  EXPECT_EQ(parse_joint_map("name " + std::string(64, 'n') + "\nWaist Hips\n", "m.map").name.size(),
            64u);
}

TEST(JointMap, BindingValidatesBothSkeletons) {
  const BvhMotion m = read_bvh_file(kFixtures + "cgspeed_small.bvh");
  const CharacterModel& h = humanoid();
  JointMap map = recognise_joint_map(m);
  auto with = [&](const std::string& part, const std::string& joint) {
    JointMap c = map;
    for (auto& e : c.entries)
      if (e.first == part) e.second = joint;
    return c;
  };
  EXPECT_EQ(error_of([&] { bind_joint_map(with("L_Thigh", "LeftUpLge"), m, h); }),
            "cgspeed-motionbuilder: bodypart L_Thigh: the BVH file has no joint 'LeftUpLge', did "
            "you mean 'LeftUpLeg'?");
  EXPECT_EQ(error_of([&] { bind_joint_map(with("L_Thigh", "RightUpLeg"), m, h); }),
            "cgspeed-motionbuilder: joint 'RightUpLeg' drives both L_Thigh and R_Thigh");
  EXPECT_EQ(error_of([&] { bind_joint_map(with("L_Shin", "Spine"), m, h); }),
            "cgspeed-motionbuilder: joint 'Spine' drives both Abdomen and L_Shin");
  JointMap bad = map;
  bad.entries.emplace_back("L_Thig", "Hips");
  EXPECT_EQ(
      error_of([&] { bind_joint_map(bad, m, h); }),
      "cgspeed-motionbuilder: unknown bodypart 'L_Thig' of humanoid, did you mean 'L_Thigh'?");
  JointMap no_leg = map;
  std::erase_if(no_leg.entries, [](const auto& e) { return e.first == "R_Foot"; });
  EXPECT_EQ(error_of([&] { bind_joint_map(no_leg, m, h); }),
            "cgspeed-motionbuilder: bodypart R_Foot is not mapped (the legs set the scale and the "
            "footsteps)");
  // A mapped joint must lie below its mapped parent's joint.
  JointMap swapped = with("L_Shin", "LeftToeBase");
  for (auto& e : swapped.entries)
    if (e.first == "L_Toes") e.second = "LeftLeg";
  EXPECT_EQ(error_of([&] { bind_joint_map(swapped, m, h); }),
            "cgspeed-motionbuilder: joint 'LeftFoot' (for L_Foot) is not below joint "
            "'LeftToeBase' (for L_Shin) in the BVH hierarchy");
}

TEST(Retarget, DropsSyntheticTPoseAndAlignsTheRestPose) {
  const BvhMotion m = read_bvh_file(kFixtures + "cgspeed_small.bvh");
  EXPECT_TRUE(has_synthetic_first_frame(m));
  const CharacterModel& h = humanoid();
  // No floor: the ankles land exactly on the source's (a planted foot would be put on the floor).
  RetargetOptions no_floor;
  no_floor.level_floor = false;
  const Retargeted r = retarget(m, bind_joint_map(recognise_joint_map(m), m, h), h, no_floor);
  EXPECT_TRUE(r.report.dropped_first_frame);
  EXPECT_EQ(r.frames.frame_count, 2);
  EXPECT_DOUBLE_EQ(r.frames.fps, 1.0 / 0.0083333);
  // Leg length: 2 * (|(2.5,-6.9,0)| + |(2.6,-7.2,0)|) / 2 units against our 0.86 m.
  const double units = std::hypot(2.5, 6.9) + std::hypot(2.6, 7.2);
  EXPECT_NEAR(r.report.metres_per_unit, 0.86 / units, 1e-12);
  // Frame 0 is the source's zero pose, a T-pose: our arms point sideways (+X for the left),
  // our legs along the source's splayed legs.
  const Pose p = frame_pose(r.frames, 0);
  const Vec3 shoulder = world_point(h, p, kLBicep, Vec3(0.0));
  const Vec3 elbow = world_point(h, p, kLForearm, Vec3(0.0));
  const Vec3 arm = glm::normalize(elbow - shoulder);
  EXPECT_NEAR(arm.x, 1.0, 1e-9);
  const Vec3 r_arm = glm::normalize(world_point(h, p, kRForearm, Vec3(0.0)) -
                                    world_point(h, p, kRBicep, Vec3(0.0)));
  EXPECT_NEAR(r_arm.x, -1.0, 1e-9);
  const Vec3 thigh =
      glm::normalize(world_point(h, p, kLShin, Vec3(0.0)) - world_point(h, p, kLThigh, Vec3(0.0)));
  const Vec3 src_thigh = glm::normalize(Vec3(2.5, -6.9, 0));
  EXPECT_GT(glm::dot(thigh, src_thigh), std::cos(0.5 * kDegToRad));
  // Frame 1: the source knee bends 40 degrees; our leg is fitted so our ankle lands on the
  // source's (scaled) ankle, with the knee bent forward-facing within its limits.
  const BvhMotion& src = m;
  std::vector<Quat> g(src.joints.size());
  std::vector<Vec3> at(src.joints.size());
  for (size_t j = 0; j < src.joints.size(); ++j) {
    const int par = src.joints[j].parent;
    const Quat l = bvh_local_rotation(src, int(j), 2);
    const Vec3 t = bvh_local_translation(src, int(j), 2);
    g[j] = par < 0 ? l : g[par] * l;
    at[j] = par < 0 ? t : at[par] + g[par] * t;
  }
  const Pose p1 = frame_pose(r.frames, 1);
  const double k = r.report.metres_per_unit;
  const Vec3 our_hips =
      0.5 * (world_point(h, p1, kLThigh, Vec3(0.0)) + world_point(h, p1, kRThigh, Vec3(0.0)));
  const Vec3 src_hips =
      0.5 * k * (at[src.find_joint("LeftUpLeg")] + at[src.find_joint("RightUpLeg")]);
  const Vec3 ankle = world_point(h, p1, kLFoot, Vec3(0.0)) - our_hips;
  const Vec3 src_ankle = k * at[src.find_joint("LeftFoot")] - src_hips;
  EXPECT_LT(glm::length(ankle - src_ankle), 1e-9);
  double d[1];
  joint_from_quat(h.bodypart(kLShin).joint, p1.rotations[kLShin], d);
  EXPECT_GT(d[0] * kRadToDeg, 30.0);
  EXPECT_LT(d[0] * kRadToDeg, 50.0);
  // The root: metres, the source's hips times the scale, our axes (no flip): frame 1 moves the
  // source root by (0.5, -0.1, 1) units and turns it 30 degrees about z.
  const Vec3 hips0 =
      0.5 * (world_point(h, p, kLThigh, Vec3(0.0)) + world_point(h, p, kRThigh, Vec3(0.0)));
  EXPECT_NEAR(our_hips.x - hips0.x, k * (src_hips.x / k - 1.0), 1e-9);
  EXPECT_NEAR(our_hips.z - hips0.z, k * 1.0, 1e-9);
}

TEST(Retarget, ClampsToJointLimitsAndCountsIt) {
  const CharacterModel& h = humanoid();
  const int frame = 2;
  auto bent = [&](double degrees) {
    BvhMotion m = read_bvh_file(kFixtures + "cgspeed_small.bvh");
    const int spine1 = m.find_joint("Spine1");
    m.values[size_t(frame) * m.channel_count + m.joints[spine1].first_channel + 2] = degrees;
    return retarget(m, bind_joint_map(recognise_joint_map(m), m, h), h);
  };
  // The upper spine bent 60 degrees forward: our chest hinge stops at 35 and the abdomen, whose
  // only child is the chest, takes the other 25, so the chest keeps the source's orientation.
  const Retargeted r60 = bent(60.0);
  EXPECT_EQ(r60.report.clamped_joint_frames, 0);
  const Pose p60 = frame_pose(r60.frames, frame - 1);
  double chest[1];
  joint_from_quat(h.bodypart(kChest).joint, p60.rotations[kChest], chest);
  EXPECT_NEAR(chest[0] * kRadToDeg, 35.0, 1e-6);
  EXPECT_NEAR(angle_between(p60.rotations[kAbdomen], identity_quat()) * kRadToDeg, 25.0, 1e-6);
  // Bent 100 degrees, beyond both (35 + 50): each is clamped by the 15 left over.
  const Retargeted r = bent(100.0);
  EXPECT_EQ(r.report.clamping[kChest].frames, 1);
  EXPECT_NEAR(r.report.clamping[kChest].max_degrees, 15.0, 1e-6);
  EXPECT_EQ(r.report.clamping[kAbdomen].frames, 1);
  EXPECT_NEAR(r.report.clamping[kAbdomen].max_degrees, 15.0, 1e-6);
  EXPECT_EQ(r.report.clamped_joint_frames, 2);
  EXPECT_NEAR(r.report.max_clamp_degrees, 15.0, 1e-6);
  EXPECT_TRUE(pose_within_limits(h, frame_pose(r.frames, frame - 1), 1e-9));
}

TEST(Retarget, HeaderFrameTimeCanBeOverridden) {
  const BvhMotion m = read_bvh_file(kFixtures + "cgspeed_small.bvh");
  const CharacterModel& h = humanoid();
  RetargetOptions o;
  o.source_fps = 30.0;
  const Retargeted r = retarget(m, bind_joint_map(recognise_joint_map(m), m, h), h, o);
  EXPECT_EQ(r.frames.fps, 30.0);
}

TEST(Resample, InterpolatesAndKeepsTheInterval) {
  const CharacterModel& h = humanoid();
  SampledFrames f = fixtures::rest_frames(h, 11, 10.0);
  for (int i = 0; i < 11; ++i) {
    f.root[i] = Vec3(0.1 * i, 1.0, 0.0);
    f.rotations[size_t(i) * h.bodypart_count() + kLShin] = Vec3(0.1 * i, 0, 0);
  }
  const SampledFrames r = resample(h, f, 25.0);
  EXPECT_EQ(r.frame_count, 26);
  EXPECT_NEAR(r.root[5].x, 0.2, 1e-12);  // t = 0.2 s
  EXPECT_NEAR(r.rotations[size_t(5) * h.bodypart_count() + kLShin].x, 0.2, 1e-12);
  EXPECT_EQ(error_of([&] { resample(h, f, 0.0); }),
            "frame rate must be between 0 and 10000 fps, got 0.000000");
}

TEST(Footsteps, DetectsPlantsStrikesAndLiftOff) {
  // Left foot: heel down at frames 10..30, ball down at 14..40, moving fast otherwise.
  std::array<std::vector<Vec3>, 2> heel, ball;
  for (int s = 0; s < 2; ++s) {
    for (int f = 0; f < 60; ++f) {
      const bool hdown = s == 0 && f >= 10 && f <= 30, bdown = s == 0 && f >= 14 && f <= 40;
      heel[s].push_back(hdown ? Vec3(0, 0.02, 0) : Vec3(0.1 * f, 0.2, 0));
      ball[s].push_back(bdown ? Vec3(0, 0.01, 0.2) : Vec3(0.1 * f, 0.2, 0.2));
    }
  }
  const std::vector<FootPlant> steps =
      detect_footsteps(heel, ball, {0.0, 0.0}, {0.0, 0.0}, 30.0, 1.0);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].foot, 0);
  EXPECT_EQ(steps[0].first_frame, 11);  // frame 10's central difference still sees the swing
  EXPECT_EQ(steps[0].last_frame, 39);
  EXPECT_NEAR(steps[0].heel_strike, 1.0 + 11 / 30.0, 1e-12);
  EXPECT_NEAR(steps[0].toe_strike, 1.0 + 15 / 30.0, 1e-12);
  EXPECT_NEAR(steps[0].lift_off, 1.0 + 39 / 30.0, 1e-12);
  const std::vector<char> planted = planted_frames(steps, 0, 60);
  EXPECT_EQ(planted[20], 1);
  EXPECT_EQ(planted[45], 0);
}

TEST(Footsteps, StyleLinesPairEachLiftOffWithTheNextStrikes) {
  // Left: planted 0..9, then 20..29 (heel first), then 40..59 to the end. Right: in the air
  // until 5, planted 5..14 and never again. 30 fps from t = 0.
  const CharacterModel& h = humanoid();
  SampledFrames frames;
  frames.fps = 30.0;
  frames.frame_count = 60;
  const std::vector<FootPlant> steps = {{0, 0, 9, 0.0, 0.0, 0.3},
                                        {1, 5, 14, 5 / 30.0, 6 / 30.0, 14 / 30.0},
                                        {0, 20, 29, 20 / 30.0, 22 / 30.0, 29 / 30.0},
                                        {0, 40, 59, 40 / 30.0, 40 / 30.0, 59 / 30.0}};
  EXPECT_EQ(format_style_footsteps(h, style_footsteps(h, steps, frames)),
            "footstep L_Foot lift-off 0.3000 heel-strike 0.6667 toe-strike 0.7333\n"
            "footstep L_Foot lift-off 0.9667 heel-strike 1.3333 toe-strike 1.3333\n"
            "footstep R_Foot lift-off none heel-strike 0.1667 toe-strike 0.2000\n"
            "footstep R_Foot lift-off 0.4667 heel-strike none toe-strike none\n");
  const std::vector<Footstep> throughout =
      style_footsteps(h, {{0, 0, 59, 0.0, 0.0, 59 / 30.0}}, frames);
  ASSERT_EQ(throughout.size(), 1u);
  EXPECT_EQ(throughout[0], (Footstep{kLFoot, std::nullopt, 0.0, 0.0}));
  EXPECT_TRUE(style_footsteps(h, {}, frames).empty());
}

TEST(Footsteps, StyleFootstepsFollowEachOtherStrictly) {
  // A ball that only touches on the plant's last frame: its toe-strike moves to the frame
  // before the lift-off, so the next footstep (that lift-off) starts after it. A one-frame
  // plant (frame 30) is left out. Frames from t = 2 s: style times count from frame 0.
  const CharacterModel& h = humanoid();
  SampledFrames frames;
  frames.fps = 10.0;
  frames.start = 2.0;
  frames.frame_count = 50;
  const std::vector<FootPlant> steps = {{1, 10, 14, 3.0, 3.4, 3.4}, {1, 30, 30, 5.0, 5.0, 5.0}};
  const std::vector<Footstep> s = style_footsteps(h, steps, frames);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], (Footstep{kRFoot, std::nullopt, 1.0, 1.3}));
  EXPECT_EQ(s[1], (Footstep{kRFoot, 1.4, std::nullopt, std::nullopt}));
  Style style = imported_style(
      h,
      [&] {
        SampledFrames f = frames;
        f.groups = h.all_groups();
        f.root.assign(50, Vec3(0, 1, 0));
        f.rotations.assign(50 * size_t(h.bodypart_count()), Vec3(0.0));
        return f;
      }(),
      steps, "take");
  EXPECT_TRUE(validate_style(style, h).empty());
}

TEST(Footsteps, RestPoseStandsOnTheFloor) {
  const CharacterModel& h = humanoid();
  std::vector<Transform> w(h.bodypart_count());
  world_transforms(h, h.rest_pose(), w);
  EXPECT_NEAR(foot_lowest_point(h, w, 0), 0.0, 1e-12);  // the Foot box's sole
  EXPECT_NEAR(lowest_point(h.bodypart(kLToes), w[kLToes]), 0.005, 1e-12);
  EXPECT_NEAR(lowest_point(h.bodypart(kHead), w[kHead]), 1.62 + 0.09 - 0.115, 1e-12);
}

TEST(BvhWriter, EulerAnglesReproduceTheRotation) {
  for (const Vec3 v : {Vec3(0.3, -1.2, 2.0), Vec3(kPi / 2, 0.4, 0.1), Vec3(-kPi / 2, 0.0, 1.0),
                       Vec3(0.0, 3.0, 0.0)}) {
    const Quat q = axis_angle(Vec3(0, 0, 1), v.z) * axis_angle(Vec3(1, 0, 0), v.x) *
                   axis_angle(Vec3(0, 1, 0), v.y);
    const Vec3 e = euler_zxy(q);
    const Quat back = axis_angle(Vec3(0, 0, 1), e.z) * axis_angle(Vec3(1, 0, 0), e.x) *
                      axis_angle(Vec3(0, 1, 0), e.y);
    EXPECT_LT(angle_between(q, back), 1e-7);
  }
}

// A forearm bending through 90 degrees: each frame's channels nearest the last frame's (the
// principal solution flips z and y by 180 there: "0 88.4 0" then "-180 89.3 -180").
TEST(BvhWriter, ChannelsStayContinuousWhereABendPasses90Degrees) {
  const CharacterModel& h = humanoid();
  const int n = h.bodypart_count(), frames = 41;
  SampledFrames f = fixtures::rest_frames(h, frames, 30.0);
  for (int i = 0; i < frames; ++i) {
    const Quat bend = axis_angle(Vec3(1, 0, 0), -(70.0 + i) * kDegToRad) *
                      axis_angle(Vec3(0, 1, 0), 5.0 * kDegToRad);
    f.rotations[size_t(i) * n + kLForearm] = quat_log(bend);
    // The root spinning past 180 degrees keeps counting too.
    f.rotations[size_t(i) * n + kWaist] = Vec3(0.0, (150.0 + 2.0 * i) * kDegToRad, 0.0);
  }
  const std::string text = format_bvh(h, f);
  const BvhMotion m = parse_bvh(text, "bend.bvh");
  double worst_step = 0.0;
  for (int i = 1; i < frames; ++i)
    for (int c = 3; c < m.channel_count; ++c)
      worst_step = std::max(worst_step, std::abs(m.frame(i)[c] - m.frame(i - 1)[c]));
  // One frame a degree apart; at 90 degrees (gimbal lock) the twist moves between z and y.
  EXPECT_LT(worst_step, 10.0);
  // The same rotations come back.
  const int forearm = m.find_joint("L_Forearm");
  for (int i = 0; i < frames; ++i) {
    const Quat want = quat_exp(f.rotations[size_t(i) * n + kLForearm]);
    EXPECT_LT(angle_between(bvh_local_rotation(m, forearm, i), want), 1e-7) << i;
  }
  // Without a previous frame, the principal solution: x within [-90, 90].
  const Vec3 e = euler_zxy(axis_angle(Vec3(1, 0, 0), -100.0 * kDegToRad));
  EXPECT_GE(e.x, -kPi / 2);
  const Vec3 near = euler_zxy_near(axis_angle(Vec3(1, 0, 0), -100.0 * kDegToRad),
                                   Vec3(-99.0 * kDegToRad, 0.0, 0.0));
  EXPECT_NEAR(near.x * kRadToDeg, -100.0, 1e-9);
  EXPECT_NEAR(near.y, 0.0, 1e-9);
  EXPECT_NEAR(near.z, 0.0, 1e-9);
}

TEST(BvhWriter, RoundTripThroughOurOwnHierarchy) {
  const CharacterModel& h = humanoid();
  const ImportedMotion a = import_bvh(read_bvh_file(kFixtures + "cgspeed_small.bvh"), h);
  const std::string text = format_bvh(h, a.frames);
  const BvhMotion written = parse_bvh(text, "ours.bvh");
  EXPECT_EQ(written.joints.size(), 21u + 5u);  // + End Sites at Head, both Hands and Toes
  EXPECT_EQ(recognise_joint_map(written).name, "shaker");
  const ImportedMotion b = import_bvh(written, h);
  ASSERT_EQ(b.frames.frame_count, a.frames.frame_count);
  EXPECT_NEAR(b.report.metres_per_unit, 1.0, 1e-12);
  for (int f = 0; f < a.frames.frame_count; ++f) {
    const Pose pa = frame_pose(a.frames, f), pb = frame_pose(b.frames, f);
    for (int j = 0; j < h.bodypart_count(); ++j)
      EXPECT_LT(angle_between(pa.rotations[j], pb.rotations[j]) * kRadToDeg, 0.01);
    EXPECT_LT(glm::length(pa.root - pb.root), 1e-5);
  }
}

TEST(BvhWriter, KeepsTheFramesToTheNanometre) {
  // At a micrometre a still foot's sub-millimetre steps read back pop ratios 3e-3 off the frames'.
  const CharacterModel& h = humanoid();
  const int n = h.bodypart_count(), frames = 5;
  SampledFrames f = fixtures::rest_frames(h, frames, 120.0);
  for (int i = 0; i < frames; ++i) {
    f.root[i] = Vec3(0.1234567891234 + 3.3e-7 * i, 0.9876543219876, -0.4444444444444);
    f.rotations[size_t(i) * n + kLForearm] = Vec3(-0.7123456789123 + 4.4e-9 * i, 0.05, 0.0);
  }
  const BvhMotion m = parse_bvh(format_bvh(h, f), "fine.bvh");
  const int forearm = m.find_joint("L_Forearm");
  for (int i = 0; i < frames; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.frame(i)[k], f.root[i][k], 6e-10) << i << k;
    const Quat want = quat_exp(f.rotations[size_t(i) * n + kLForearm]);
    EXPECT_LT(angle_between(bvh_local_rotation(m, forearm, i), want), 5e-10) << i;
  }
}

TEST(BvhWriter, RejectsFramesOfAnotherCharacter) {
  SampledFrames f;
  f.frame_count = 1;
  f.root.resize(1);
  f.rotations.resize(3);
  EXPECT_EQ(error_of([&] { format_bvh(humanoid(), f); }),
            "BVH export: the frames do not match character 'humanoid'");
}

}  // namespace
}  // namespace shaker

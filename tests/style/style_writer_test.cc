// The writer prints what the parser reads: parse(write(s)) == s, for the shipped style and for a
// sampled base motion built in code the way an importer builds one.
#include "style/style_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "clip/keyframed_primitive.h"
#include "style/base_motion_clip.h"
#include "style/style_validator.h"
#include "style_test_util.h"

namespace shaker {
namespace {

const std::string kCheckWatch = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";

TEST(StyleWriter, ShippedStyleRoundTrips) {
  const Style s = load_style(kCheckWatch, humanoid());
  const std::string text = write_style(s, humanoid());
  const Style back = parse_style(text, "written.style", humanoid());
  EXPECT_EQ(back, s);
  EXPECT_EQ(write_style(back, humanoid()), text);
  // Spot-check that the text carries the values, not just the same structure.
  EXPECT_NE(text.find("    L_Bicep -46 -34 18\n"), std::string::npos);
  EXPECT_NE(text.find("  key-times start 0 raise 0.8 look 1.1 lower 2.3 end 3\n"),
            std::string::npos);
  EXPECT_NE(text.find("  footstep L_Foot lift-off none heel-strike 0 toe-strike 0\n"),
            std::string::npos);
}

// A style as an importer builds it: sampled frames recorded from poses, with footsteps.
Style imported_style() {
  const CharacterModel& h = humanoid();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  c.root.times = {0.0, 1.0};
  c.root.values = {Vec3(0, 0.98, 0), Vec3(0.1, 0.97, 0.35)};
  c.rotations[kLThigh] = {{0.0, 0.5, 1.0},
                          {identity_quat(), quat_exp(Vec3(-0.5, 0, 0.05)), identity_quat()}};
  c.rotations[kLShin] = {{0.0, 0.5, 1.0},
                         {identity_quat(), axis_angle(Vec3(1, 0, 0), 0.9), identity_quat()}};
  c.rotations[kRBicep] = {{0.0, 1.0}, {identity_quat(), quat_exp(Vec3(0.2, 0.3, -0.4))}};
  const KeyframedPrimitive clip(h, c);
  BaseMotion b;
  b.name = "step";
  b.fps = 30;
  b.handedness = Handedness::kRight;
  b.sampled.channels = all_channels(h);
  Pose p = h.rest_pose();
  for (int f = 0; f <= 30; ++f) {
    clip.pose(f / 30.0, p);
    b.sampled.frames.push_back(frame_from_pose(h, p, b.sampled.channels));
  }
  b.key_times = {{"start", 0.0}, {"plant", 2.0 / 3.0}, {"end", 1.0}};
  b.footsteps.push_back({kLFoot, 0.1, 2.0 / 3.0, std::nullopt});
  b.footsteps.push_back({kRFoot, std::nullopt, 0.0, 0.0});
  b.annotations.push_back({"reach", -1, {0.25, 1.5, 1.0 / 3.0}});
  b.annotations.push_back({"weight", -1, {0.7}});
  b.annotations.push_back({"grip", kRHand, {0, -0.08, 0}});
  Style s;
  s.name = "imported";
  s.motion_model = "shuffle";
  s.transition.duration = TransitionDuration::kFastAsPossible;
  s.transition.exit = 1.5;
  s.defaults.push_back({"lean", {1e-7}, ""});
  s.defaults.push_back({"side", {}, "left"});
  Invariant inv;
  inv.name = "hand-on-hip";
  inv.kind = InvariantKind::kPosition;
  inv.handle = {"", kLHand, Vec3(0, -0.08, 0)};
  inv.target = BodyPoint{"", kWaist, Vec3(0.17, 0.0, 0.02)};
  inv.from = 0.0;
  inv.to = 2.0;
  s.invariants.push_back(inv);
  s.base_motions.push_back(std::move(b));
  return s;
}

TEST(StyleWriter, SampledFramesWithFootstepsRoundTripExactly) {
  const Style s = imported_style();
  ASSERT_TRUE(validate_style(s, humanoid()).empty()) << validate_style(s, humanoid())[0].what();
  const std::string text = write_style(s, humanoid());
  EXPECT_EQ(parse_style(text, "imported.style", humanoid()), s);
  EXPECT_NE(text.find("  footstep L_Foot lift-off 0.1 heel-strike 0.6666666666666666 toe-strike "
                      "none\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    channels Waist Abdomen Chest Neck Head"), std::string::npos);
  EXPECT_NE(text.find("  annotation grip R_Hand 0 -0.08 0\n"), std::string::npos);
}

TEST(StyleWriter, SaveWritesAFileThatLoadsBack) {
  const Style s = imported_style();
  const std::string path = SHAKER_BINARY_DIR "/style_writer_test.style";
  save_style(path, s, humanoid());
  EXPECT_EQ(load_style(path, humanoid()), s);
  std::remove(path.c_str());
}

TEST(StyleWriter, RefusesInvalidStyles) {
  Style s = imported_style();
  s.base_motions[0].sampled.frames[3][size_t(humanoid().first_dof(kLShin))] =
      -20;  // knee bent forwards
  try {
    write_style(s, humanoid());
    FAIL() << "an out-of-limit style was written";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "style 'imported': base motion 'step', frame 4: expected L_Shin's x within [0, "
              "150] degrees, found -20");
  }
  s = imported_style();
  s.base_motions[0].name = "two words";
  EXPECT_THROW(write_style(s, humanoid()), Error);
}

TEST(StyleWriter, ACommentGoesFirstAsHashLinesAndIsSkippedOnReading) {
  const Style s = parse_style(testing::join(testing::small_style()), "t.style", humanoid());
  const std::string plain = write_style(s, humanoid());
  const std::string text = write_style(s, humanoid(), "From a capture.\n\nAnnotate the key-times.");
  EXPECT_EQ(text, "# From a capture.\n#\n# Annotate the key-times.\n\n" + plain);
  EXPECT_EQ(parse_style(text, "c.style", humanoid()), s);
  EXPECT_EQ(write_style(s, humanoid(), ""), plain);
}

}  // namespace
}  // namespace shaker

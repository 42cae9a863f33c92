// The validator's motion-model hook and its findings on styles built in code.
#include "style/style_validator.h"

#include <gtest/gtest.h>

#include "style_test_util.h"

namespace shaker {
namespace {

const std::string kCheckWatch = SHAKER_SOURCE_DIR "/styles/check-watch/default.style";

MotionModelRequirements check_watch_requirements() {
  MotionModelRequirements r;
  r.motion_model = "check-watch";
  r.key_times = {"start", "raise", "look", "lower", "end"};
  r.base_motions = {"check"};
  r.annotations = {{"watch", AnnotationShape::kPoint}};
  r.handedness = true;
  return r;
}

std::vector<std::string> messages(const std::vector<Error>& errors) {
  std::vector<std::string> m;
  for (const Error& e : errors) m.push_back(e.what());
  return m;
}

TEST(StyleValidator, ShippedStyleMeetsItsMotionModelsRequirements) {
  const ParsedStyle p = load_style_located(kCheckWatch, humanoid());
  const MotionModelRequirements r = check_watch_requirements();
  EXPECT_EQ(messages(validate_style(p.style, humanoid(), &r, &p.where)),
            std::vector<std::string>());
}

TEST(StyleValidator, MotionModelRequirementsReportEveryMismatchWithItsLocation) {
  auto t = testing::small_style();
  t[1] = "motion-model check-watch";
  t[5] = "  key-times start 0 raise 0.5 loko 1";
  const ParsedStyle p = parse_style_located(testing::join(t), "t.style", humanoid());
  const MotionModelRequirements r = check_watch_requirements();
  EXPECT_EQ(messages(validate_style(p.style, humanoid(), &r, &p.where)),
            (std::vector<std::string>{
                "t.style:1:1: expected base motion 'check' (check-watch needs it), found none",
                "t.style:4:13: expected a 'handedness left' or 'handedness right' line "
                "(check-watch needs it), found none",
                "t.style:4:13: expected annotation 'watch' as a point (a bodypart and 3 numbers) "
                "(check-watch needs it), found none",
                "t.style:6:31: expected key-time 'look' (check-watch key-times: start raise look "
                "lower end), found 'loko', did you mean 'look'?",
            }));
  t[1] = "motion-model wave";
  const ParsedStyle q = parse_style_located(testing::join(t), "t.style", humanoid());
  EXPECT_EQ(
      messages(validate_style(q.style, humanoid(), &r, &q.where)),
      std::vector<std::string>{"t.style:2:14: expected motion model 'check-watch', found 'wave'"});
}

TEST(StyleValidator, RegistryHoldsWhatMotionModelsRegister) {
  EXPECT_FALSE(find_motion_model_requirements("validator-test-model"));
  MotionModelRequirements r = check_watch_requirements();
  r.motion_model = "validator-test-model";
  register_motion_model_requirements(r);
  const auto found = find_motion_model_requirements("validator-test-model");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->key_times.size(), 5u);
  EXPECT_EQ(found->annotations.at(0).name, "watch");
  r.key_times = {"start", "end"};
  register_motion_model_requirements(r);  // replaces
  EXPECT_EQ(find_motion_model_requirements("validator-test-model")->key_times.size(), 2u);
}

TEST(StyleValidator, StylesBuiltInCodeAreNamedByPath) {
  Style s = load_style(kCheckWatch, humanoid());
  EXPECT_TRUE(validate_style(s, humanoid()).empty());
  s.base_motions[0].keys[2].joints[4].dofs = {-46, -34, 200};  // L_Bicep at 'raise'
  s.base_motions[0].key_times[3].seconds = 1.0;                // 'lower' before 'look'
  s.invariants[0].to = 7;
  s.character = "robot";
  EXPECT_EQ(messages(validate_style(s, humanoid())),
            (std::vector<std::string>{
                "style 'default': expected character class 'humanoid', found 'robot'",
                "style 'default': invariant 'gaze-on-watch': expected the end in canonical time "
                "after 2 and at most 4, found 7",
                "style 'default': base motion 'check', key 3: expected L_Bicep's swing (sx, sz) "
                "inside its elliptical limit (sx [-170, 60] degrees, sz [-30, 170] degrees), "
                "found (-34, 200), 1.19335 times the limit",
                "style 'default': base motion 'check': expected key-time 'lower' after 'look' "
                "(1.1 s), found 1 s",
            }));
  EXPECT_THROW(check_style(s, humanoid()), Error);
}

}  // namespace
}  // namespace shaker

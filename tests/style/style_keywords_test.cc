// The keyword tables of style_keywords.h and the parser's per-block tables: every word reads as
// its value and is written back the same, a line a block allows once is reported with where the
// first one is, in every block, and unknown words list the table in order.
#include "style/style_keywords.h"

#include <gtest/gtest.h>

#include "style/style_writer.h"
#include "style_test_util.h"

namespace shaker {
namespace {

using testing::parse_error;
using testing::small_style;
using testing::with;

Style parse(const std::vector<std::string>& lines) {
  return parse_style(testing::join(lines), "t.style", humanoid());
}

TEST(StyleKeywords, EveryValueWordReadsAsItsValueAndWritesBack) {
  for (const Keyword<Handedness>& k : kHandednessWords) {
    const Style s = parse(with(small_style(), 5, {std::string("  handedness ") + k.word}));
    EXPECT_EQ(s.base_motions[0].handedness, k.value) << k.word;
    EXPECT_STREQ(handedness_name(k.value), k.word);
  }
  for (const Keyword<TransitionDuration>& k : kTransitionDurationWords) {
    const Style s =
        parse(with(small_style(), 3, {"transition", std::string("  duration ") + k.word, "end"}));
    EXPECT_EQ(s.transition.duration, k.value) << k.word;
    EXPECT_NE(write_style(s, humanoid()).find(std::string("\n  duration ") + k.word + "\n"),
              std::string::npos);
  }
  for (const Keyword<TransitionGeometry>& k : kTransitionGeometryWords) {
    const std::string line = std::string("  geometry ") + k.word +
                             (k.value == TransitionGeometry::kWarpNamed ? " Left_Arm" : "");
    const Style s = parse(with(small_style(), 3, {"transition", line, "end"}));
    EXPECT_EQ(s.transition.geometry, k.value) << k.word;
    EXPECT_NE(write_style(s, humanoid()).find("\n" + line + "\n"), std::string::npos) << k.word;
  }
  for (const Keyword<TransitionResolve>& k : kTransitionResolveWords) {
    const Style s =
        parse(with(small_style(), 3, {"transition", std::string("  resolve ") + k.word, "end"}));
    EXPECT_EQ(s.transition.resolve, k.value) << k.word;
    EXPECT_STREQ(transition_resolve_name(k.value), k.word);
    EXPECT_NE(write_style(s, humanoid()).find(std::string("\n  resolve ") + k.word + "\n"),
              std::string::npos);
  }
  for (const Keyword<InvariantKind>& k : kInvariantKindWords) {
    const Style s =
        parse(with(small_style(), 3,
                   {"invariant i", std::string("  kind ") + k.word, "  handle Head.eyes",
                    "  target L_Hand.palm", "  during 0 1", "end"}));
    EXPECT_EQ(s.invariants[0].kind, k.value) << k.word;
    EXPECT_STREQ(invariant_kind_name(k.value), k.word);
  }
  EXPECT_STREQ(transition_duration_name(TransitionDuration::kUnspecified), "unspecified");
  EXPECT_STREQ(transition_geometry_name(TransitionGeometry::kUnspecified), "unspecified");
  EXPECT_STREQ(transition_resolve_name(TransitionResolve::kUnspecified), "unspecified");
}

TEST(StyleKeywords, WarpNamedListsItsGroupsAndOnlyItHasAny) {
  const Style s =
      parse(with(small_style(), 3, {"transition", "  geometry warp-named Left_Arm Torso", "end"}));
  EXPECT_EQ(s.transition.warp_groups, (std::vector<std::string>{"Left_Arm", "Torso"}));
  EXPECT_EQ(parse_error(with(small_style(), 3, {"transition", "  geometry warp-named", "end"})),
            "t.style:5:22: expected the bodypart-groups 'warp-named' warps, found end of line");
  EXPECT_EQ(parse_error(with(small_style(), 3, {"transition", "  geometry warp Torso", "end"})),
            "t.style:5:17: expected end of line after the geometry value, found 'Torso'");
  EXPECT_EQ(
      parse_error(with(small_style(), 3, {"transition", "  geometry warp-named Left_Am", "end"})),
      "t.style:5:23: expected a bodypart-group of humanoid, found 'Left_Am', did you mean "
      "'Left_Arm'?");
}

TEST(StyleKeywords, FootstepEventsAndTransitionTimesReadIntoTheirFields) {
  const Style s = parse(with(with(small_style(), 12,
                                  {"  footstep L_Foot toe-strike 0.9 lift-off 0.2 heel-strike "
                                   "none"}),
                             3, {"transition", "  exit 1.5", "  enter 0.5", "end"}));
  const Footstep& f = s.base_motions[0].footsteps[0];
  EXPECT_EQ(f.lift_off, 0.2);
  EXPECT_EQ(f.heel_strike, std::nullopt);
  EXPECT_EQ(f.toe_strike, 0.9);
  EXPECT_EQ(s.transition.enter, 0.5);
  EXPECT_EQ(s.transition.exit, 1.5);
  // The writer gives the events, and the times, in the tables' order.
  const std::string text = write_style(s, humanoid());
  EXPECT_NE(text.find("  footstep L_Foot lift-off 0.2 heel-strike none toe-strike 0.9\n"),
            std::string::npos);
  EXPECT_NE(text.find("  enter 0.5\n  exit 1.5\n"), std::string::npos);
  // Their locations: the footstep's event times, the transition's values.
  const ParsedStyle p = parse_style_located(
      testing::join(with(small_style(), 12, {"  footstep L_Foot toe-strike 0.9 lift-off 0.2"})),
      "t.style", humanoid());
  const FootstepLocations& at = p.where.base_motions[0].footsteps[0];
  EXPECT_EQ(at.foot.line, 13);
  EXPECT_EQ(at.foot.column, 12);
  EXPECT_EQ(at.toe_strike.column, 30);
  EXPECT_EQ(at.lift_off.column, 43);
  EXPECT_EQ(at.heel_strike.line, 0);
}

TEST(StyleKeywords, LinesGivenOnceAreReportedWithTheFirstInEveryBlock) {
  struct Case {
    std::vector<std::string> lines;
    std::string error;
  };
  const std::vector<Case> cases = {
      {with(small_style(), 2, {"motion-model again"}),
       "t.style:3:1: expected a single 'motion-model' line, found 'motion-model' (the first is at "
       "line 2)"},
      {with(small_style(), 3, {"character humanoid"}),
       "t.style:4:1: expected a single 'character' line, found 'character' (the first is at line "
       "3)"},
      {with(small_style(), 3, {"transition", "end", "transition", "end"}),
       "t.style:6:1: expected a single 'transition' line, found 'transition' (the first is at "
       "line 4)"},
      {with(small_style(), 3, {"defaults", "end", "defaults", "end"}),
       "t.style:6:1: expected a single 'defaults' line, found 'defaults' (the first is at line "
       "4)"},
      {with(small_style(), 3, {"transition", "  enter 1", "  exit 1", "  enter 0", "end"}),
       "t.style:7:3: expected a single 'enter' line, found 'enter' (the first is at line 5)"},
      {with(small_style(), 3, {"transition", "  geometry blend", "  geometry blend", "end"}),
       "t.style:6:3: expected a single 'geometry' line, found 'geometry' (the first is at line "
       "5)"},
      {with(small_style(), 3,
            {"invariant i", "  kind aim", "  handle Head.eyes", "  handle Head.eyes", "end"}),
       "t.style:7:3: expected a single 'handle' line, found 'handle' (the first is at line 6)"},
      {with(small_style(), 6, {"  key-times a 0 b 1"}),
       "t.style:7:3: expected a single 'key-times' line, found 'key-times' (the first is at line "
       "6)"},
      {with(small_style(), 5, {"  handedness left", "  handedness left"}),
       "t.style:7:3: expected a single 'handedness' line, found 'handedness' (the first is at "
       "line 6)"},
      // Keys and frames: the last key is named.
      {with(small_style(), 12, {"  frames", "  end"}),
       "t.style:13:3: expected no 'frames' in a base motion given as keys, found 'frames' (a key "
       "is at line 10)"},
      {with(small_style(), 6, {"  frames", "  end"}),
       "t.style:9:3: expected no 'key' in a base motion given as frames, found 'key' ('frames' is "
       "at line 7)"},
  };
  for (const Case& c : cases) EXPECT_EQ(parse_error(c.lines), c.error);
}

TEST(StyleKeywords, UnknownWordsListTheTableInOrder) {
  EXPECT_EQ(parse_error(with(small_style(), 3, {"transition", "  geometry pose", "end"})),
            "t.style:5:12: expected a geometry method (blend, pose-to-pose, warp, best, "
            "warp-named), found 'pose'");
  EXPECT_EQ(parse_error(with(small_style(), 5, {"  handedness lft"})),
            "t.style:6:14: expected a handedness (none, left, right), found 'lft', did you mean "
            "'left'?");
  EXPECT_EQ(parse_error(with(small_style(), 12, {"  footstep L_Foot lift-of 0"})),
            "t.style:13:19: expected a footstep event (lift-off, heel-strike, toe-strike), found "
            "'lift-of', did you mean 'lift-off'?");
  EXPECT_EQ(parse_error(with(small_style(), 3, {"transition", "  entr 1", "end"})),
            "t.style:5:3: expected a transition key (duration, geometry, resolve, enter, exit, "
            "end), found 'entr', did you mean 'enter'?");
  // Past the end of a line there is nothing to suggest from.
  EXPECT_EQ(parse_error(with(small_style(), 5, {"  handedness"})),
            "t.style:6:13: expected a handedness (none, left, right), found end of line");
}

}  // namespace
}  // namespace shaker

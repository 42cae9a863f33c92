// `shaker act`, `shaker describe`, `shaker list` as a user runs them.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <utility>

#include "cli_files.h"
#include "run_command.h"

namespace shaker::test {
namespace {

const std::regex kActLine(
    "act: model=check-watch style=default frames=(\\d+) goal_error_mm=none "
    "goal_error_deg=\\d+\\.\\d+ skate_mm=\\d+\\.\\d+ skate_p95_mm=\\d+\\.\\d+ "
    "penetration_mm=\\d+\\.\\d+ float_mm=\\d+\\.\\d+ limit_violations=0 pop_ratio=\\d+\\.\\d+ "
    "com_outside_frames=0 jerk_p95=\\d+\\.\\d+ from_s=0\\.000 to_s=\\d+\\.\\d{3}\n"
    "script: actions=1 frames=\\1 goal_error_mm=none goal_error_deg=\\d+\\.\\d+ .* "
    "com_outside_frames=0 jerk_p95=\\d+\\.\\d+\n");

TEST(ActCommand, PrintsTheActionsLineAndTheScriptsLine) {
  const CommandResult r = run_shaker("act check-watch hand=right hold-duration=0.8");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_match(r.out, kActLine)) << r.out;
}

TEST(ActCommand, WritesTheRunLayoutWithIdenticalBytesTwice) {
  const std::string a = scratch_folder("act", "twice_a"), b = scratch_folder("act", "twice_b");
  const CommandResult ra = run_shaker("act check-watch --no-render --out " + a);
  const CommandResult rb = run_shaker("act check-watch --no-render --out " + b);
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  EXPECT_EQ(ra.out, rb.out);
  EXPECT_EQ(files_in(a), (std::vector<std::string>{"actor.bvh", "metrics.json"}));
  EXPECT_EQ(slurp(a + "/actor.bvh"), slurp(b + "/actor.bvh"));
  EXPECT_EQ(slurp(a + "/metrics.json"), slurp(b + "/metrics.json"));
  EXPECT_TRUE(has(slurp(a + "/actor.bvh"), "HIERARCHY\nROOT Waist"));
  EXPECT_TRUE(has(slurp(a + "/metrics.json"), "\"limit_violations\": 0"));
  // The layout shaker run writes (docs/scene-format.md), one actor.
  EXPECT_TRUE(has(slurp(a + "/metrics.json"), "\"scene\": \"act\",\n  \"fps\": 30.0000"));
  // The one --out rule: missing folders are made, without rendering too (issue 10).
  const std::string deep = a + "/new/folder";
  const CommandResult rc = run_shaker("act check-watch --no-render --out " + deep);
  ASSERT_EQ(rc.status, 0) << rc.err;
  EXPECT_EQ(files_in(deep), (std::vector<std::string>{"actor.bvh", "metrics.json"}));
}

// `and` layers the next action on the one before it (issue 15): one act: line per action, the
// layer's with its level and its transition's and resumption's seconds, the same bytes twice.
TEST(ActCommand, AndLayersTheNextActionOnTheOneBeforeIt) {
  const std::string a = scratch_folder("act", "layer_a"), b = scratch_folder("act", "layer_b");
  const std::string words =
      "act walk path=0,4 and check-watch start=goal:1.5 groups=Left_Arm,Head_Neck --no-render "
      "--out ";
  const CommandResult ra = run_shaker(words + a), rb = run_shaker(words + b);
  ASSERT_EQ(ra.status, 0) << ra.err;
  EXPECT_EQ(ra.out, rb.out);
  EXPECT_EQ(slurp(a + "/actor.bvh"), slurp(b + "/actor.bvh"));
  EXPECT_TRUE(std::regex_search(
      ra.out, std::regex("act: model=check-watch .* from_s=0\\.400 to_s=2\\.700 layer=1 level=1 "
                         "transition_s=1\\.100 resumption_s=0\\.\\d{3} under=1\n")))
      << ra.out;
  EXPECT_TRUE(has(ra.out, "script: actions=2 "));
  const CommandResult bad = run_shaker("act and check-watch");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "'and' must follow an action")) << bad.err;
  const CommandResult group = run_shaker("act walk and check-watch groups=Left_Leg:mix");
  EXPECT_NE(group.status, 0);
  EXPECT_TRUE(has(group.err, "expected replace|blend|differential, found 'mix'")) << group.err;
}

// A layer outlasting the walk it is layered on lies on the peer after it, and gives the peer its
// head over the peer's transition in (an upward resumption, script/layer_handback.h); `layer=`
// numbers the layered actions, a stream's too.
TEST(ActCommand, ALayerOutlastingItsActionLiesOnTheNextAndHandsItsGroupsBack) {
  const std::pair<const char*, const char*> cases[] = {
      {"walk path=0,2 and check-watch start=goal:1.2 groups=Left_Arm,Head_Neck,Torso:blend:0.5 "
       "then peer target=0,1.6,5",
       "act: model=check-watch .* layer=1 level=1 .* under=2 handback=2:Head_Neck:0\\.\\d{3}\n"},
      {"walk path=0,4 and check-watch start=0.3 groups=Left_Arm and-then reach "
       "target=0.45,1.1,2.6 look=false",
       "act: model=check-watch .* layer=1 level=1 .*\nact: model=reach .* layer=2 level=1 .* "
       "under=1\n"},
  };
  for (const auto& [words, lines] : cases) {
    const CommandResult r = run_shaker(std::string("act ") + words + " --no-render");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(lines))) << words << "\n" << r.out;
  }
}

TEST(ActCommand, TakesTweaksAndDescribeListsTheirKinds) {
  const CommandResult r = run_shaker(
      "act shrug tweak=key:1:1.5:R_Bicep:rotate=0,0,10 then peer target=1.5,1.6,2 "
      "tweak=nail:2:1..2:L_Hand.palm");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "script: actions=2 ")) << r.out;
  const CommandResult bad = run_shaker("act shrug tweak=kee:1:1.5:R_Bicep");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "tweak: unknown kind 'kee', did you mean 'key'?")) << bad.err;
  const CommandResult late = run_shaker("act shrug tweak=key:1:7:R_Bicep:rotate=0,0,5");
  EXPECT_NE(late.status, 0);
  EXPECT_TRUE(has(late.err, "canonical time 7 is outside action 1 ('shrug')'s 0..3")) << late.err;
  const CommandResult d = run_shaker("describe shrug");
  ASSERT_EQ(d.status, 0) << d.err;
  for (const char* kind :
       {"\n  key  action at target", "\n  nail  action at until target",
        "\n  time  action at until shift=S scale=K", "\n  warp  action at target"})
    EXPECT_TRUE(has(d.out, kind)) << kind << "\n" << d.out;
}

TEST(ActCommand, GltfAddsTheAnimatedSceneBesideTheBvh) {
  const std::string d = scratch_folder("act", "gltf"), again = scratch_folder("act", "gltf_again");
  const CommandResult r = run_shaker("act check-watch --no-render --gltf --out " + d);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run_shaker("act check-watch --no-render --gltf --out " + again).status, 0);
  EXPECT_EQ(slurp(d + "/scene.gltf"), slurp(again + "/scene.gltf"));
  EXPECT_EQ(slurp(d + "/scene.bin"), slurp(again + "/scene.bin"));
  EXPECT_EQ(files_in(d),
            (std::vector<std::string>{"actor.bvh", "metrics.json", "scene.bin", "scene.gltf"}));
  const std::string gltf = slurp(d + "/scene.gltf");
  EXPECT_TRUE(has(gltf, "{\"name\": \"actor.Waist\", \"mesh\": 0, \"translation\": [0, 1, 0]"));
  EXPECT_TRUE(has(gltf, "\"uri\": \"scene.bin\", \"byteLength\": " +
                            std::to_string(slurp(d + "/scene.bin").size()) + "}"));
  const CommandResult no_dir = run_shaker("act check-watch --gltf");
  EXPECT_NE(no_dir.status, 0);
  EXPECT_TRUE(has(no_dir.err, "--gltf writes DIR/scene.gltf: it needs --out DIR")) << no_dir.err;
}

TEST(ActCommand, RendersFramesThroughTheFrameWriter) {
  const std::string d = scratch_folder("act", "render");
  const CommandResult r = run_shaker("act check-watch --style impatient --out " + d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> files = files_in(d + "/wide");
  EXPECT_GT(files.size(), 30u);
  EXPECT_EQ(files.front(), "contact.png");
  EXPECT_EQ(files[1], "frame_000000.png");
  EXPECT_TRUE(has(r.out, "style=impatient"));
}

TEST(ActCommand, BadInputNamesWhatIsWrongAndWritesNothing) {
  const std::string d = scratch_folder("act", "bad");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"act chek-watch", "unknown motion model 'chek-watch', did you mean 'check-watch'?"},
      {"act check-watch hold=1", "has no parameter 'hold'"},
      {"act check-watch hand=rigth",
       "expected one of left|right, found 'rigth', did you mean 'right'?"},
      {"act check-watch hold-duration=soon",
       "parameter 'hold-duration': expected a duration in seconds"},
      {"act check-watch --style nosuch", "has no style 'nosuch'"},
      {"act check-watch --stlye impatient", "unknown option '--stlye', did you mean '--style'?"},
      {"act check-watch --out ''", "option --out needs a value, got an empty one"},
      {"act check-watch hand", "expected NAME=VALUE, 'then', 'and' or 'and-then', found 'hand'"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_shaker(c.args + " --out " + d);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_TRUE(has(r.err, c.message)) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_TRUE(files_in(d).empty());
}

TEST(ActCommand, RunsAScriptOfSeguedActions) {
  const CommandResult r = run_shaker(
      "act reach target=0.4,1.2,0.5 then check-watch hold-duration=0.6 then reach "
      "target=-0.3,1.1,0.4 transition-geometry=blend --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::regex line(
      "act: model=([a-z-]+) style=default frames=\\d+ goal_error_mm=[^ ]+ goal_error_deg=[^ ]+ .* "
      "com_outside_frames=\\d+ jerk_p95=\\d+\\.\\d+ from_s=(\\d+\\.\\d{3}) to_s=(\\d+\\.\\d{3})( "
      "transition_s=\\d+\\.\\d{3})?");
  std::vector<std::string> lines;
  for (size_t at = 0; at < r.out.size();) {
    const size_t nl = r.out.find('\n', at);
    lines.push_back(r.out.substr(at, nl - at));
    at = nl + 1;
  }
  ASSERT_EQ(lines.size(), 4u) << r.out;
  std::vector<std::string> models, from, to;
  for (size_t i = 0; i < 3; ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(lines[i], m, line)) << lines[i];
    models.push_back(m[1]);
    from.push_back(m[2]);
    to.push_back(m[3]);
    EXPECT_EQ(m[4].matched, i > 0) << lines[i];
  }
  EXPECT_EQ(models, (std::vector<std::string>{"reach", "check-watch", "reach"}));
  EXPECT_EQ(from[0], "0.000");
  EXPECT_EQ(from[1], to[0]);  // each span runs from the transition in to the transition out
  EXPECT_EQ(from[2], to[1]);
  EXPECT_TRUE(std::regex_match(lines[3], std::regex("script: actions=3 frames=\\d+ goal_error_mm="
                                                    "\\d+\\.\\d+ goal_error_deg=\\d+\\.\\d+ .*")))
      << lines[3];
}

TEST(ActCommand, BadScriptsNameWhatIsWrong) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"act reach then", "usage: shaker act MODEL"},
      {"act then reach", "'then' must follow an action"},
      {"act reach then check-watch start-facing=10",
       "parameter 'start-facing' of action 2 ('check-watch') is where its predecessor left the "
       "actor; only the first action of the chain, 'reach' (action 1), sets it"},
      {"act reach then check-watch transition-duraton=1",
       "has no parameter 'transition-duraton', did you mean 'transition-duration'?"},
      {"act reach then check-watch pause=1", "parameter 'pause': expected C:S"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_shaker(c.args + " --no-render");
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_TRUE(has(r.err, c.message)) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

TEST(ActCommand, ClampedValuesAreReported) {
  const CommandResult r = run_shaker("act check-watch hold-duration=30 --no-render");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.err,
                  "note: parameter 'hold-duration' = 30 is outside its legal range 0..10 s; "
                  "clamped to 10"))
      << r.err;
}

TEST(DescribeCommand, MatchesTheDeclarations) {
  const CommandResult r = run_shaker("describe check-watch");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(
      has(r.out, "key-times: start raise look lower end (achieve-goal look, release-goal lower)"));
  EXPECT_TRUE(has(
      r.out, "  hold-duration  duration (s)  range 0..10 s, outside: clamp  default 1.2 (style)"));
  EXPECT_TRUE(
      has(r.out, "  hand  enumeration  range left|right, outside: clamp  default left (model)"));
  EXPECT_TRUE(has(r.out, "  gaze  at look, within 2 deg"));
  EXPECT_TRUE(has(r.out, "styles: default impatient"));
  EXPECT_TRUE(has(r.out, "transition in: duration proportional, geometry best, resolve mean"));
  EXPECT_TRUE(has(r.out, "script parameters: transition-duration transition-geometry"));
  EXPECT_NE(run_shaker("describe nosuch").status, 0);
}

TEST(ListCommand, ListsModelsAndStyles) {
  const CommandResult r = run_shaker("list");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "check-watch: default impatient\n"));
  EXPECT_TRUE(has(r.out, "reach: default eager\n"));
}

TEST(ActCommand, WorksFromAnyDirectory) {
  // The styles are found through the source tree (or $SHAKER_DATA_DIR), not the working folder.
  const MergedResult r = run_shaker_merged("act check-watch --no-render", "cd / &&");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "act: model=check-watch")) << r.output;
  const MergedResult moved =
      run_shaker_merged("act check-watch --no-render", "cd / && SHAKER_DATA_DIR=/nonexistent");
  EXPECT_NE(moved.status, 0);
  EXPECT_TRUE(has(moved.output, "has no style 'default' (in /nonexistent/styles/check-watch)"))
      << moved.output;
}

// `and-then` continues the last layer's stream (issue 15): the reach segues from the layer's
// check-watch on the same groups, each with its act: line on the layer's level.
TEST(ActCommand, AndThenContinuesTheLayersStream) {
  const CommandResult r = run_shaker(
      "act walk path=0,4 and check-watch start=goal:1.5 groups=Left_Arm,Head_Neck and-then reach "
      "hand=left target=-0.3,1.2,0.5 --no-render");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("act: model=check-watch .* level=1 "))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("act: model=reach .* level=1 "))) << r.out;
  EXPECT_TRUE(has(r.out, "script: actions=3 ")) << r.out;
  const CommandResult first = run_shaker("act walk and-then reach");
  EXPECT_NE(first.status, 0);
  EXPECT_TRUE(has(first.err, "layer")) << first.err;
}

TEST(BenchLibrary, OneLinePerModelWithItsCostPerSecondOfMotion) {
  const CommandResult r = run_shaker("bench library check-watch");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(
      r.out, m,
      std::regex(
          "library: model=check-watch frames=(\\d+) ms=\\d+\\.\\d\\d ms_per_s=\\d+\\.\\d\\d\n")))
      << r.out;
  EXPECT_EQ(std::stoi(m[1]), 91);  // the default style's 3 s at 30 fps
  const CommandResult bad = run_shaker("bench library check-wacth");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "check-watch")) << bad.err;
}

TEST(BenchAct, OneReachFromParametersToFinalCut) {
  const CommandResult r = run_shaker("bench act");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(
      r.out, m, std::regex("act-bench: model=reach frames=(\\d+) ms=\\d+\\.\\d\\d\n")))
      << r.out;
  EXPECT_EQ(std::stoi(m[1]), 85);  // the default reach's 2.8 s at 30 fps
  const CommandResult two = run_shaker("bench act reach check-watch");
  EXPECT_NE(two.status, 0);
  EXPECT_TRUE(has(two.err, "usage: shaker bench act [MODEL]")) << two.err;
  const CommandResult bad = run_shaker("bench act reahc");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "did you mean 'reach'?")) << bad.err;
}

}  // namespace
}  // namespace shaker::test

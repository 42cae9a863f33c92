// `shaker run` as a user runs it: the files it writes, identical bytes twice (PNGs of a short
// render included), and the errors of bad scenes and options, with no output left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_files.h"
#include "run_command.h"

namespace shaker::test {
namespace {

const std::string kScenes = std::string(SHAKER_SOURCE_DIR) + "/scenes/";

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(RunCommand, TwiceGivesIdenticalBvhMetricsAndFrames) {
  const std::string a = scratch_folder("run", "twice_a"), b = scratch_folder("run", "twice_b");
  const std::string args = "run " + kScenes + "peer.toml --every 10 --size 320x180 --out ";
  const CommandResult ra = run_shaker(args + a), rb = run_shaker(args + b);
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  EXPECT_EQ(ra.out, rb.out);
  for (const std::string f : {"ann.bvh", "bob.bvh", "metrics.json", "wide/frame_000000.png",
                              "wide/frame_000010.png", "wide/contact.png"})
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
  EXPECT_TRUE(has(slurp(a + "/metrics.json"), "\"pairs\": [\n    {\"actors\": [\"ann\", \"bob\"]"));
  EXPECT_TRUE(has(ra.out, "actor: name=bob frames="));
  EXPECT_TRUE(has(ra.out, "  action: id=look model=peer style=stealthy"));
}

TEST(RunCommand, WritesHandlesAndRecordsOverrides) {
  const std::string d = scratch_folder("run", "handles");
  const CommandResult r = run_shaker("run " + kScenes +
                                     "reach.toml --no-render --export-handles "
                                     "--set actor.reach.hold-duration=2 --out " +
                                     d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files_in(d), (std::vector<std::string>{"actor.bvh", "actor.handles.csv", "events.jsonl",
                                                   "metrics.json"}));
  EXPECT_EQ(slurp(d + "/events.jsonl"), "");  // no rigid bodies, no events
  const std::string csv = slurp(d + "/actor.handles.csv");
  EXPECT_EQ(csv.substr(0, 47), "time,L_Foot.ball.x,L_Foot.ball.y,L_Foot.ball.z,");
  EXPECT_TRUE(has(slurp(d + "/metrics.json"), "\"overrides\": [\"actor.reach.hold-duration=2\"]"));
}

// The physics world under `shaker run` (issue 14): the throw's ball is held from the start,
// released at the throw's release key-time, flies and lands; the log holds each in time order,
// and two runs write the same bytes.
TEST(RunCommand, AThrownBallIsReleasedFliesAndLandsInTheEventLog) {
  const std::string a = scratch_folder("run", "throw-a"), b = scratch_folder("run", "throw-b");
  for (const std::string& d : {a, b}) {
    const CommandResult r = run_shaker("run " + kScenes + "throw.toml --no-render --out " + d);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string log = slurp(a + "/events.jsonl");
  EXPECT_EQ(log, slurp(b + "/events.jsonl"));
  const size_t grasp = log.find(
      "{\"t\": 0, \"type\": \"grasp\", \"body\": \"ball\", \"actor\": "
      "\"actor\", \"bodypart\": \"R_Hand\"}");
  const size_t release = log.find("\"type\": \"release\", \"body\": \"ball\"");
  const size_t land = log.find("\"type\": \"contact-begin\", \"a\": \"ball\", \"b\": \"crate\"");
  ASSERT_NE(grasp, std::string::npos) << log;
  ASSERT_NE(release, std::string::npos) << log;
  ASSERT_NE(land, std::string::npos) << log;
  EXPECT_LT(grasp, release);
  EXPECT_LT(release, land);
  // Released at 0.95 s (the key-time midway between two frames); it lands over a second later
  // on the crate's top, within 10 cm of its centre (2, 0.5, 7.8), the throw's target.
  EXPECT_NE(log.find("{\"t\": 0.95, \"type\": \"release\""), std::string::npos) << log;
  const size_t line = log.rfind("{\"t\": ", land);
  const double t_land = std::stod(log.substr(line + 6));
  EXPECT_GT(t_land, 0.95 + 1.0) << log;
  const size_t point = log.find("\"point\": [", land) + 10;
  double x = 0.0, y = 0.0, z = 0.0;
  ASSERT_EQ(std::sscanf(log.c_str() + point, "%lf, %lf, %lf", &x, &y, &z), 3) << log;
  EXPECT_LT(std::hypot(x - 2.0, z - 7.8), 0.10) << log;
  EXPECT_NEAR(y, 0.5, 0.02) << log;
}

// balls-at-a-box through the loop: the triggers' and re-synthesis's lines in the log, the
// same bytes twice, metrics.json's sandbox keys, and the glTF animating the bodies.
TEST(RunCommand, TheSandboxLoopLogsItsTriggersAndAnimatesTheBodies) {
  const std::string a = scratch_folder("run", "box-a"), b = scratch_folder("run", "box-b");
  for (const std::string& d : {a, b}) {
    const CommandResult r =
        run_shaker("run " + kScenes + "balls-at-a-box.toml --no-render --gltf --out " + d);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string log = slurp(a + "/events.jsonl");
  EXPECT_EQ(log, slurp(b + "/events.jsonl"));
  EXPECT_EQ(slurp(a + "/scene.gltf"), slurp(b + "/scene.gltf"));
  EXPECT_TRUE(has(log,
                  "\"type\": \"trigger\", \"name\": \"take-ball1\", \"actions\": [{\"kind\": "
                  "\"grasp\", \"actor\": \"hero\", \"hand\": \"right\", \"body\": \"ball1\"}]}"))
      << log;
  const size_t dodge = log.find("\"name\": \"box-dodges\"");
  const size_t shake = log.find("\"name\": \"second-miss\"");
  ASSERT_NE(dodge, std::string::npos);
  ASSERT_NE(shake, std::string::npos);
  EXPECT_LT(dodge, shake);
  EXPECT_NE(log.find("\"name\": \"box-dodges\"", dodge + 1), std::string::npos);  // twice
  EXPECT_TRUE(has(log.substr(shake), "\"type\": \"resynthesis\", \"actor\": \"hero\", \"from\": "));
  const std::string metrics = slurp(a + "/metrics.json");
  EXPECT_TRUE(
      has(metrics, "\"grasps\": 2, \"throws\": [{\"id\": \"throw1\", \"target_error_mm\": "))
      << metrics;
  EXPECT_TRUE(has(metrics, "\"hits\": 0}")) << metrics;
  // The bodies fly: each of the three gets a translation channel beside the hero's root.
  const std::string gltf = slurp(a + "/scene.gltf");
  EXPECT_TRUE(has(gltf, "{\"name\": \"ball1\""));
  int translations = 0;
  for (size_t at = gltf.find("\"path\": \"translation\""); at != std::string::npos;
       at = gltf.find("\"path\": \"translation\"", at + 1))
    ++translations;
  EXPECT_EQ(translations, 4);
}

TEST(RunCommand, BadInputGetsAClearErrorAndLeavesNoOutput) {
  const std::string d = scratch_folder("run", "bad");
  const std::string bad = d + "/bad.toml";
  {
    std::ofstream f(bad);
    f << "version = 1\n[[actor]]\nname = \"a\"\n  [[actor.action]]\n  model = \"reach\"\n"
         "  hold-durration = 1\n";
  }
  const std::string out = d + "/out";
  CommandResult r = run_shaker("run " + bad + " --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, bad + ":6:3: motion model 'reach' has no parameter 'hold-durration', "
                               "did you mean 'hold-duration'?"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = run_shaker("run " + kScenes + "reach.toml --no-render --set actor.rech.hold-duration=2");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "no action 'rech', did you mean 'reach'?")) << r.err;
  r = run_shaker("run " + kScenes + "reach.toml --no-rendr");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "unknown option '--no-rendr', did you mean '--no-render'?")) << r.err;
  r = run_shaker("run " + d + "/missing.toml");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "missing.toml: cannot open the scene file (No such file or directory)"))
      << r.err;
  r = run_shaker("run " + kScenes);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, ": is a directory; expected a scene file")) << r.err;
  r = run_shaker("run " + kScenes + "reach.toml --gltf");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "need --out DIR")) << r.err;
}

// Issue 18's ground truth from the scene commands: a run's files beside its frames, naming the
// scene's entities (the thrown ball a rigid body, the crate a prop), and one frame's renamed
// after its PNG; the option's misuse refused before anything is written.
TEST(RunCommand, GroundTruthBesideTheFramesNamesTheScenesEntities) {
  const std::string d = scratch_folder("run", "truth");
  CommandResult r = run_shaker("run " + kScenes + "throw.toml --out " + d +
                               " --ground-truth --every 20 --size 160x96");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string segments = slurp(d + "/segments.json");
  EXPECT_TRUE(has(segments, "\"entity\": \"ball\", \"bodypart\": null, \"kind\": \"rigid_body\"}"))
      << segments;
  EXPECT_TRUE(has(segments, "\"entity\": \"crate\", \"bodypart\": null, \"kind\": \"prop\"}"))
      << segments;
  EXPECT_TRUE(
      has(slurp(d + "/cameras.json"), "{\"name\": \"wide\", \"width\": 160, \"height\": 96"));
  for (int f = 0; f <= 80; f += 20) {
    char name[64];
    std::snprintf(name, sizeof name, "/wide/depth_%06d.png", f);
    EXPECT_TRUE(std::filesystem::exists(d + name)) << name;
    std::snprintf(name, sizeof name, "/wide/segment_%06d.png", f);
    EXPECT_TRUE(std::filesystem::exists(d + name)) << name;
  }
  // One line per rendered frame for its one actor: frames 0, 20, ..., 80.
  const std::string lines = slurp(d + "/wide/keypoints.jsonl");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 5) << lines.substr(0, 200);
  EXPECT_TRUE(has(slurp(d + "/wide/coco.json"), "\"num_keypoints\""));
  r = run_shaker("run " + kScenes + "throw.toml --out " + d + "/x --ground-truth --no-render");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(has(r.err, "it cannot go with --no-render")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/x"));
}

TEST(FrameCommand, GroundTruthOfOneFrameIsNamedAfterItsPng) {
  const std::string d = scratch_folder("run", "frame-truth");
  const CommandResult r = run_shaker("frame " + kScenes + "reach.toml --time 1 --ground-truth " +
                                     "--size 160x96 --out " + d + "/shot.png");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"shot.png", "shot.depth.png", "shot.segment.png", "shot.keypoints.jsonl",
                        "shot.coco.json", "shot.cameras.json", "shot.segments.json"}) {
    EXPECT_TRUE(std::filesystem::exists(d + "/" + f)) << f;
  }
  EXPECT_TRUE(has(slurp(d + "/shot.keypoints.jsonl"), "{\"frame\": 30, \"actor\": \"actor\""));
  // Nothing else: the staging folder is gone.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(d)) entries += !e.path().empty();
  EXPECT_EQ(entries, 7);
}

TEST(FrameCommand, WritesOneFrameThroughTheNamedCamera) {
  const std::string d = scratch_folder("run", "frame");
  const CommandResult r = run_shaker("frame " + kScenes +
                                     "default.toml --time 9 --camera close "
                                     "--size 320x180 --out " +
                                     d + "/f.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "camera=close frame=270 time=9")) << r.out;
  const std::string png = slurp(d + "/f.png");
  ASSERT_GT(png.size(), 24u);
  // The PNG's IHDR: 320 x 180.
  EXPECT_EQ(static_cast<unsigned char>(png[18]) * 256 + static_cast<unsigned char>(png[19]), 320);
  EXPECT_EQ(static_cast<unsigned char>(png[22]) * 256 + static_cast<unsigned char>(png[23]), 180);
  CommandResult bad =
      run_shaker("frame " + kScenes + "default.toml --time 99 --out " + d + "/g.png");
  EXPECT_NE(bad.status, 0);
  EXPECT_TRUE(has(bad.err, "--time: expected 0..11.2333333 s (the scene's end), got 99"))
      << bad.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/g.png"));
  bad =
      run_shaker("frame " + kScenes + "default.toml --time 1 --camera clse --out " + d + "/g.png");
  EXPECT_TRUE(has(bad.err, "the scene has no camera 'clse', did you mean 'close'?")) << bad.err;
}

TEST(ValidateCommand, ChecksScenesWithoutRunningThem) {
  const CommandResult r = run_shaker("validate " + kScenes + "default.toml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, kScenes + "default.toml: ok (2 actors, 8 actions)\n");
}

}  // namespace
}  // namespace shaker::test

// The frame outputs: DIR/<camera>/frame_NNNNNN.png, contact.png and <camera>.mp4, frame
// selection, the output-directory check, and that a failed run leaves nothing behind.
#include "render/frame_writer.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "render/contact_sheet.h"
#include "render/output_guard.h"
#include "render/video.h"
#include "render_fixture.h"

namespace shaker::render::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SHAKER_BINARY_DIR) / "render_test_out" / name;
  fs::remove_all(p);
  return p;
}

FrameSequence small_sequence(int frames) {
  FrameSequence s;
  s.frame_count = frames;
  s.fps = 10.0;
  s.frame = [](int i) {
    DrawList d = golden_arm_raised();
    d.frame_number = 0;
    d.time = 0.0;
    d.actors[0].pose.root.x += 0.1 * i;
    return d;
  };
  return s;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FrameNames, SixDigits) {
  EXPECT_EQ(frame_file_name(0), "frame_000000.png");
  EXPECT_EQ(frame_file_name(123), "frame_000123.png");
}

TEST(SelectFrames, EveryNthWithinTheTimeRange) {
  const FrameSequence s = small_sequence(20);  // 0 .. 1.9 s
  EXPECT_EQ(select_frames(s, 1, 0.0, 1e300).size(), 20u);
  EXPECT_EQ(select_frames(s, 5, 0.0, 1e300), (std::vector<int>{0, 5, 10, 15}));
  EXPECT_EQ(select_frames(s, 1, 0.5, 0.8), (std::vector<int>{5, 6, 7, 8}));
  EXPECT_EQ(select_frames(s, 3, 0.5, 1.0), (std::vector<int>{6, 9}));
}

TEST(SelectFrames, RejectsBadSelections) {
  const FrameSequence s = small_sequence(20);
  EXPECT_THROW(select_frames(s, 0, 0.0, 1.0), Error);
  EXPECT_THROW(select_frames(s, 1, 1.0, 0.5), Error);
  try {
    select_frames(s, 1, 5.0, 6.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lasts 1.9"), std::string::npos) << e.what();
  }
}

TEST(FrameSequence, Validation) {
  FrameSequence s = small_sequence(3);
  EXPECT_NO_THROW(validate(s));
  s.frame_count = 0;
  EXPECT_THROW(validate(s), Error);
  s = small_sequence(3);
  s.fps = 0.0;
  EXPECT_THROW(validate(s), Error);
  s = small_sequence(3);
  s.frame = nullptr;
  EXPECT_THROW(validate(s), Error);
  // frame_at fills in the number and time the function left at their defaults.
  const DrawList d = frame_at(small_sequence(3), 2);
  EXPECT_EQ(d.frame_number, 2);
  EXPECT_DOUBLE_EQ(d.time, 0.2);
}

TEST(ContactSheet, EvenlySpacedIncludesBothEnds) {
  EXPECT_EQ(evenly_spaced(10, 4), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(evenly_spaced(3, 12), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(evenly_spaced(100, 1), (std::vector<int>{0}));
  EXPECT_TRUE(evenly_spaced(0, 3).empty());
}

TEST(ContactSheet, GridOfThumbnailsWithLabels) {
  ContactSheet sheet(640, 480, 3, 2);  // thumbnails halved to 320x240
  Image white(640, 480, 0xffffffffu);
  for (int i = 0; i < 4; ++i) sheet.add(white, i * 10);
  const Image s = sheet.finish();
  // 3 columns, 2 rows of 320x240 cells with 4-pixel gaps and a 14-pixel label strip (a glyph's
  // 10-pixel cell and 4).
  EXPECT_EQ(s.width, 4 + 3 * 324);
  EXPECT_EQ(s.height, 4 + 2 * (240 + 14 + 4));
  EXPECT_EQ(s.pixel(4, 4)[0], 255);                       // first thumbnail
  EXPECT_EQ(s.pixel(2, 2)[0], 0x20);                      // background
  EXPECT_EQ(s.pixel(4 + 324 * 2, 4 + 258 + 4)[0], 0x20);  // the sixth cell is empty
  int ink = 0;  // the label "frame 0" under the first thumbnail
  for (int y = 4 + 242; y < 4 + 252; ++y) {
    for (int x = 4; x < 4 + 60; ++x) ink += s.pixel(x, y)[0] > 0x80;
  }
  EXPECT_GT(ink, 40);
  EXPECT_THROW(ContactSheet(64, 48, 0, 1), Error);
  ContactSheet one(64, 48, 1, 1);
  one.add(Image(64, 48), 0);
  EXPECT_THROW(one.add(Image(64, 48), 1), Error);
}

TEST(OutputDir, CheckedWithoutBeingMade) {
  const fs::path base = scratch("created");
  fs::create_directories(base);
  check_output_dir((base / "a" / "b").string());
  EXPECT_FALSE(fs::exists(base / "a"));  // made only when written
  EXPECT_TRUE(fs::is_empty(base));       // the write probe is gone
}

TEST(OutputDir, UnwritableIsAnErrorNamingTheDirectory) {
  const fs::path base = scratch("unwritable");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const std::string bad = (base / "file" / "sub").string();
  try {
    check_output_dir(bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write to output directory '" + bad + "'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(check_output_dir((base / "file").string()), Error);  // a file, not a folder
  EXPECT_THROW(check_output_dir(""), Error);
}

class FrameWriter : public RenderTest {
 protected:
  static Renderer& renderer() {
    static Renderer* r = &shared_renderer(RenderSettings{96, 64, 512});
    return *r;
  }
  static std::vector<Camera> two_cameras() {
    Camera wide;
    wide.name = "wide";
    Camera close;
    close.name = "close";
    close.mode = CameraMode::kFrameActor;
    close.margin = 0.8;
    return {wide, close};
  }
};

TEST_F(FrameWriter, LayoutPerCamera) {
  const fs::path dir = scratch("layout");
  OutputOptions o;
  o.dir = dir.string();
  o.cameras = two_cameras();
  o.every = 2;
  int last_done = 0, calls = 0;
  o.progress = [&](int done, int total) {
    EXPECT_EQ(total, 6);
    last_done = done;
    ++calls;
  };
  const OutputReport r = write_frames(renderer(), small_sequence(5), o);
  EXPECT_EQ(r.frames, (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(last_done, 6);
  std::vector<std::string> want = {"close",
                                   "close/contact.png",
                                   "close/frame_000000.png",
                                   "close/frame_000002.png",
                                   "close/frame_000004.png",
                                   "wide",
                                   "wide/contact.png",
                                   "wide/frame_000000.png",
                                   "wide/frame_000002.png",
                                   "wide/frame_000004.png"};
  if (!find_ffmpeg().empty()) {
    want.push_back("close.mp4");
    want.push_back("wide.mp4");
    std::sort(want.begin(), want.end());
    EXPECT_GT(fs::file_size(dir / "wide.mp4"), 500u);
    EXPECT_EQ(r.videos.size(), 2u);
  } else {
    EXPECT_FALSE(r.video_note.empty());
  }
  EXPECT_EQ(listing(dir), want);
  // The frames are the renderer's images; the two cameras see different pictures.
  const Image wide0 = read_png((dir / "wide/frame_000000.png").string());
  EXPECT_EQ(wide0.width, 96);
  EXPECT_EQ(wide0.height, 64);
  const Image close0 = read_png((dir / "close/frame_000000.png").string());
  EXPECT_GT(compare_images(wide0, close0, 8).differing_pixels, 300);
  const Image sheet = read_png((dir / "wide/contact.png").string());
  EXPECT_EQ(sheet.width, 4 + 3 * (96 + 4));  // three frames in one row
}

TEST_F(FrameWriter, RerunReplacesTheOutputs) {
  const fs::path dir = scratch("rerun");
  OutputOptions o;
  o.dir = dir.string();
  o.cameras = {two_cameras()[0]};
  o.video = false;
  write_frames(renderer(), small_sequence(4), o);
  EXPECT_TRUE(fs::exists(dir / "wide/frame_000003.png"));
  write_frames(renderer(), small_sequence(2), o);
  EXPECT_FALSE(fs::exists(dir / "wide/frame_000003.png"));
  EXPECT_TRUE(fs::exists(dir / "wide/frame_000001.png"));
}

TEST_F(FrameWriter, FailedRunLeavesNothingBehind) {
  const fs::path dir = scratch("failed");
  FrameSequence s = small_sequence(6);
  const auto good = s.frame;
  s.frame = [good](int i) {
    if (i == 4) throw Error("frame 4 is broken");
    return good(i);
  };
  OutputOptions o;
  o.dir = dir.string();
  o.cameras = two_cameras();
  // The framing pass of the automatic cameras meets frame 4 before any image is written; a
  // fixed camera renders frames 0..3 first.
  o.cameras[0].mode = CameraMode::kFixed;
  o.cameras.resize(1);
  EXPECT_THROW(write_frames(renderer(), s, o), Error);
  EXPECT_FALSE(fs::exists(dir)) << "the folder the run made stays after its failure";
}

TEST_F(FrameWriter, RejectsBadCamerasBeforeWriting) {
  const fs::path dir = scratch("badcam");
  OutputOptions o;
  o.dir = dir.string();
  o.cameras = {two_cameras()[0], two_cameras()[0]};
  EXPECT_THROW(write_frames(renderer(), small_sequence(2), o), Error);
  o.cameras = {two_cameras()[0]};
  o.cameras[0].name = "../up";
  EXPECT_THROW(write_frames(renderer(), small_sequence(2), o), Error);
  o.cameras.clear();
  EXPECT_THROW(write_frames(renderer(), small_sequence(2), o), Error);
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace shaker::render::testing

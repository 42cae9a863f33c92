// The frame writer's worker thread and video pipe (issue 10's speed): jobs run in order, an
// error comes back to the caller and stops the rest, the queue stays bounded; an unfinished
// video leaves no file, and a missing encoder is a clear error.
#include "render/background_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/video.h"

namespace shaker::render {
namespace {

namespace fs = std::filesystem;

TEST(BackgroundWriter, RunsJobsInSubmissionOrder) {
  std::vector<int> order;
  BackgroundWriter w(2);
  for (int i = 0; i < 50; ++i) w.submit([&order, i] { order.push_back(i); });
  w.finish();
  ASSERT_EQ(order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
}

TEST(BackgroundWriter, AnErrorIsRethrownAndStopsTheRest) {
  std::atomic<int> ran{0};
  BackgroundWriter w(1);
  w.submit([] { throw Error("cannot write 'frame_000003.png'"); });
  // The failure reaches the caller at a later submit or at finish, never silently.
  bool thrown = false;
  try {
    for (int i = 0; i < 20; ++i) w.submit([&ran] { ++ran; });
    w.finish();
  } catch (const Error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "cannot write 'frame_000003.png'");
  }
  EXPECT_TRUE(thrown);
  EXPECT_LT(ran.load(), 20);
}

TEST(BackgroundWriter, NeverHoldsMoreThanItsDepth) {
  std::atomic<int> waiting{0}, most{0};
  BackgroundWriter w(2);
  for (int i = 0; i < 30; ++i) {
    most = std::max(most.load(), ++waiting);
    w.submit([&waiting] { --waiting; });
  }
  w.finish();
  // Submitted but not yet run: the queue's two plus the one running, plus this one.
  EXPECT_LE(most.load(), 4);
  EXPECT_EQ(waiting.load(), 0);
}

TEST(BackgroundWriter, DestroyedWithJobsWaitingDropsThemAndJoins) {
  std::atomic<int> ran{0};
  {
    BackgroundWriter w(8);
    for (int i = 0; i < 8; ++i) w.submit([&ran] { ++ran; });
  }
  EXPECT_LE(ran.load(), 8);  // no crash, no hang; what ran, ran whole
}

TEST(VideoStream, AnEncoderThatCannotRunIsAClearError) {
  const fs::path out = fs::temp_directory_path() / "shaker-video-test-missing.mp4";
  try {
    VideoStream v("/nonexistent/ffmpeg", 64, 48, 30, out.string());
    FAIL() << "a missing encoder was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run '/nonexistent/ffmpeg'"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(VideoStream, EncodesFramesAndAnUnfinishedOneLeavesNothing) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) GTEST_SKIP() << "ffmpeg is not on the PATH";
  const fs::path dir = fs::temp_directory_path() / "shaker-video-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    VideoStream v(ffmpeg, 65, 47, 30, (dir / "odd.mp4").string());  // odd sizes are padded
    for (int i = 0; i < 10; ++i) v.add(Image(65, 47, 0x204080ffu + (uint32_t(i) << 24)));
    v.finish();
  }
  EXPECT_GT(fs::file_size(dir / "odd.mp4"), 200u);
  {
    VideoStream v(ffmpeg, 64, 48, 30, (dir / "dropped.mp4").string());
    v.add(Image(64, 48));
    EXPECT_THROW(v.add(Image(32, 48)), Error);  // a frame of another size
  }
  EXPECT_FALSE(fs::exists(dir / "dropped.mp4"));
  EXPECT_FALSE(fs::exists(dir / "dropped.mp4.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shaker::render

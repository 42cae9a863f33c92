// The viewer: its controls as plain state (no display needed), and the window itself under an
// Xvfb of its own (a free display number chosen by Xvfb -displayfd), whose screenshot must match
// the headless frame of the same list and view within the golden tolerance.
#include "render/viewer.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "core/error.h"
#include "render_fixture.h"

// Last: Xlib defines macros (None, Status, Bool) that other headers must not see.
#include <X11/Xlib.h>
#include <X11/keysym.h>

namespace shaker::render::testing {
namespace {

FrameSequence walk_sequence(int frames) {
  FrameSequence s;
  s.frame_count = frames;
  s.fps = 10.0;
  s.frame = [](int i) {
    DrawList d = golden_several_actors();
    d.frame_number = 0;
    d.time = 0.0;
    d.show_names = true;
    d.shadows = true;
    for (Figure& f : d.actors) f.pose.root.z += 0.05 * i;
    return d;
  };
  return s;
}

std::vector<Camera> cameras() {
  Camera wide;
  wide.name = "wide";
  Camera close;
  close.name = "close";
  close.mode = CameraMode::kFrameActor;
  close.actor = 1;
  return {wide, close};
}

TEST(ViewerState, PlayPauseAndLooping) {
  ViewerState s(walk_sequence(20), cameras());  // 2 s at 10 fps
  EXPECT_FALSE(s.playing());
  s.advance(0.55);
  EXPECT_EQ(s.frame(), 0);  // paused: time does not move it
  s.toggle_play();
  s.advance(0.55);
  EXPECT_EQ(s.frame(), 5);
  s.advance(1.6);  // 2.15 s: looped to 0.15 s
  EXPECT_EQ(s.frame(), 1);
  s.toggle_play();
  EXPECT_FALSE(s.playing());
}

TEST(ViewerState, StepScrubAndEnds) {
  ViewerState s(walk_sequence(20), cameras());
  s.toggle_play();
  s.step(3);
  EXPECT_FALSE(s.playing());  // stepping pauses
  EXPECT_EQ(s.frame(), 3);
  s.step(-10);
  EXPECT_EQ(s.frame(), 0);
  s.step(100);
  EXPECT_EQ(s.frame(), 19);
  s.scrub(0.5);
  EXPECT_EQ(s.frame(), 10);  // round(0.5 * 19)
  s.scrub(-1.0);
  EXPECT_EQ(s.frame(), 0);
  s.scrub(std::nan(""));
  EXPECT_EQ(s.frame(), 0);
  s.last_frame();
  EXPECT_EQ(s.frame(), 19);
  s.first_frame();
  EXPECT_EQ(s.frame(), 0);
  // Playback continues from where stepping left it.
  s.step(4);
  s.toggle_play();
  s.advance(0.1);
  EXPECT_EQ(s.frame(), 5);
  // The list is the sequence's frame with the state in the overlay notes.
  const DrawList d = s.frame_list();
  EXPECT_EQ(d.frame_number, 5);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("5/19 playing  camera wide"), std::string::npos) << d.notes[0];
}

TEST(ViewerState, StartsWithTheFrameWritersView) {
  const FrameSequence seq = walk_sequence(8);
  ViewerState s(seq, cameras());
  s.step(6);
  const DrawList d = s.frame_list();
  const CameraView v = s.view(d, 4.0 / 3.0);
  const SequenceFraming framing(seq, cameras()[0]);
  const CameraView want = resolve_camera(cameras()[0], framing.framing(d), 4.0 / 3.0);
  EXPECT_EQ(v.eye, want.eye);
  EXPECT_EQ(v.target, want.target);
  EXPECT_FALSE(s.user_camera());
}

TEST(ViewerState, OrbitPanZoom) {
  ViewerState s(walk_sequence(4), cameras());
  const DrawList d = s.frame_list();
  const CameraView start = s.view(d, 1.5);
  const double dist = glm::length(start.eye - start.target);
  // The orbit reproduces the start view before it moves.
  const OrbitCamera o = orbit_from_view(start, 40.0);
  EXPECT_LT(glm::length(orbit_eye(o) - start.eye), 1e-9);

  s.orbit(kPi / 2, 0.0);
  EXPECT_TRUE(s.user_camera());
  CameraView v = s.view(d, 1.5);
  EXPECT_NEAR(glm::length(v.eye - v.target), dist, 1e-9);
  EXPECT_LT(glm::length(v.target - start.target), 1e-12);
  // A quarter turn about +Y: the horizontal offsets are perpendicular.
  const Vec3 a = start.eye - start.target, b = v.eye - v.target;
  EXPECT_NEAR(a.x * b.x + a.z * b.z, 0.0, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);

  s.orbit(0.0, 10.0);  // pitch is clamped short of straight down
  v = s.view(d, 1.5);
  EXPECT_LT((v.eye - v.target).y / dist, std::sin(1.5) + 1e-9);

  s.zoom(2.0);
  v = s.view(d, 1.5);
  EXPECT_NEAR(glm::length(v.eye - v.target), dist * 0.85 * 0.85, 1e-9);

  const Vec3 before = v.target;
  s.pan(0.5, 0.0);  // half the view's height to the right
  v = s.view(d, 1.5);
  const double height = 2.0 * dist * 0.85 * 0.85 * std::tan(20.0 * kDegToRad);
  EXPECT_NEAR(glm::length(v.target - before), 0.5 * height, 1e-9);

  s.reset_camera();
  EXPECT_FALSE(s.user_camera());
  EXPECT_EQ(s.view(d, 1.5).eye, start.eye);
}

TEST(ViewerState, JumpsBetweenActorsAndCameras) {
  ViewerState s(walk_sequence(10), cameras());
  const DrawList d0 = s.frame_list();
  s.view(d0, 1.5);
  EXPECT_EQ(s.followed_actor(), -1);
  s.next_actor(1);
  EXPECT_EQ(s.followed_actor(), 0);
  CameraView v = s.view(d0, 1.5);
  EXPECT_LT(glm::length(v.target - figure_bounds(d0.actors[0]).centre()), 1e-9);
  EXPECT_NE(s.frame_list().notes[0].find("following Ann"), std::string::npos);
  s.next_actor(1);
  s.next_actor(1);
  EXPECT_EQ(s.followed_actor(), 2);
  s.next_actor(1);
  EXPECT_EQ(s.followed_actor(), -1);  // back to the group
  EXPECT_FALSE(s.user_camera());
  s.next_actor(-1);
  EXPECT_EQ(s.followed_actor(), 2);
  // Following keeps the actor in the middle as the frames go by.
  s.step(9);
  const DrawList d9 = s.frame_list();
  v = s.view(d9, 1.5);
  EXPECT_LT(glm::length(v.target - figure_bounds(d9.actors[2]).centre()), 1e-9);

  s.next_camera(1);
  EXPECT_EQ(s.camera().name, "close");
  EXPECT_EQ(s.followed_actor(), -1);
  s.next_camera(1);
  EXPECT_EQ(s.camera().name, "wide");
  s.next_camera(-1);
  EXPECT_EQ(s.camera().name, "close");
}

TEST(ViewerState, RejectsBadInput) {
  EXPECT_THROW(ViewerState(walk_sequence(3), {}), Error);
  FrameSequence bad = walk_sequence(3);
  bad.frame_count = 0;
  EXPECT_THROW(ViewerState(bad, cameras()), Error);
  ViewerState s(walk_sequence(3), cameras());
  s.orbit(std::nan(""), 0.0);
  s.zoom(INFINITY);
  EXPECT_FALSE(s.user_camera());  // ignored
}

// Sets DISPLAY for the scope of a test and restores it.
class DisplayEnv {
 public:
  explicit DisplayEnv(const char* value) {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d, had_ = true;
    if (value) {
      setenv("DISPLAY", value, 1);
    } else {
      unsetenv("DISPLAY");
    }
  }
  ~DisplayEnv() {
    if (had_) {
      setenv("DISPLAY", saved_.c_str(), 1);
    } else {
      unsetenv("DISPLAY");
    }
  }

 private:
  std::string saved_;
  bool had_ = false;
};

TEST(Viewer, NoDisplaySuggestsTheHeadlessPath) {
  DisplayEnv env(nullptr);
  try {
    Viewer v(walk_sequence(2), cameras(), ViewerOptions{});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("DISPLAY is not set"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--out DIR"), std::string::npos) << e.what();
  }
}

TEST(Viewer, UnreachableDisplaySuggestsTheHeadlessPath) {
  DisplayEnv env(":59999");
  try {
    Viewer v(walk_sequence(2), cameras(), ViewerOptions{});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the display ':59999'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--out DIR"), std::string::npos) << e.what();
  }
}

// An Xvfb started for this test binary only, on a display number it picks itself.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "640x480x24", "-nolisten",
             "tcp", "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    char buf[32] = {};
    ssize_t n = 0, got = 0;
    while (got < 31 && (n = read(fds[0], buf + got, size_t(31 - got))) > 0) {
      got += n;
      if (buf[got - 1] == '\n') break;
    }
    close(fds[0]);
    if (got > 0) display_ = ":" + std::string(buf, size_t(got - (buf[got - 1] == '\n')));
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

// Presses and releases `keysym` in the display's only top-level window, as a keyboard would.
void send_key(const std::string& display_name, KeySym keysym) {
  Display* d = XOpenDisplay(display_name.c_str());
  ASSERT_NE(d, nullptr);
  Window root = DefaultRootWindow(d), parent, *children = nullptr;
  unsigned int n = 0;
  XQueryTree(d, root, &root, &parent, &children, &n);
  // GLFW also keeps an unmapped helper window; the viewer's is the one on screen.
  std::vector<Window> shown;
  for (unsigned int i = 0; i < n; ++i) {
    XWindowAttributes a;
    if (XGetWindowAttributes(d, children[i], &a) && a.map_state == IsViewable) {
      shown.push_back(children[i]);
    }
  }
  ASSERT_EQ(shown.size(), 1u) << "expected the viewer's window alone";
  XKeyEvent e{};
  e.display = d;
  e.window = shown[0];
  e.root = root;
  e.same_screen = True;
  e.keycode = XKeysymToKeycode(d, keysym);
  for (int type : {KeyPress, KeyRelease}) {
    e.type = type;
    XSendEvent(d, e.window, True, type == KeyPress ? KeyPressMask : KeyReleaseMask,
               reinterpret_cast<XEvent*>(&e));
  }
  XSync(d, False);
  XFree(children);
  XCloseDisplay(d);
}

class ViewerWindow : public RenderTest {};

TEST_F(ViewerWindow, ScreenshotMatchesTheHeadlessFrame) {
  Xvfb xvfb;
  ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (package xvfb)";
  DisplayEnv env(xvfb.display().c_str());
  ViewerOptions o;
  o.device = "lavapipe";
  o.validation = true;
  o.width = 320;
  o.height = 240;
  o.start_playing = false;
  Viewer viewer(walk_sequence(10), cameras(), o);
  viewer.state().step(4);
  // A few frames, so the image on screen is certainly the last one presented.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(viewer.draw_frame());
  const Image shot = viewer.screenshot();
  for (const std::string& m : viewer.validation_messages()) ADD_FAILURE() << "validation: " << m;

  ASSERT_EQ(shot.width, 320);
  ASSERT_EQ(shot.height, 240);
  const DrawList list = viewer.state().frame_list();
  Renderer headless(test_gpu(), RenderSettings{320, 240});
  const Image want = headless.render(list, viewer.state().view(list, 320.0 / 240.0));
  const ImageDifference d = compare_images(shot, want, kGoldenChannelTolerance);
  std::cout << "viewer screenshot against headless: " << d.differing_pixels
            << " pixels differ, max channel difference " << d.max_channel_difference << "\n";
  {  // For eyes: both images next to the build.
    const std::filesystem::path dir = std::filesystem::path(SHAKER_BINARY_DIR) / "render_viewer";
    std::filesystem::create_directories(dir);
    write_png(shot, (dir / "screenshot.png").string());
    write_png(want, (dir / "headless.png").string());
  }
  EXPECT_LE(d.differing_pixels, kGoldenMaxDifferingPixels)
      << "max channel difference " << d.max_channel_difference;
  // And it is a picture, not a blank window: the sky and the actors are both there.
  EXPECT_GT(compare_images(shot, Image(320, 240, 0xc7d6e5ffu), 8).differing_pixels, 5000);

  // A resized window gets a new swapchain and a renderer of its size, and still matches.
  viewer.resize_window(200, 150);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(viewer.draw_frame());
  const Image small = viewer.screenshot();
  ASSERT_EQ(small.width, 200);
  ASSERT_EQ(small.height, 150);
  Renderer headless_small(test_gpu(), RenderSettings{200, 150});
  const DrawList list2 = viewer.state().frame_list();
  const Image want_small = headless_small.render(list2, viewer.state().view(list2, 200.0 / 150.0));
  EXPECT_LE(compare_images(small, want_small, kGoldenChannelTolerance).differing_pixels,
            kGoldenMaxDifferingPixels);

  // Keys reach the viewer through the X server: space starts playback, Escape closes.
  send_key(xvfb.display(), XK_space);
  ASSERT_TRUE(viewer.draw_frame());
  EXPECT_TRUE(viewer.state().playing());
  send_key(xvfb.display(), XK_Escape);
  EXPECT_FALSE(viewer.draw_frame());
  for (const std::string& m : viewer.validation_messages()) ADD_FAILURE() << "validation: " << m;
}

}  // namespace
}  // namespace shaker::render::testing

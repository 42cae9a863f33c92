#include "io/bridged_contacts.h"

#include <algorithm>
#include <cmath>

namespace shaker {

namespace {

// A handle that stops touching for at most kBridge inside a plant touched throughout: a nail
// released and set again a few frames later, where the capture's foot has moved on, pops the
// foot to its new place in those frames (06_14's left ball, 36 mm in two frames at 30 fps).
constexpr double kBridge = 0.1;  // seconds

// A run of touches does not begin on a spike: a touch of one frame alone whose steps in and out
// are both faster than a touch and come back (the contact rule's speed is over the two frames
// around it, so an out and back reads as slow) is the handle flapping past the floor. Beginning
// a bridged run, it nailed 131_01's left ball at 30 fps over frames 93..104 (now 97..104) where its
// spike of frame 93 had it (46.7 mm in, 39.5 out, 8 mm from frame 92 to 94), though the capture's
// ball flaps 10-34 mm a frame to frame 97 (touching on 93, 97, 100, 101, 104), and the heel of that
// foot, standing on its ball, took the flapping (22.6 mm at frame 96 between steps of 2.6 and
// 2.0; pop ratio 8.7 against the capture's 3.1).
bool spike(const std::vector<char>& touch, const std::vector<Vec3>& p, int f, double fps) {
  if (f == 0 || f + 1 >= int(p.size()) || touch[f - 1] || touch[f + 1]) return false;
  const double fastest = FootstepCriteria{}.max_speed / fps;
  const double in = glm::length(p[f] - p[f - 1]), out = glm::length(p[f + 1] - p[f]);
  return std::min(in, out) > fastest && glm::length(p[f + 1] - p[f - 1]) < 0.5 * std::min(in, out);
}

// A ball that stops touching for at most kFlatBridge while its heel touches throughout, and
// stays within kFlatRise of its height, is held throughout: the foot standing flat on the heel's
// nail. Free between two nails of its own, it took the foot's turning noise in the capture that
// the heel's nail held still (33_01's right ball at 30 fps, frames 74..81: 13.3 and 7.0 mm steps
// between ones under 1 mm where the capture's ball steps 6.9 and 5.2, its heel 9.5 and 7.2).
constexpr double kFlatBridge = 0.3;  // seconds
constexpr double kFlatRise = 0.01;   // metres

void hold_ball_on_heel(const std::vector<Vec3>& ball_path, const std::vector<char>& heel,
                       const FootPlant& p, double fps, std::vector<char>& ball) {
  const int most = int(std::lround(kFlatBridge * fps));
  int last_on = -1;
  for (int f = p.first_frame; f <= p.last_frame; ++f) {
    if (!ball[f]) continue;
    auto flat = [&](int g) {
      return heel[g] && std::abs(ball_path[g].y - ball_path[last_on].y) <= kFlatRise;
    };
    bool held = last_on >= 0 && f - last_on - 1 <= most;
    for (int g = last_on; held && g <= f; ++g) held = flat(g);
    if (held) std::fill(ball.begin() + last_on + 1, ball.begin() + f, 1);
    last_on = f;
  }
}

// With low gaps (the second pass), a heel's gap of at most kLowBridge between two touches, over
// which it rises at most kLowRise above the touch before and after which it touches again within
// kLowSlide of it (the foot rocking on the spot rather than stepping), is bridged too: released
// and nailed again, 79_71's left heel at 30 fps rose 3.4 mm over frames 47..52 and came down 2.9
// mm from where it left, its step at frame 52 a pop (2.3 mm between 0.8 and 1.2; pop ratio 2.3,
// the capture's 1.9). Up to 10 mm of slide, 02_04's right heel at 120 fps (6.4 mm over 204..218)
// bridged left the pop repair unable to ease the other heel (its pop rise 0.36 -> 1.70); in the
// first pass too, or for the ball, 21_01's right fingertip at 30 fps rose 0.022 -> 0.055.
constexpr double kLowBridge = 0.2;   // seconds
constexpr double kLowRise = 0.005;   // metres
constexpr double kLowSlide = 0.003;  // metres

bool low_gap(const std::vector<Vec3>& path, int last_on, int f, double fps) {
  if (f - last_on - 1 > int(std::lround(kLowBridge * fps))) return false;
  const Vec3 slide = path[f] - path[last_on];
  if (std::hypot(slide.x, slide.z) > kLowSlide) return false;
  for (int g = last_on + 1; g < f; ++g)
    if (path[g].y - path[last_on].y > kLowRise) return false;
  return true;
}

// With the second pass, a run of touches does not end on a touch of one frame alone (neither
// frame beside it touching) that it was bridged to: on the first pass's frames, a handle its nail
// let go where the capture lifts off can read slow for one frame as it peels (the contact rule's
// speed is over the two frames around it), and bridged to, that frame held the handle down past
// the capture's lift-off. 02_04's left heel at 120 fps, let go at frame 376 as the capture's, was
// nailed again to 379 over its one-frame touch there (steps 3.36 in, 1.17, 2.31 out), and the
// foot turning about it peeled the ball up 3.10 and 4.72 mm a frame (the capture's 2.02, 0.86;
// pop ratio 2.58 against 2.23). Such a touch beginning a run or bridging on to the next touch
// stays (dropped there too, 13_11's left heel at 120 fps was nailed from frame 81, not 49, its
// right ball split in two, and the floor lift moved the root 13.7 mm for a solid 3.2 mm deep); in
// the first pass such touches are the capture's own (dropped there, 9 of the 40 clean-quality
// runs missed a goal, 7 of them popping more).
bool lone(const std::vector<char>& touch, int f) {
  return (f == 0 || !touch[f - 1]) && (f + 1 == int(touch.size()) || !touch[f + 1]);
}

void end_before_lone(const std::vector<char>& touched, const FootPlant& p,
                     std::vector<char>& touch) {
  for (int b = p.first_frame + 1; b <= p.last_frame; ++b) {
    const bool ends = touch[b] && (b == p.last_frame || !touch[b + 1]);
    if (!ends || !touch[b - 1] || !lone(touched, b)) continue;
    int g = b - 1;
    while (g >= p.first_frame && !touched[g]) --g;
    std::fill(touch.begin() + g + 1, touch.begin() + b + 1, 0);
  }
}

}  // namespace

HandleContacts bridged_contacts(const CharacterModel& model, const SampledFrames& frames,
                                const std::vector<FootPlant>& plants, bool second) {
  const FootPoints paths = foot_points(model, frames);
  HandleContacts c = handle_contacts(paths, frames.fps);
  const int bridge = std::max(1, int(std::lround(kBridge * frames.fps)));
  for (const FootPlant& p : plants) {
    for (int h = 0; h < 2; ++h) {
      std::vector<char>& touch = h == 0 ? c.heel[p.foot] : c.ball[p.foot];
      const std::vector<Vec3>& path = h == 0 ? paths.heel[p.foot] : paths.ball[p.foot];
      const std::vector<char> touched = touch;
      int last_on = -1;
      for (int f = p.first_frame; f <= p.last_frame; ++f) {
        if (!touch[f]) continue;
        const bool starts =
            last_on < 0 || (f - last_on - 1 > bridge &&
                            !(second && h == 0 && low_gap(path, last_on, f, frames.fps)));
        if (starts && spike(touch, path, f, frames.fps)) {
          touch[f] = 0;
          continue;
        }
        if (!starts) std::fill(touch.begin() + last_on + 1, touch.begin() + f, 1);
        last_on = f;
      }
      if (second) end_before_lone(touched, p, touch);
    }
    hold_ball_on_heel(paths.ball[p.foot], c.heel[p.foot], p, frames.fps, c.ball[p.foot]);
  }
  return c;
}

}  // namespace shaker

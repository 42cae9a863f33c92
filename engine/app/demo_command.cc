#include <cstdio>
#include <ostream>
#include <span>
#include <string>

#include "app/data_paths.h"
#include "clip/mirror.h"
#include "clip/time_warp.h"
#include "core/error.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"
#include "style/style_parser.h"

namespace shaker::app {
namespace {

// Under data_dir()/styles, so the demo runs from any directory.
constexpr const char* kDefaultStyle = "check-watch/default.style";

// One line per key-time: where the acting hand is, measured on the motion at canonical time
// `key.seconds` mapped onto the clip's interval.
void print_key_times(const CharacterModel& h, const BaseMotion& bm, const Clip& clip,
                     const Handle& hand, std::ostream& out) {
  const TimeInterval src{bm.key_times.front().seconds, bm.key_times.back().seconds};
  const TimeInterval dst = clip.interval();
  Pose p = h.rest_pose();
  for (const KeyTime& k : bm.key_times) {
    const double t = dst.start + (k.seconds - src.start) / src.duration() * dst.duration();
    clip.pose(t, p);
    const Vec3 x = handle_position(h, p, hand);
    char line[160];
    std::snprintf(line, sizeof line, "  %-6s t=%.3f s  %s = (%+.3f, %.3f, %.3f) m\n",
                  k.name.c_str(), t, hand.name.c_str(), x.x, x.y, x.z);
    out << line;
  }
}

// Counts the 30 fps frames of `clip` whose pose leaves a joint limit (must stay 0).
int frames_outside_limits(const CharacterModel& h, const Clip& clip) {
  const TimeInterval iv = clip.interval();
  const int frames = int(iv.duration() * 30.0 + 0.5) + 1;
  Pose p = h.rest_pose();
  int bad = 0;
  for (int f = 0; f < frames; ++f) {
    clip.pose(iv.clamp(iv.start + f / 30.0), p);
    if (!pose_within_limits(h, p, 1e-6)) ++bad;
  }
  return bad;
}

}  // namespace

int run_demo(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() > 1)
    throw Error("unexpected argument " + describe_token(args[1]) +
                " (shaker demo takes one STYLE)");
  const std::string path = args.empty() ? styles_dir() + "/" + kDefaultStyle : args[0];
  const CharacterModel& h = humanoid();
  const Style style = load_style(path, h);
  if (style.base_motions.empty()) throw Error(path + ": the style has no base motion");
  const BaseMotion& bm = style.base_motions.front();
  if (bm.key_times.size() < 2)
    throw Error(path + ": base motion " + describe_token(bm.name) + " needs two key-times");

  // The base motion as authored, then the clip language at work: mirrored across the sagittal
  // plane (the other hand acts) and stretched to 1.5 times its duration.
  const ClipPtr authored = base_motion_clip(bm, h);
  const TimeInterval iv = authored->interval();
  const ClipPtr mirrored =
      make_time_scale(make_mirror(authored), iv.start, iv.start + 1.5 * iv.duration());
  const bool left = bm.handedness != Handedness::kRight;
  const Handle& hand = h.handle(left ? "L_Hand.palm" : "R_Hand.palm");
  const Handle& other = h.handle(left ? "R_Hand.palm" : "L_Hand.palm");

  out << "demo: style '" << style.name << "' of motion model '" << style.motion_model << "' on '"
      << h.class_name() << "' (" << h.bodypart_count() << " bodyparts, " << h.dof_count()
      << " DOFs), from " << path << "\n";
  char line[160];
  std::snprintf(line, sizeof line, "base motion '%s': %.3f s, %s-handed, %zu key-times\n",
                bm.name.c_str(), iv.duration(), handedness_name(bm.handedness),
                bm.key_times.size());
  out << line;
  print_key_times(h, bm, *authored, hand, out);
  std::snprintf(line, sizeof line, "mirrored and time-scaled to %.3f s:\n",
                mirrored->interval().duration());
  out << line;
  print_key_times(h, bm, *mirrored, other, out);
  out << "frames outside joint limits: " << frames_outside_limits(h, *authored) << " authored, "
      << frames_outside_limits(h, *mirrored) << " mirrored\n";
  return 0;
}

}  // namespace shaker::app

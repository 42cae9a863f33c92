#include <cstdio>
#include <ostream>
#include <span>
#include <string>

#include "clip/keyframed_primitive.h"
#include "core/error.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

int run_demo(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("unexpected argument '" + args[0] + "' (shaker demo takes none)");
  const CharacterModel& h = humanoid();
  // A one-second raise of the right arm, keyed at three times.
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  c.rotations[kRBicep] = {
      {0.0, 0.5, 1.0},
      {identity_quat(), quat_exp(Vec3(0, 0, -1.2)), quat_exp(Vec3(-0.3, 0, -2.4))}};
  c.rotations[kRForearm] = {{0.0, 1.0}, {identity_quat(), axis_angle(Vec3(1, 0, 0), -0.6)}};
  const KeyframedPrimitive clip(h, c);
  const TimeInterval iv = clip.interval();
  const Handle& palm = h.handle("R_Hand.palm");
  Pose p = h.rest_pose();
  out << "demo: right-arm raise on '" << h.class_name() << "' (" << h.bodypart_count()
      << " bodyparts, " << h.dof_count() << " DOFs)\n";
  const int frames = int(iv.duration() * 30.0 + 0.5) + 1;
  for (int f = 0; f < frames; f += 5) {
    clip.pose(iv.start + f / 30.0, p);
    const Vec3 x = handle_position(h, p, palm);
    char line[128];
    std::snprintf(line, sizeof line, "frame %3d  t=%.3f s  R_Hand.palm = (%.3f, %.3f, %.3f) m\n", f,
                  f / 30.0, x.x, x.y, x.z);
    out << line;
  }
  return 0;
}

}  // namespace shaker::app

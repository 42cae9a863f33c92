#include "ik/mass_speed.h"

#include <cmath>

#include "core/error.h"
#include "ik/pose_distance.h"

namespace shaker::ik {

void mass_speed(const Clip& clip, double t, double dt, std::span<double> out) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(t)) {
    throw Error("mass_speed: expected a finite time and a positive interval");
  }
  const CharacterModel& m = clip.model();
  Pose a = m.rest_pose(), b = m.rest_pose();
  clip.pose(t, a);
  clip.pose(t + dt, b);
  group_pose_distances(m, a, b, out);
  for (int g = 0; g < m.group_count(); ++g) out[g] /= dt;
}

MassSpeedLimits analyse_mass_speed_limits(std::span<const ClipPtr> motions, double fps) {
  if (motions.empty()) throw Error("mass-speed analyser: no motions given");
  if (!(fps > 0.0) || !std::isfinite(fps)) throw Error("mass-speed analyser: fps must be positive");
  const CharacterModel& m = motions[0]->model();
  MassSpeedLimits r;
  r.limit.assign(m.group_count(), 0.0);
  r.at_time.assign(m.group_count(), 0.0);
  r.motion.assign(m.group_count(), -1);
  std::vector<double> speed(m.group_count());
  for (size_t i = 0; i < motions.size(); ++i) {
    const Clip& c = *motions[i];
    if (&c.model() != &m) {
      throw Error("mass-speed analyser: motion " + std::to_string(i) + " is for '" +
                  c.model().class_name() + "', the first for '" + m.class_name() + "'");
    }
    const TimeInterval iv = c.interval();
    const int frames = int(std::floor(iv.duration() * fps + 1e-9));
    if (frames < 1) {
      throw Error("mass-speed analyser: motion " + std::to_string(i) +
                  " is shorter than one frame at " + std::to_string(fps) + " fps");
    }
    for (int f = 0; f < frames; ++f) {
      const double t = iv.start + f / fps;
      mass_speed(c, t, 1.0 / fps, speed);
      for (int g = 0; g < m.group_count(); ++g) {
        if (speed[g] > r.limit[g]) {
          r.limit[g] = speed[g];
          r.at_time[g] = t;
          r.motion[g] = int(i);
        }
      }
    }
  }
  return r;
}

}  // namespace shaker::ik

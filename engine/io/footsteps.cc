#include "io/footsteps.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/legs.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

std::vector<char> point_contacts(std::span<const Vec3> p, double fps, double floor,
                                 const FootstepCriteria& c) {
  const int n = int(p.size());
  std::vector<char> out(n, 0);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
    const double speed = b > a ? glm::length(p[b] - p[a]) * fps / (b - a) : 0.0;
    out[i] = p[i].y - floor <= c.max_height && speed < c.max_speed;
  }
  return out;
}

std::vector<char> stance_frames(std::span<const Vec3> p, double fps, double floor,
                                const FootstepCriteria& c) {
  const int n = int(p.size());
  const int k = std::max(1, int(std::lround(fps / 30.0)));
  std::vector<char> out(n, 0);
  bool on = false;
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - k), b = std::min(n - 1, i + k);
    const double speed = b > a ? glm::length(p[b] - p[a]) * fps / (b - a) : 0.0;
    const double height = p[i].y - floor;
    on = on ? height <= c.release_height && speed <= c.release_speed
            : (height <= c.touch_height && speed <= c.touch_speed) ||
                  (height <= c.strike_height && speed <= c.strike_speed);
    out[i] = on;
  }
  return out;
}

std::vector<FootPlant> detect_footsteps(const FootPoints& feet, double fps, double start,
                                        const FootstepCriteria& c) {
  std::vector<FootPlant> steps;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> h = stance_frames(feet.heel[foot], fps, feet.heel_floor[foot], c);
    const std::vector<char> b = stance_frames(feet.ball[foot], fps, feet.ball_floor[foot], c);
    const int n = int(std::min(h.size(), b.size()));
    for (int i = 0; i < n;) {
      if (!h[i] && !b[i]) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < n && (h[j + 1] || b[j + 1])) ++j;
      if ((j - i + 1) / fps >= c.min_duration) {
        FootPlant s{foot, i, j, 0, 0, 0};
        int hs = i, ts = i;
        while (hs <= j && !h[hs]) ++hs;
        while (ts <= j && !b[ts]) ++ts;
        s.heel_strike = start + (hs > j ? i : hs) / fps;
        s.toe_strike = start + (ts > j ? i : ts) / fps;
        s.lift_off = start + j / fps;
        steps.push_back(s);
      }
      i = j + 1;
    }
  }
  std::sort(steps.begin(), steps.end(), [](const FootPlant& a, const FootPlant& b) {
    return a.first_frame != b.first_frame ? a.first_frame < b.first_frame : a.foot < b.foot;
  });
  return steps;
}

std::vector<FootPlant> detect_footsteps(const std::array<std::vector<Vec3>, 2>& heel,
                                        const std::array<std::vector<Vec3>, 2>& ball,
                                        const std::array<double, 2>& heel_floor,
                                        const std::array<double, 2>& ball_floor, double fps,
                                        double start, const FootstepCriteria& c) {
  FootPoints feet;
  feet.heel = heel;
  feet.ball = ball;
  feet.heel_floor = heel_floor;
  feet.ball_floor = ball_floor;
  return detect_footsteps(feet, fps, start, c);
}

FootPoints foot_points(const CharacterModel& model, const SampledFrames& frames) {
  const std::array<Leg, 2> legs = character_legs(model);
  FootPoints feet;
  Pose pose;
  for (int f = 0; f < frames.frame_count; ++f) {
    sampled_pose(frames, f, model.bodypart_count(), pose);
    for (int s = 0; s < 2; ++s) {
      feet.heel[s].push_back(handle_position(model, pose, *legs[s].heel));
      feet.ball[s].push_back(handle_position(model, pose, *legs[s].ball));
    }
  }
  return feet;
}

std::vector<FootPlant> detect_footsteps(const CharacterModel& model, const SampledFrames& frames,
                                        const FootstepCriteria& c) {
  return detect_footsteps(foot_points(model, frames), frames.fps, frames.start, c);
}

std::vector<FootPlant> resample_plants(const std::vector<FootPlant>& plants, double from_fps,
                                       double to_fps, int frame_count) {
  if (!(from_fps > 0.0) || !(to_fps > 0.0))
    throw Error("resample plants: frame rates must be positive");
  if (from_fps == to_fps) return plants;
  std::vector<FootPlant> out;
  const double r = to_fps / from_fps;
  for (FootPlant p : plants) {
    const int first = std::max(0, int(std::ceil(p.first_frame * r - 1e-9)));
    const int last = std::min(frame_count - 1, int(std::floor(p.last_frame * r + 1e-9)));
    if (last < first) continue;
    const double start = p.lift_off - p.last_frame / from_fps;  // the frames' start time
    const double lo = start + first / to_fps, hi = start + last / to_fps;
    p.first_frame = first;
    p.last_frame = last;
    p.heel_strike = std::clamp(p.heel_strike, lo, hi);
    p.toe_strike = std::clamp(p.toe_strike, lo, hi);
    p.lift_off = hi;
    out.push_back(p);
  }
  return out;
}

std::vector<char> planted_frames(const std::vector<FootPlant>& steps, int foot, int frame_count) {
  std::vector<char> out(frame_count, 0);
  for (const FootPlant& s : steps) {
    if (s.foot != foot) continue;
    for (int f = std::max(0, s.first_frame); f <= s.last_frame && f < frame_count; ++f) out[f] = 1;
  }
  return out;
}

HandleContacts handle_contacts(const FootPoints& feet, double fps, const FootstepCriteria& c) {
  HandleContacts out;
  for (int s = 0; s < 2; ++s) {
    out.heel[s] = point_contacts(feet.heel[s], fps, 0.0, c);
    out.ball[s] = point_contacts(feet.ball[s], fps, 0.0, c);
  }
  return out;
}

HandleContacts handle_contacts(const CharacterModel& model, const SampledFrames& frames,
                               const FootstepCriteria& c) {
  return handle_contacts(foot_points(model, frames), frames.fps, c);
}

double max_plant_skate(const CharacterModel& model, const SampledFrames& frames,
                       const std::vector<FootPlant>& plants, const HandleContacts& contacts) {
  const std::array<Leg, 2> legs = character_legs(model);
  const int n = model.bodypart_count();
  for (int s = 0; s < 2; ++s) {
    for (const std::vector<char>* c : {&contacts.heel[s], &contacts.ball[s]}) {
      if (int(c->size()) != frames.frame_count)
        throw Error(std::string("max_plant_skate: ") + (s ? "right " : "left ") +
                    (c == &contacts.heel[s] ? "heel" : "ball") + " contacts of " +
                    std::to_string(c->size()) + " frames for a motion of " +
                    std::to_string(frames.frame_count));
    }
  }
  double worst = 0.0;
  Pose pose;
  for (const FootPlant& s : plants) {
    if (s.foot < 0 || s.foot > 1 || s.first_frame < 0 || s.last_frame >= frames.frame_count)
      throw Error("max_plant_skate: plant of frames " + std::to_string(s.first_frame) + ".." +
                  std::to_string(s.last_frame) + " lies outside the " +
                  std::to_string(frames.frame_count) + " frames");
    const Handle& heel = *legs[s.foot].heel;
    const Handle& ball = *legs[s.foot].ball;
    const std::vector<char>& hc = contacts.heel[s.foot];
    const std::vector<char>& bc = contacts.ball[s.foot];
    Vec3 last_heel{0.0}, last_ball{0.0};
    for (int f = s.first_frame; f <= s.last_frame; ++f) {
      sampled_pose(frames, f, n, pose);
      const Vec3 h = handle_position(model, pose, heel), b = handle_position(model, pose, ball);
      if (f > s.first_frame && hc[f - 1] && hc[f])
        worst = std::max(worst, double(glm::length(h - last_heel)));
      if (f > s.first_frame && bc[f - 1] && bc[f])
        worst = std::max(worst, double(glm::length(b - last_ball)));
      last_heel = h;
      last_ball = b;
    }
  }
  return worst;
}

double max_plant_skate(const CharacterModel& model, const SampledFrames& frames,
                       const std::vector<FootPlant>& plants) {
  return max_plant_skate(model, frames, plants, handle_contacts(model, frames));
}

double lowest_point(const Bodypart& part, const Transform& world) {
  return lowest_point(part.shape, world);
}

double foot_lowest_point(const CharacterModel& model, std::span<const Transform> world, int foot) {
  const Leg leg = character_legs(model)[foot];
  const double sole = lowest_point(model.bodypart(leg.foot), world[leg.foot]);
  return leg.toes < 0 ? sole
                      : std::min(sole, lowest_point(model.bodypart(leg.toes), world[leg.toes]));
}

void sampled_pose(const SampledFrames& frames, int frame, int n, Pose& out) {
  out.root = frames.root[frame];
  const Vec3* r = frames.rotations.data() + size_t(frame) * n;
  for (int b = 0; b < n; ++b) out.rotations[b] = quat_exp(r[b]);
}

}  // namespace shaker

#include "io/import_quality.h"

#include <array>

#include "io/legs.h"

namespace shaker {

HandleContacts own_contacts(const CharacterModel& model, const SampledFrames& frames) {
  HandleContacts touch = handle_contacts(model, frames);
  const std::vector<FootPlant> plants = detect_footsteps(model, frames);
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> planted = planted_frames(plants, foot, frames.frame_count);
    for (int f = 0; f < frames.frame_count; ++f) {
      touch.heel[foot][f] &= planted[f];
      touch.ball[foot][f] &= planted[f];
    }
  }
  return touch;
}

std::vector<quality::Plant> contact_plants(const CharacterModel& model,
                                           const HandleContacts& contacts) {
  const std::array<Leg, 2> legs = character_legs(model);
  std::vector<quality::Plant> plants;
  auto runs = [&](const Handle& h, const std::vector<char>& on) {
    const int n = int(on.size());
    for (int f = 0; f < n;) {
      if (!on[f]) {
        ++f;
        continue;
      }
      int last = f;
      while (last + 1 < n && on[last + 1]) ++last;
      if (last > f) plants.push_back({h.name, f, last});
      f = last + 1;
    }
  };
  for (int foot = 0; foot < 2; ++foot) {
    runs(*legs[foot].heel, contacts.heel[foot]);
    runs(*legs[foot].ball, contacts.ball[foot]);
  }
  return plants;
}

quality::MotionFrames quality_frames(const CharacterModel& model, const SampledFrames& frames) {
  quality::MotionFrames m{&model, frames.fps, frames.start, {}};
  m.poses.resize(frames.frame_count);
  for (int f = 0; f < frames.frame_count; ++f)
    sampled_pose(frames, f, model.bodypart_count(), m.poses[f]);
  return m;
}

quality::Metrics imported_quality(const CharacterModel& model, const SampledFrames& frames) {
  const std::vector<quality::Plant> plants = contact_plants(model, own_contacts(model, frames));
  return quality::measure_motion(quality_frames(model, frames), plants, {});
}

}  // namespace shaker

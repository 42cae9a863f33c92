#include "io/contact_labels.h"

#include "core/error.h"
#include "io/legs.h"
#include "io/number_text.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

HandleContacts contact_labels(const CharacterModel& model, const SampledFrames& frames,
                              const std::vector<FootPlant>& plants) {
  HandleContacts touch = handle_contacts(model, frames);
  for (const FootPlant& p : plants) {
    if (p.foot < 0 || p.foot > 1 || p.first_frame < 0 || p.last_frame >= frames.frame_count ||
        p.first_frame > p.last_frame)
      throw Error("contact labels: a plant of frames " + std::to_string(p.first_frame) + ".." +
                  std::to_string(p.last_frame) + " lies outside the " +
                  std::to_string(frames.frame_count) + " frames");
  }
  const std::array<Leg, 2> legs = character_legs(model);
  Pose pose;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> planted = planted_frames(plants, foot, frames.frame_count);
    for (int f = 0; f < frames.frame_count; ++f) {
      touch.heel[foot][f] &= planted[f];
      touch.ball[foot][f] &= planted[f];
      if (!planted[f] || touch.heel[foot][f] || touch.ball[foot][f]) continue;
      sampled_pose(frames, f, model.bodypart_count(), pose);
      const bool heel_lower = handle_position(model, pose, *legs[foot].heel).y <=
                              handle_position(model, pose, *legs[foot].ball).y;
      (heel_lower ? touch.heel : touch.ball)[foot][f] = 1;
    }
  }
  return touch;
}

std::vector<FootPlant> with_labelled_strikes(const std::vector<FootPlant>& plants,
                                             const HandleContacts& labels, double fps,
                                             double start) {
  std::vector<FootPlant> out = plants;
  for (FootPlant& p : out) {
    const std::vector<char>& heel = labels.heel[p.foot];
    const std::vector<char>& ball = labels.ball[p.foot];
    auto first = [&](const std::vector<char>& on) {
      for (int f = p.first_frame; f <= p.last_frame && f < int(on.size()); ++f)
        if (on[f]) return f;
      return p.first_frame;
    };
    p.heel_strike = start + first(heel) / fps;
    p.toe_strike = start + first(ball) / fps;
  }
  return out;
}

std::string format_contacts_csv(const HandleContacts& labels, double fps, double start) {
  std::string s = "frame,time,L_Foot.heel,L_Foot.ball,R_Foot.heel,R_Foot.ball\n";
  const size_t n = labels.heel[0].size();
  for (size_t f = 0; f < n; ++f) {
    s += std::to_string(f) + ',';
    append_number(s, start + double(f) / fps);
    for (int foot = 0; foot < 2; ++foot) {
      s += labels.heel[foot][f] ? ",1" : ",0";
      s += labels.ball[foot][f] ? ",1" : ",0";
    }
    s += '\n';
  }
  return s;
}

}  // namespace shaker

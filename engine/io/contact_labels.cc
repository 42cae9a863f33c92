#include "io/contact_labels.h"

#include "core/error.h"
#include "io/number_text.h"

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
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<char> planted = planted_frames(plants, foot, frames.frame_count);
    for (int f = 0; f < frames.frame_count; ++f) {
      touch.heel[foot][f] &= planted[f];
      touch.ball[foot][f] &= planted[f];
    }
  }
  return touch;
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

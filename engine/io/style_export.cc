#include "io/style_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "skeleton/dofs.h"
#include "style/base_motion_clip.h"

namespace shaker {

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_name_char(char c) { return is_letter(c) || (c >= '0' && c <= '9') || c == '-' || c == '_'; }

}  // namespace

std::vector<Footstep> style_footsteps(const CharacterModel& model,
                                      const std::vector<FootPlant>& plants,
                                      const SampledFrames& frames) {
  const int foot_part[2] = {model.bodypart_index("L_Foot"), model.bodypart_index("R_Foot")};
  const double fps = frames.fps;
  // A plant's strike as a frame index, at most the frame before its lift-off.
  auto strike_frame = [&](const FootPlant& p, double t) {
    const int f = int(std::lround((t - frames.start) * fps));
    return std::max(p.first_frame, std::min(f, p.last_frame - 1));
  };
  std::vector<Footstep> out;
  for (int foot = 0; foot < 2; ++foot) {
    std::vector<const FootPlant*> ps;
    for (const FootPlant& p : plants)
      if (p.foot == foot && p.last_frame > p.first_frame) ps.push_back(&p);
    auto with_strikes = [&](Footstep s, const FootPlant* p) {
      if (p) {
        s.heel_strike = strike_frame(*p, p->heel_strike) / fps;
        s.toe_strike = strike_frame(*p, p->toe_strike) / fps;
      }
      return s;
    };
    for (size_t i = 0; i < ps.size(); ++i) {
      const FootPlant* p = ps[i];
      Footstep s;
      s.foot = foot_part[foot];
      if (i == 0 && p->first_frame > 0) out.push_back(with_strikes(s, p));
      if (p->last_frame >= frames.frame_count - 1) {
        if (i == 0 && p->first_frame == 0) out.push_back({foot_part[foot], std::nullopt, 0.0, 0.0});
        continue;
      }
      s.lift_off = p->last_frame / fps;
      out.push_back(with_strikes(s, i + 1 < ps.size() ? ps[i + 1] : nullptr));
    }
  }
  return out;
}

std::string format_style_footsteps(const CharacterModel& model,
                                   const std::vector<Footstep>& steps) {
  auto time = [](const std::optional<double>& t) {
    if (!t) return std::string("none");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", *t);
    return std::string(buf);
  };
  std::string out;
  for (const Footstep& s : steps)
    out += "footstep " + model.bodypart(s.foot).name + " lift-off " + time(s.lift_off) +
           " heel-strike " + time(s.heel_strike) + " toe-strike " + time(s.toe_strike) + "\n";
  return out;
}

std::string style_name_from(std::string_view stem) {
  std::string n;
  for (char c : stem) n += is_name_char(c) ? c : '_';
  if (n.empty() || !is_letter(n[0])) n = "bvh_" + n;
  return n.substr(0, 64);
}

Style imported_style(const CharacterModel& model, const SampledFrames& frames,
                     const std::vector<FootPlant>& plants, const std::string& name) {
  if (name.empty() || name.size() > 64 || !is_letter(name[0]) ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") !=
          std::string::npos)
    throw Error("imported style: expected a style name, found '" + name + "'");
  if (frames.frame_count < 2)
    throw Error("imported style: expected at least two frames, found " +
                std::to_string(frames.frame_count));
  Style s;
  s.name = name;
  s.motion_model = "imported";
  s.character = model.class_name();
  BaseMotion b;
  b.name = name;
  b.fps = frames.fps;
  b.key_times = {{"start", 0.0}, {"end", (frames.frame_count - 1) / frames.fps}};
  b.footsteps = style_footsteps(model, plants, frames);
  b.sampled.channels = all_channels(model);
  b.sampled.frames.reserve(frames.frame_count);
  Pose pose;
  for (int f = 0; f < frames.frame_count; ++f) {
    sampled_pose(frames, f, model.bodypart_count(), pose);
    clamp_pose(model, pose);
    b.sampled.frames.push_back(frame_from_pose(model, pose, b.sampled.channels));
  }
  s.base_motions.push_back(std::move(b));
  return s;
}

}  // namespace shaker

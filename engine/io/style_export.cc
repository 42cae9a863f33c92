#include "io/style_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/error.h"
#include "skeleton/dofs.h"
#include "style/base_motion_clip.h"
#include "style/style_validator.h"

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

namespace {

bool is_name(const std::string& n) {
  return !n.empty() && n.size() <= 64 && is_letter(n[0]) &&
         std::all_of(n.begin(), n.end(), is_name_char);
}

// The plant's time t moved by `shift` and kept within its frames.
double cut_time(double t, double shift, int first, int last, double fps) {
  return std::clamp(t - shift, first / fps, last / fps);
}

std::vector<KeyTime> spread_key_times(const std::vector<std::string>& names, int frame_count,
                                      double fps) {
  std::vector<KeyTime> out;
  const double last = double(frame_count - 1), n = double(names.size() - 1);
  for (size_t i = 0; i < names.size(); ++i) {
    out.push_back({names[i], std::round(double(i) * last / n) / fps});
  }
  return out;
}

void check_export(const SampledFrames& frames, const std::string& name,
                  const ImportedStyleOptions& o) {
  if (!is_name(name))
    throw Error("imported style: expected a style name, found " + describe_token(name));
  if (!is_name(o.motion_model)) {
    throw Error("imported style: expected a motion-model name, found " +
                describe_token(o.motion_model));
  }
  if (frames.frame_count < 2)
    throw Error("imported style: expected at least two frames, found " +
                std::to_string(frames.frame_count));
  if (o.key_times.size() < 2) {
    throw Error("imported style: expected at least two key-time names, found " +
                std::to_string(o.key_times.size()));
  }
  if (size_t(frames.frame_count) < o.key_times.size()) {
    throw Error("imported style: expected at least one frame per key-time (" +
                std::to_string(o.key_times.size()) + "), found " +
                std::to_string(frames.frame_count) + " frames");
  }
}

}  // namespace

MotionSegment cut_segment(const SampledFrames& frames, const std::vector<FootPlant>& plants,
                          double from, double to) {
  const double fps = frames.fps;
  const int first = std::max(0, int(std::ceil((from - frames.start) * fps - 1e-6)));
  const int last =
      std::min(frames.frame_count - 1, int(std::floor((to - frames.start) * fps + 1e-6)));
  if (!(std::isfinite(from) && std::isfinite(to)) || last - first < 1) {
    throw Error("expected a segment of at least two frames, found " +
                std::to_string(std::max(0, last - first + 1)) + " (the motion has " +
                format_number(std::round(fps * 1000.0) / 1000.0) + " frames per second)");
  }
  MotionSegment out;
  out.frames = frames;
  out.frames.start = 0.0;
  out.frames.frame_count = last - first + 1;
  out.frames.root.assign(frames.root.begin() + first, frames.root.begin() + last + 1);
  const size_t n = frames.rotations.size() / size_t(frames.frame_count);
  out.frames.rotations.assign(frames.rotations.begin() + first * n,
                              frames.rotations.begin() + (last + 1) * n);
  const double shift = frames.start + first / fps;
  for (FootPlant p : plants) {
    if (p.last_frame < first || p.first_frame > last) continue;
    p.first_frame = std::max(p.first_frame, first) - first;
    p.last_frame = std::min(p.last_frame, last) - first;
    for (double* t : {&p.heel_strike, &p.toe_strike, &p.lift_off}) {
      *t = cut_time(*t, shift, p.first_frame, p.last_frame, fps);
    }
    out.plants.push_back(p);
  }
  return out;
}

ImportedStyleOptions imported_style_options(const std::string& motion_model) {
  if (!is_name(motion_model)) {
    throw Error(
        "expected a motion-model name (a letter, then letters, digits, '-' or '_'), "
        "found " +
        describe_token(motion_model));
  }
  ImportedStyleOptions o;
  o.motion_model = motion_model;
  if (const auto r = find_motion_model_requirements(motion_model); r && r->key_times.size() >= 2) {
    o.key_times = r->key_times;
  }
  return o;
}

Style imported_style(const CharacterModel& model, const SampledFrames& frames,
                     const std::vector<FootPlant>& plants, const std::string& name,
                     const ImportedStyleOptions& options) {
  check_export(frames, name, options);
  Style s;
  s.name = name;
  s.motion_model = options.motion_model;
  s.character = model.class_name();
  BaseMotion b;
  b.name = name;
  b.fps = frames.fps;
  b.key_times = spread_key_times(options.key_times, frames.frame_count, frames.fps);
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

bool is_cmu_capture(std::string_view path, std::string_view joint_map) {
  if (joint_map == "cgspeed-motionbuilder" || joint_map == "cgspeed-3dsmax" ||
      joint_map == "cmu-asf") {
    return true;
  }
  const std::filesystem::path p{std::string(path)};
  for (const std::filesystem::path& part : p.parent_path()) {
    if (part == "cmu") return true;
  }
  // SUBJECT_TRIAL: digits, an underscore, digits.
  const std::string stem = p.stem().string();
  const size_t u = stem.find('_');
  auto digits = [](std::string_view d) {
    return !d.empty() &&
           std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  return u != std::string::npos && digits(std::string_view(stem).substr(0, u)) &&
         digits(std::string_view(stem).substr(u + 1));
}

}  // namespace shaker

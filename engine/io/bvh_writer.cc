#include "io/bvh_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "clip/recorder.h"
#include "core/error.h"
#include "core/text_file.h"

namespace shaker {

namespace {

void number(std::string& s, double v, int decimals = 6) {
  char buf[48];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000000"
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  s += buf;
}

// The frames to the nanometre (metres, and degrees to 1e-8: 0.2 nm a metre out): at 1 um and
// 1e-6 degrees a still foot's sub-millimetre steps, read back, moved pop ratios by up to 3e-3
// (05_03's eyes at 120 fps), more than the clean's repairs leave between it and the capture.
constexpr int kRootDecimals = 9;
constexpr int kAngleDecimals = 8;

void vec(std::string& s, const Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    s += ' ';
    number(s, v[k]);
  }
}

void joint(std::string& s, const CharacterModel& m, int b, int depth) {
  const std::string indent(depth, '\t');
  const Bodypart& p = m.bodypart(b);
  if (b == 0) {
    s += "ROOT " + p.name + "\n{\n\tOFFSET 0.000000 0.000000 0.000000\n";
    s += "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  } else {
    s += indent + "JOINT " + p.name + "\n" + indent + "{\n" + indent + "\tOFFSET";
    vec(s, p.offset);
    s += "\n" + indent + "\tCHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  bool leaf = true;
  for (int c = b + 1; c < m.bodypart_count(); ++c) {
    if (m.bodypart(c).parent != b) continue;
    leaf = false;
    joint(s, m, c, depth + 1);
  }
  if (leaf) {
    // The retargeter reads a leaf's direction from its End Site; the solid's centre is the
    // direction our own importer uses for leaves, so a round trip needs no alignment.
    const Vec3 end = glm::length(p.shape.centre) > 1e-9 ? p.shape.centre : Vec3(0, 0.1, 0);
    s += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET";
    vec(s, end);
    s += "\n" + indent + "\t}\n";
  }
  s += indent + "}\n";
}

}  // namespace

Vec3 euler_zxy(const Quat& q) {
  const Mat3 r = glm::mat3_cast(glm::normalize(q));
  auto at = [&](int row, int col) { return r[col][row]; };  // GLM is column-major
  const double sx = std::clamp(at(2, 1), -1.0, 1.0);
  const double x = std::asin(sx);
  if (std::abs(sx) < 1.0 - 1e-12) {
    return Vec3(x, std::atan2(-at(2, 0), at(2, 2)), std::atan2(-at(0, 1), at(1, 1)));
  }
  // Gimbal lock (x = +-90 degrees): only z + y or z - y is defined; put it all in z.
  return Vec3(x, 0.0, std::atan2(at(1, 0), at(0, 0)));
}

Vec3 euler_zxy_near(const Quat& q, const Vec3& previous) {
  const Vec3 e = euler_zxy(q);
  auto toward = [&](Vec3 v) {
    for (int k = 0; k < 3; ++k) v[k] = previous[k] + std::remainder(v[k] - previous[k], 2.0 * kPi);
    return v;
  };
  const Vec3 a = toward(e), b = toward(Vec3(kPi - e.x, e.y + kPi, e.z + kPi));
  return glm::dot(a - previous, a - previous) <= glm::dot(b - previous, b - previous) ? a : b;
}

std::string format_bvh(const CharacterModel& m, const SampledFrames& frames) {
  const int n = m.bodypart_count();
  if (frames.frame_count < 1 || int(frames.rotations.size()) != frames.frame_count * n ||
      int(frames.root.size()) != frames.frame_count)
    throw Error("BVH export: the frames do not match character '" + m.class_name() + "'");
  std::string s = "HIERARCHY\n";
  joint(s, m, 0, 0);
  s += "MOTION\nFrames: " + std::to_string(frames.frame_count) + "\nFrame Time: ";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", 1.0 / frames.fps);
  s += buf;
  s += "\n";
  s.reserve(s.size() + size_t(frames.frame_count) * (n * 3 + 3) * 14);
  std::vector<Vec3> angles(n);  // each bodypart's previous frame's Euler angles
  for (int f = 0; f < frames.frame_count; ++f) {
    const Vec3& root = frames.root[f];
    number(s, root.x, kRootDecimals);
    for (int k = 1; k < 3; ++k) {
      s += ' ';
      number(s, root[k], kRootDecimals);
    }
    for (int b = 0; b < n; ++b) {
      const Quat q = quat_exp(frames.rotations[size_t(f) * n + b]);
      angles[b] = f == 0 ? euler_zxy(q) : euler_zxy_near(q, angles[b]);
      const Vec3 e = angles[b] * kRadToDeg;
      for (const double v : {e.z, e.x, e.y}) {
        s += ' ';
        number(s, v, kAngleDecimals);
      }
    }
    s += '\n';
  }
  return s;
}

std::string format_bvh(const Clip& clip, double fps) {
  const TimeInterval span = clip.interval();
  if (!(fps > 0.0) || !std::isfinite(span.duration()))
    throw Error("BVH export needs a positive frame rate and a finite clip");
  const int count = int(std::floor(span.duration() * fps + 1e-9)) + 1;
  FrameRecorder rec(clip.model(), fps, span.start, count, clip.model().all_groups());
  rec.record_clip(clip);
  return format_bvh(clip.model(), rec.finish()->frames());
}

void write_bvh_file(const std::string& path, const std::string& text) {
  write_text_file(path, text, "BVH");
}

}  // namespace shaker

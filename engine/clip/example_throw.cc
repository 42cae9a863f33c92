#include "clip/example_throw.h"

#include <cmath>

#include "clip/blend.h"
#include "clip/mix.h"
#include "clip/pivot.h"
#include "clip/sampled_primitive.h"
#include "clip/space_warp.h"
#include "clip/time_warp.h"

namespace shaker {

namespace {

// 1.6 s of a throw-like swing at 50 fps; `variant` changes amplitudes, timing and placement.
ClipPtr base_motion(const CharacterModel& m, int variant) {
  SampledFrames f;
  f.fps = 50.0;
  f.frame_count = 81 + 5 * variant;
  f.groups = m.all_groups();
  const double dur = (f.frame_count - 1) / f.fps;
  const Quat facing = axis_angle(Vec3(0, 1, 0), 0.3 * variant - 0.4);
  for (int i = 0; i < f.frame_count; ++i) {
    const double s = i / f.fps / dur;  // 0..1 through the throw
    f.root.push_back(Vec3(0.2 * variant, 1.0 - 0.05 * std::sin(kPi * s), 0.4 * s - 0.1 * variant));
    for (int b = 0; b < m.bodypart_count(); ++b) {
      const Vec3 axis =
          glm::normalize(Vec3(std::sin(1.3 * b + 1.0), std::cos(0.7 * b), std::sin(2.1 * b)));
      const double amp = (0.2 + 0.1 * variant) * (1.0 + 0.5 * std::sin(0.9 * b));
      Quat q = quat_exp(axis * (amp * std::sin(2.0 * kPi * s + 0.3 * b + 0.2 * variant)));
      if (b == 0) q = facing * q;
      f.rotations.push_back(quat_log(q));
    }
  }
  return std::make_shared<const SampledPrimitive>(m, std::move(f));
}

}  // namespace

std::array<ClipPtr, 4> make_example_throw_bases(const CharacterModel& m) {
  return {base_motion(m, 0), base_motion(m, 1), base_motion(m, 2), base_motion(m, 3)};
}

ClipPtr make_example_throw(const std::array<ClipPtr, 4>& bases) {
  const CharacterModel& m = bases[0]->model();
  const double dur = 1.6;
  // Canonical key-times of the throw: windup, release, follow-through.
  const double windup = 0.5, release = 0.9, follow = 1.2;
  ClipPtr aligned[4];
  for (int v = 0; v < 4; ++v) {
    const ClipPtr& raw = bases[v];                             // layer 1
    const ClipPtr resampled = make_time_scale(raw, 0.0, dur);  // layer 2
    const Vec3 start = resampled->translation(0.0);
    const Quat facing = resampled->rotation(0, 0.0);
    // Layer 3: turn the start about its own position to face +z from the origin.
    const Vec3 ground(start.x, 0.0, start.z);
    const Quat undo = glm::conjugate(Quat(facing.w, 0.0, facing.y, 0.0) /
                                     std::sqrt(facing.w * facing.w + facing.y * facing.y));
    const ClipPtr placed = make_pivot(resampled, ground, undo, Vec3(0.0));
    // Layer 4: each base motion's own key-times onto the canonical ones.
    const double d = 0.04 * (v - 1.5);
    aligned[v] = make_time_warp(placed, {{0.0, 0.0},
                                         {windup + d, windup},
                                         {release - d, release},
                                         {follow + 0.5 * d, follow},
                                         {dur, dur}});
  }
  // Layers 5-6: distance between near and far, then elevation towards up.
  const ClipPtr distance = make_mix(aligned[0], aligned[1], uniform_weights(m, 0.35));
  const ClipPtr elevated = make_mix(distance, aligned[2], uniform_weights(m, 0.25));
  // Layers 7-8: facing the start direction, stepping into the throwing direction.
  const Vec3 spot(2.0, 0.0, -1.0);
  const ClipPtr initial = make_pivot(elevated, Vec3(0.0), axis_angle(Vec3(0, 1, 0), 0.2), spot);
  const ClipPtr target = make_pivot(elevated, Vec3(0.0), axis_angle(Vec3(0, 1, 0), 0.9), spot);
  BlendOptions step;
  step.start = 0.1;
  step.end = 0.6;
  const ClipPtr stepped = make_blend(initial, target, step);
  // Layer 9: the throwing arm and the head keyed at windup and release, zero elsewhere.
  SpaceWarpKeys keys;
  const GroupSet aimed = group_bit(m.bodypart(m.bodypart_index("R_Bicep")).group) |
                         group_bit(m.bodypart(m.bodypart_index("Head")).group);
  keys.zero(m, 0.0, aimed).zero(m, dur, aimed);
  for (const double t : {windup, release}) {
    for (int b = 0; b < m.bodypart_count(); ++b) {
      if (!has_group(aimed, m.bodypart(b).group)) continue;
      const Vec3 aim(0.3 * std::sin(b + t), 0.2 * std::cos(2.0 * b), 0.1 * t);
      keys.rotation(b, t, quat_exp(aim) * stepped->rotation(b, t), WarpTangents::kG1);
    }
  }
  const ClipPtr aimed_clip = make_space_warp(stepped, keys);
  // Layer 10: dilate windup..follow-through so the hand is faster at release.
  const ClipPtr timed = make_time_warp(
      aimed_clip, {{0.0, 0.0}, {windup, windup}, {follow, follow - 0.15}, {dur, dur - 0.15}});
  return timed;
}

}  // namespace shaker

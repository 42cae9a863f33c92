#include "io/retarget.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/floor_level.h"
#include "io/footsteps.h"
#include "io/frame_passes.h"
#include "io/frame_placement.h"
#include "io/leaf_calibration.h"
#include "io/legs.h"
#include "io/rest_alignment.h"
#include "io/source_pose.h"

namespace shaker {

Quat rotation_between(const Vec3& u, const Vec3& v) {
  const double d = glm::dot(u, v);
  if (d < -1.0 + 1e-12) {
    const Vec3 axis = std::abs(u.x) < 0.9 ? glm::normalize(glm::cross(u, Vec3(1, 0, 0)))
                                          : glm::normalize(glm::cross(u, Vec3(0, 1, 0)));
    return axis_angle(axis, kPi);
  }
  const Vec3 c = glm::cross(u, v);
  return glm::normalize(Quat(1.0 + d, c.x, c.y, c.z));
}

namespace {

double leg_length_units(const BvhMotion& m, const BoundJointMap& map,
                        const std::array<Leg, 2>& legs) {
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  double sum = 0.0;
  for (const Leg& leg : legs) {
    const int thigh = map.source[leg.thigh], shin = map.source[leg.shin];
    const int foot = map.source[leg.foot];
    sum += glm::length(rest[shin] - rest[thigh]) + glm::length(rest[foot] - rest[shin]);
  }
  return 0.5 * sum;
}

double target_leg_length(const CharacterModel& t, const std::array<Leg, 2>& legs) {
  double sum = 0.0;
  for (const Leg& leg : legs)
    sum += glm::length(t.bodypart(leg.shin).offset) + glm::length(t.bodypart(leg.foot).offset);
  return 0.5 * sum;
}

}  // namespace

namespace {

void start_report(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& target,
                  const RetargetOptions& options, RetargetReport& rep) {
  if (int(map.source.size()) != target.bodypart_count())
    throw Error("joint map bound to a different character");
  if (options.source_fps < 0.0 || !std::isfinite(options.source_fps))
    throw Error("the source frame rate must be positive");
  rep.map_name = map.name;
  rep.source_frames = m.frame_count;
  rep.source_fps = options.source_fps > 0.0 ? options.source_fps : 1.0 / m.frame_time;
  rep.dropped_frames = synthetic_lead_in_frames(m);
  rep.dropped_first_frame = rep.dropped_frames > 0;
  rep.clamping.assign(target.bodypart_count(), {});
}

// Metres per source unit: the ratio of the leg lengths.
double source_scale(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& target,
                    const std::array<Leg, 2>& legs) {
  const double units = leg_length_units(m, map, legs);
  if (!(units > 1e-6))
    throw Error(SourceLocation{m.source, 0, 0},
                "the source's legs (" + map.name + " map) have no length");
  return target_leg_length(target, legs) / units;
}

// The leaves whose zero may be calibrated from the motion (io/leaf_calibration.h): mapped, with
// a mapped parent, no children and no foot in their group (the toes bend with a foot we pitch),
// and not passing what their limits refuse to their parent (the head: its neck takes it).
std::vector<int> calibrated_leaves(const CharacterModel& t, const BoundJointMap& map,
                                   const std::array<Leg, 2>& legs,
                                   const std::vector<char>& pushes_up) {
  std::vector<char> parent(t.bodypart_count(), 0);
  for (int b = 1; b < t.bodypart_count(); ++b) parent[t.bodypart(b).parent] = 1;
  std::vector<int> out;
  for (int b = 1; b < t.bodypart_count(); ++b) {
    const int g = t.bodypart(b).group;
    if (parent[b] || pushes_up[b] || map.source[b] < 0 || map.source[t.bodypart(b).parent] < 0)
      continue;
    if (g == t.bodypart(legs[0].foot).group || g == t.bodypart(legs[1].foot).group) continue;
    out.push_back(b);
  }
  return out;
}

// The source's plants from its recorded feet (io/footsteps.h; each foot's points on one floor).
std::vector<FootPlant> source_plants(const std::array<std::vector<Vec3>, 2>& heel,
                                     const std::array<std::vector<Vec3>, 2>& ball,
                                     const RetargetReport& rep) {
  FootPoints feet{heel,
                  ball,
                  {rep.source_heel_height, rep.source_heel_height},
                  {rep.source_ball_height, rep.source_ball_height}};
  return detect_footsteps(feet, rep.source_fps, 0.0);
}

// The floor pass (io/frame_passes.h FloorPass): the source's feet over every frame give its
// floor, which levels the source and lifts it so its ankles stand as high above the floor as
// ours; the rotations of the joints above the feet are kept for the main pass.
FloorPass fit_floor(const SourceFeet& feet, int frames, double our_heel, SourcePoser& source,
                    FramePlacement& place, RetargetReport& rep) {
  const std::vector<int> joints = joints_and_ancestors(
      source.motion(), {feet.ball[0], feet.ball[1], feet.heel[0], feet.heel[1]});
  source.keep(joints, frames);
  std::array<std::vector<Vec3>, 2> heel, ball;
  for (int f = 0; f < frames; ++f) {
    source.pose(f, joints, true);
    for (int s = 0; s < 2; ++s) {
      heel[s].push_back(source.position[feet.heel[s]]);
      ball[s].push_back(source.position[feet.ball[s]]);
    }
  }
  const SourceFloor floor = fit_source_floor(heel, ball, rep.source_fps);
  source.level = floor.level;
  source.lift.y = our_heel - floor.heel_height;
  FloorPass shift;
  for (int s = 0; s < 2; ++s) {
    // Each foot stands on the floor: its ankle moved by its own floor's difference from theirs.
    place.foot_lift[s] = floor.heel_height - floor.heel_heights[s];
    place.ball_lift[s] = place.our_ball - floor.ball_heights[s] - source.lift.y;
    shift.heel[s] = place.foot_lift[s];
    shift.ball[s] = floor.ball_height - floor.ball_heights[s];
  }
  place.floor_known = true;
  rep.floor_tilt_degrees = floor.tilt_degrees;
  rep.floor_height = -source.lift.y;
  rep.source_heel_height = floor.heel_height + source.lift.y;
  rep.source_ball_height = floor.ball_height + source.lift.y;
  for (int s = 0; s < 2; ++s) {
    for (Vec3& p : heel[s]) p = floor.level * p + source.lift + Vec3(0, shift.heel[s], 0);
    for (Vec3& p : ball[s]) p = floor.level * p + source.lift + Vec3(0, shift.ball[s], 0);
  }
  shift.plants = source_plants(heel, ball, rep);
  return shift;
}

// Leaves beyond their limits in most frames have their alignment turned from the motion
// (io/leaf_calibration.h) and are placed again: nothing hangs below a leaf.
void calibrate_leaves(const std::vector<int>& leaves,
                      const std::vector<std::vector<Quat>>& placed_from,
                      const FramePlacement& place, Retargeted& out) {
  const int n = place.target.bodypart_count();
  for (size_t i = 0; i < leaves.size(); ++i) {
    const int b = leaves[i];
    const Quat turn = leaf_calibration(place.target.bodypart(b).joint, placed_from[i]);
    out.report.leaf_calibration_degrees[b] = angle_between(turn, identity_quat()) * kRadToDeg;
    if (turn == identity_quat()) continue;
    ClampStats& stats = out.report.clamping[b];
    stats = {};
    for (size_t f = 0; f < placed_from[i].size(); ++f) {
      double moved = -1.0;
      const Quat local = place.limited(b, glm::normalize(placed_from[i][f] * turn), moved);
      out.frames.rotations[f * n + b] = quat_log(local);
      out.clamped[f] &= ~(uint64_t(1) << b);
      if (moved < 0.0) continue;
      out.clamped[f] |= uint64_t(1) << b;
      ++stats.frames;
      stats.max_degrees = std::max(stats.max_degrees, moved);
    }
  }
}

// Counts frame f's clamps into the report and the per-frame flags.
void tally_clamps(const double* moved, int n, int f, Retargeted& out) {
  for (int b = 0; b < n; ++b) {
    if (moved[b] < 0.0) continue;
    out.clamped[f] |= uint64_t(1) << b;
    ClampStats& c = out.report.clamping[b];
    ++c.frames;
    c.max_degrees = std::max(c.max_degrees, moved[b]);
  }
}

// Only the joints that drive something, and their ancestors (not the fingers, say).
std::vector<int> needed_joints(const BvhMotion& m, const BoundJointMap& map,
                               const SourceFeet& feet) {
  std::vector<int> ends = {feet.ball[0], feet.ball[1]};
  for (const int j : map.source)
    if (j >= 0) ends.push_back(j);
  return joints_and_ancestors(m, ends);
}

void total_clamps(RetargetReport& rep) {
  for (const ClampStats& cs : rep.clamping) {
    rep.clamped_joint_frames += cs.frames;
    rep.max_clamp_degrees = std::max(rep.max_clamp_degrees, cs.max_degrees);
  }
}

SampledFrames empty_frames(const CharacterModel& target, double fps, int frames) {
  SampledFrames sf;
  sf.fps = fps;
  sf.start = 0.0;
  sf.frame_count = frames;
  sf.groups = target.all_groups();
  sf.root.resize(frames);
  sf.rotations.resize(size_t(frames) * target.bodypart_count());
  return sf;
}

}  // namespace

Retargeted retarget(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& target,
                    const RetargetOptions& options) {
  Retargeted out;
  RetargetReport& rep = out.report;
  start_report(m, map, target, options, rep);
  const std::array<Leg, 2> legs = character_legs(target);
  const double scale = source_scale(m, map, target, legs);
  rep.metres_per_unit = scale;
  RestAlignment alignment = rest_alignment(m, map, target);
  rep.alignment_residual_degrees = alignment.residual_degrees;
  FramePlacement place(target, map, legs, std::move(alignment.rotation));

  const int first = rep.dropped_frames;
  const int frames = m.frame_count - first;
  out.frames = empty_frames(target, rep.source_fps, frames);
  const SourceFeet feet = source_feet(m, map, legs, bvh_rest_positions(m));
  for (int s = 0; s < 2; ++s) {
    out.source_heel[s].resize(frames);
    out.source_ball[s].resize(frames);
  }
  const std::vector<int> needed = needed_joints(m, map, feet);
  // Our heel and ball heights with the foot flat on the floor (the foot's solid at rest).
  const double our_heel = -lowest_point(target.bodypart(legs[0].foot), Transform{});
  place.our_ball = our_heel + place.ball_local[0].y;
  SourcePoser source(m, first, scale);
  const std::vector<int> leaves = calibrated_leaves(target, map, legs, place.pushes_up);
  FloorPass shift;
  if (options.level_floor) {
    shift = fit_floor(feet, frames, our_heel, source, place, rep);
  } else {
    rep.source_heel_height = our_heel;
    rep.source_ball_height = place.our_ball;
  }
  out.clamped.assign(frames, 0);
  const std::array<std::vector<char>, 2> planted = {planted_frames(shift.plants, 0, frames),
                                                    planted_frames(shift.plants, 1, frames)};
  PlacedFrames placed(frames, target.bodypart_count(), leaves.size());
  FramePass pass{planted, feet, shift, needed, leaves, source, place, placed, out};
  pass.place_all(frames, rep.source_fps);
  for (int f = 0; f < frames; ++f) tally_clamps(placed.moved_at(f), placed.bodyparts, f, out);
  rep.leaf_calibration_degrees.assign(target.bodypart_count(), 0.0);
  calibrate_leaves(leaves, placed.wanted, place, out);
  out.source_plants = options.level_floor ? std::move(shift.plants)
                                          : source_plants(out.source_heel, out.source_ball, rep);
  total_clamps(rep);
  return out;
}

}  // namespace shaker

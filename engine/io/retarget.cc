#include "io/retarget.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/floor_level.h"
#include "io/footsteps.h"
#include "io/leg_fit.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {}  // namespace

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

// The mean direction of the nearest descendants of joint j that are not at j itself (End Sites
// included): where a leaf segment of the source points at rest.
Vec3 descendant_direction(const BvhMotion& m, const std::vector<Vec3>& rest, int j) {
  std::vector<int> level = {j};
  for (int depth = 0; depth < 8 && !level.empty(); ++depth) {
    std::vector<int> next;
    for (int p : level) {
      for (size_t k = 0; k < m.joints.size(); ++k) {
        if (m.joints[k].parent == p) next.push_back(int(k));
      }
    }
    Vec3 sum(0.0);
    int n = 0;
    for (int k : next) {
      const Vec3 d = rest[k] - rest[j];
      if (glm::length(d) > 1e-9) {
        sum += glm::normalize(d);
        ++n;
      }
    }
    if (n > 0 && glm::length(sum) > 1e-9) return glm::normalize(sum);
    level = std::move(next);
  }
  return Vec3(0.0);
}

int part_parent(const CharacterModel& t, int b) { return t.bodypart(b).parent; }

// A[b]: rotates bodypart b's rest direction (ours) onto its source segment's rest direction, so
// that W_b = G_source * A_b points our segment where the source's points (its rest is the
// zero-rotation pose of its offsets, a T-pose for the CMU skeletons).
std::vector<Quat> rest_alignment(const BvhMotion& m, const BoundJointMap& map,
                                 const CharacterModel& target) {
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  const int n = target.bodypart_count();
  std::vector<Quat> align(n, identity_quat());
  for (int b = 1; b < n; ++b) {
    const int s = map.source[b];
    if (s < 0) {
      align[b] = align[part_parent(target, b)];
      continue;
    }
    int child = -1, mapped_child = -1;
    for (int c = b + 1; c < n; ++c) {
      if (target.bodypart(c).parent != b) continue;
      if (child < 0) child = c;
      if (mapped_child < 0 && map.source[c] >= 0) mapped_child = c;
    }
    if (mapped_child >= 0) child = mapped_child;
    Vec3 ours = child >= 0 ? target.bodypart(child).offset : target.bodypart(b).shape.centre;
    Vec3 theirs(0.0);
    if (mapped_child >= 0) {
      // From the source joint, or from its nearest ancestor away from it when the joint is a
      // zero-length bone at the segment's far end (the CMU wrist driving our forearm).
      const Vec3 end = rest[map.source[mapped_child]];
      for (int a = s; a >= 0 && glm::length(theirs) < 1e-9; a = m.joints[a].parent)
        theirs = end - rest[a];
    } else {
      theirs = descendant_direction(m, rest, s);
    }
    // Start from the parent's alignment and add the smallest turn that points our segment
    // along theirs: a twist or roll the rest poses share stays (the CMU zero pose rolls the
    // whole leg, foot included, 20 degrees outwards; the foot's own direction cannot show it).
    const Quat base = align[part_parent(target, b)];
    align[b] = base;
    if (glm::length(ours) < 1e-9 || glm::length(theirs) < 1e-9) continue;
    align[b] = glm::normalize(
        rotation_between(glm::normalize(base * ours), glm::normalize(theirs)) * base);
  }
  return align;
}

double leg_length_units(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& t) {
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  double sum = 0.0;
  for (const char* side : {"L_", "R_"}) {
    const std::string s(side);
    const int thigh = map.source[t.bodypart_index(s + "Thigh")];
    const int shin = map.source[t.bodypart_index(s + "Shin")];
    const int foot = map.source[t.bodypart_index(s + "Foot")];
    sum += glm::length(rest[shin] - rest[thigh]) + glm::length(rest[foot] - rest[shin]);
  }
  return 0.5 * sum;
}

double target_leg_length(const CharacterModel& t) {
  double sum = 0.0;
  for (const char* side : {"L_", "R_"}) {
    const std::string s(side);
    sum += glm::length(t.bodypart(t.bodypart_index(s + "Shin")).offset) +
           glm::length(t.bodypart(t.bodypart_index(s + "Foot")).offset);
  }
  return 0.5 * sum;
}

bool is_whole(double v) { return v == std::floor(v); }

}  // namespace

bool has_synthetic_first_frame(const BvhMotion& m) {
  if (m.frame_count < 2 || m.joints.empty()) return false;
  const double* f0 = m.frame(0);
  const double* f1 = m.frame(1);
  bool any_nonzero = false;
  for (const BvhJoint& j : m.joints) {
    for (size_t i = 0; i < j.channels.size(); ++i) {
      const int c = j.first_channel + int(i);
      const bool rotation = int(j.channels[i]) >= 3;
      if (j.parent < 0) {
        if (rotation ? f0[c] != 0.0 : f0[c] != f1[c]) return false;
      } else if (rotation) {
        if (!is_whole(f0[c])) return false;
        any_nonzero |= f0[c] != 0.0;
      }
    }
  }
  return any_nonzero;
}

Retargeted retarget(const BvhMotion& m, const BoundJointMap& map, const CharacterModel& target,
                    const RetargetOptions& options) {
  const int n = target.bodypart_count();
  if (int(map.source.size()) != n) throw Error("joint map bound to a different character");
  if (options.source_fps < 0.0 || !std::isfinite(options.source_fps))
    throw Error("the source frame rate must be positive");
  Retargeted out;
  RetargetReport& rep = out.report;
  rep.map_name = map.name;
  rep.source_frames = m.frame_count;
  rep.source_fps = options.source_fps > 0.0 ? options.source_fps : 1.0 / m.frame_time;
  rep.dropped_first_frame = has_synthetic_first_frame(m);
  const double units = leg_length_units(m, map, target);
  if (!(units > 1e-6))
    throw Error(SourceLocation{m.source, 0, 0},
                "the source's legs (" + map.name + " map) have no length");
  const double scale = target_leg_length(target) / units;
  rep.metres_per_unit = scale;
  rep.clamping.assign(n, {});
  const std::vector<Quat> align = rest_alignment(m, map, target);

  const int first = rep.dropped_first_frame ? 1 : 0;
  const int frames = m.frame_count - first;
  SampledFrames& sf = out.frames;
  sf.fps = rep.source_fps;
  sf.start = 0.0;
  sf.frame_count = frames;
  sf.groups = target.all_groups();
  sf.root.resize(frames);
  sf.rotations.resize(size_t(frames) * n);

  const int J = int(m.joints.size());
  std::vector<Quat> global(J);
  std::vector<Vec3> position(J);
  std::array<int, 2> heel_joint{}, ball_joint{};
  const std::vector<Vec3> rest = bvh_rest_positions(m);
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "L_" : "R_";
    heel_joint[s] = map.source[target.bodypart_index(side + "Foot")];
    const int toes = target.find_bodypart(side + "Toes");
    ball_joint[s] = toes >= 0 ? map.source[toes] : -1;
    if (ball_joint[s] < 0) {  // no toe joint: the foot's first descendant away from the ankle
      for (int k = heel_joint[s] + 1; k < J && ball_joint[s] < 0; ++k) {
        int p = k;
        while (p >= 0 && p != heel_joint[s]) p = m.joints[p].parent;
        if (p == heel_joint[s] && glm::length(rest[k] - rest[heel_joint[s]]) > 1e-9)
          ball_joint[s] = k;
      }
      if (ball_joint[s] < 0) ball_joint[s] = heel_joint[s];
    }
    out.source_heel[s].resize(frames);
    out.source_ball[s].resize(frames);
  }

  // Legs are fitted so our ankles land on the source's (scaled) ankles; the rest of the body
  // follows the source's segment directions.
  std::array<int, 2> thigh{}, shin{}, foot{};
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "L_" : "R_";
    thigh[s] = target.bodypart_index(side + "Thigh");
    shin[s] = target.bodypart_index(side + "Shin");
    foot[s] = target.bodypart_index(side + "Foot");
    if (target.bodypart(shin[s]).parent != thigh[s] || target.bodypart(foot[s]).parent != shin[s] ||
        target.bodypart(shin[s]).joint.type != JointType::kHinge)
      throw Error("retarget: " + side + "Thigh, Shin (a hinge) and Foot must form a chain");
  }
  // Only the joints that drive something, and their ancestors (not the fingers, say).
  std::vector<int> needed;
  {
    std::vector<char> mark(J, 0);
    auto up = [&](int j) {
      for (; j >= 0 && !mark[j]; j = m.joints[j].parent) mark[j] = 1;
    };
    for (int b = 0; b < n; ++b)
      if (map.source[b] >= 0) up(map.source[b]);
    for (int s = 0; s < 2; ++s) up(ball_joint[s]);
    for (int j = 0; j < J; ++j)
      if (mark[j]) needed.push_back(j);
  }
  // Toes hinged to the feet, kept out of the floor.
  std::array<int, 2> toes{-1, -1};
  for (int s = 0; s < 2; ++s) {
    const int t = target.find_bodypart(s == 0 ? "L_Toes" : "R_Toes");
    if (t >= 0 && target.bodypart(t).parent == foot[s] &&
        target.bodypart(t).joint.type == JointType::kHinge)
      toes[s] = t;
  }
  // Our ball in the foot frame: the toes joint (or, without toes, the foot's solid's front).
  std::array<Vec3, 2> ball_local{};
  for (int s = 0; s < 2; ++s) {
    const Shape& sh = target.bodypart(foot[s]).shape;
    ball_local[s] = toes[s] >= 0 ? target.bodypart(toes[s]).offset
                                 : sh.centre + Vec3(0.0, 0.0, 0.5 * sh.extent.z);
  }
  const Vec3 hip_mid = 0.5 * (target.bodypart(thigh[0]).offset + target.bodypart(thigh[1]).offset);
  std::vector<Quat> achieved(n);
  std::vector<Vec3> at(n);  // world positions of our joint centres
  out.clamped.assign(frames, 0);
  // Per frame, how far the limits moved each bodypart (< 0: not at all); a leg placed again
  // overwrites its first try, so only the placement kept is counted.
  std::vector<double> moved(n);
  auto place = [&](int b, const Quat& wanted_local) {
    const Bodypart& part = target.bodypart(b);
    double d[3];
    joint_from_quat(part.joint, wanted_local, d);
    // A ball joint expresses every rotation: only the other joints lose something.
    const Quat projected = part.joint.type == JointType::kBallSocket
                               ? canonical(glm::normalize(wanted_local))
                               : joint_to_quat(part.joint, d);
    Quat local = projected;
    moved[b] = -1.0;
    if (joint_clamp(part.joint, d)) {
      local = joint_to_quat(part.joint, d);
      moved[b] = angle_between(projected, local) * kRadToDeg;
    }
    achieved[b] = achieved[part.parent] * local;
    at[b] = at[part.parent] + achieved[part.parent] * part.offset;
    return local;
  };
  // The source's world frame in our metres, its floor levelled, and raised by `lift` so its
  // ankles stand as high above the floor as ours.
  Quat level = identity_quat();
  Vec3 lift(0.0);
  // The floor pass's local rotations of the joints above the feet, frame-major, kept for the
  // main pass (slot[j] is joint j's place in a frame, -1 for the others).
  std::vector<Quat> kept;
  std::vector<int> slot(J, -1);
  int slots = 0;
  auto source_pose = [&](int f, const std::vector<int>& joints, bool keep) {
    const int src = f + first;
    for (const int j : joints) {
      const int p = m.joints[j].parent;
      Quat local;
      if (keep) {
        local = kept[size_t(f) * slots + slot[j]] = bvh_local_rotation(m, j, src);
      } else if (slot[j] >= 0) {
        local = kept[size_t(f) * slots + slot[j]];
      } else {
        local = bvh_local_rotation(m, j, src);
      }
      const Vec3 t = scale * bvh_local_translation(m, j, src);
      global[j] = p < 0 ? level * local : global[p] * local;
      position[j] = p < 0 ? level * t + lift : position[p] + global[p] * t;
    }
  };
  // Our heel and ball heights with the foot flat on the floor (the foot's solid at rest).
  const double our_heel = -lowest_point(target.bodypart(foot[0]), Transform{});
  const double our_ball = our_heel + ball_local[0].y;
  double ball_lift = 0.0;  // our ball goal is the source's ball raised by this much
  if (options.level_floor) {
    std::array<std::vector<Vec3>, 2> heel, ball;
    // Only the joints above the feet.
    std::vector<int> feet;
    {
      std::vector<char> mark(J, 0);
      for (int s = 0; s < 2; ++s)
        for (int j = ball_joint[s]; j >= 0 && !mark[j]; j = m.joints[j].parent) mark[j] = 1;
      for (int s = 0; s < 2; ++s)
        for (int j = heel_joint[s]; j >= 0 && !mark[j]; j = m.joints[j].parent) mark[j] = 1;
      for (int j = 0; j < J; ++j)
        if (mark[j]) {
          slot[j] = slots++;
          feet.push_back(j);
        }
    }
    kept.resize(size_t(frames) * slots);
    for (int f = 0; f < frames; ++f) {
      source_pose(f, feet, true);
      for (int s = 0; s < 2; ++s) {
        heel[s].push_back(position[heel_joint[s]]);
        ball[s].push_back(position[ball_joint[s]]);
      }
    }
    const SourceFloor floor = fit_source_floor(heel, ball, rep.source_fps);
    level = floor.level;
    lift.y = our_heel - floor.heel_height;
    ball_lift = our_ball - floor.ball_height - lift.y;
    rep.floor_tilt_degrees = floor.tilt_degrees;
    rep.floor_height = -lift.y;
    rep.source_heel_height = floor.heel_height + lift.y;
    rep.source_ball_height = floor.ball_height + lift.y;
  } else {
    rep.source_heel_height = our_heel;
    rep.source_ball_height = our_ball;
  }
  for (int f = 0; f < frames; ++f) {
    std::fill(moved.begin(), moved.end(), -1.0);
    source_pose(f, needed, false);
    for (int s = 0; s < 2; ++s) {
      out.source_heel[s][f] = position[heel_joint[s]];
      out.source_ball[s][f] = position[ball_joint[s]];
    }
    Vec3* rot = sf.rotations.data() + size_t(f) * n;
    achieved[0] = glm::normalize(global[map.source[0]] * align[0]);
    // The root where our hips land on the source's (the mid-points of the hip joints): the legs
    // then reach the source's ankles however the pelvis proportions differ.
    at[0] = sf.root[f] = 0.5 * (position[map.source[thigh[0]]] + position[map.source[thigh[1]]]) -
                         achieved[0] * hip_mid;
    rot[0] = quat_log(achieved[0]);
    for (int b = 1; b < n; ++b) {
      const Bodypart& part = target.bodypart(b);
      const int s = map.source[b];
      if (b == shin[0] || b == shin[1] || b == foot[0] || b == foot[1])
        continue;  // placed with its thigh
      if (b == thigh[0] || b == thigh[1]) {
        const int side = b == thigh[0] ? 0 : 1;
        const int k = shin[side], ft = foot[side];
        const Vec3 hip = at[part.parent] + achieved[part.parent] * part.offset;
        // A captured ball below the floor (marker noise) is put on it.
        double ball_height = position[ball_joint[side]].y + ball_lift;
        if (options.level_floor) ball_height = std::max(ball_height, our_ball);
        // The ankle goes to the source's; when the ankle's limits keep our foot from pitching
        // as far as the source's (a deep squat with the heel down) and so push our toes into
        // the floor, the ankle is raised until they are out of it.
        Vec3 ankle_goal = position[map.source[ft]];
        for (int pass = 0; pass < 3; ++pass) {
          const LegFit fit =
              fit_leg(global[s] * align[b], hip, ankle_goal, target.bodypart(k).offset,
                      target.bodypart(ft).offset, target.bodypart(k).joint);
          rot[b] = quat_log(place(b, glm::inverse(achieved[part.parent]) * fit.thigh_world));
          rot[k] =
              quat_log(place(k, axis_angle(unit_axis(target.bodypart(k).joint.axes[0]), fit.knee)));
          // The foot keeps the source's heading and roll; its pitch puts our ball at the
          // height of the source's.
          const Quat foot_world = pitch_foot(glm::normalize(global[map.source[ft]] * align[ft]),
                                             at[k] + achieved[k] * target.bodypart(ft).offset,
                                             ball_local[side], ball_height);
          rot[ft] = quat_log(place(ft, glm::normalize(glm::inverse(achieved[k]) * foot_world)));
          const double low =
              std::min(ball_height, our_ball) - (at[ft] + achieved[ft] * ball_local[side]).y;
          if (low < 1e-4) break;
          ankle_goal.y += low;
        }
        continue;
      }
      const Quat wanted = s >= 0 ? glm::normalize(global[s] * align[b])
                                 : achieved[part.parent];  // unmapped: rest rotation
      rot[b] = quat_log(place(b, glm::normalize(glm::inverse(achieved[part.parent]) * wanted)));
      // The toes' solid in the floor: bent up until it is not (the limits' report unchanged).
      if ((b == toes[0] || b == toes[1]) &&
          lowest_point(part, Transform{at[b], achieved[b]}) < -1e-4) {
        const Transform foot_world{at[part.parent], achieved[part.parent]};
        const double clamped = moved[b];
        const Vec3 axis = unit_axis(part.joint.axes[0]);
        double d[1];
        joint_from_quat(part.joint, quat_exp(rot[b]), d);
        rot[b] = quat_log(place(b, axis_angle(axis, toes_above_floor(part, foot_world, d[0]))));
        moved[b] = clamped;
      }
    }
    for (int b = 0; b < n; ++b) {
      if (moved[b] < 0.0) continue;
      out.clamped[f] |= uint64_t(1) << b;
      ++rep.clamping[b].frames;
      rep.clamping[b].max_degrees = std::max(rep.clamping[b].max_degrees, moved[b]);
    }
  }
  for (const ClampStats& cs : rep.clamping) {
    rep.clamped_joint_frames += cs.frames;
    rep.max_clamp_degrees = std::max(rep.max_clamp_degrees, cs.max_degrees);
  }

  return out;
}

}  // namespace shaker

#include "io/retarget.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/footsteps.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// The smallest rotation taking unit vector u to unit vector v.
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
    align[b] =
        glm::normalize(rotation_between(glm::normalize(base * ours), glm::normalize(theirs)) * base);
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

// The floor of the capture: CMU's is often tilted against the file's Y axis (the stance feet of
// 07_01.bvh climb 6 cm over a 3.7 m walk). A plane y = a + b x + c z is fitted to the lowest foot
// points of the frames where a foot is slow (least squares, twice, the second time without the
// points more than 2 cm off the first plane); the motion is rotated so the plane is level and
// shifted so it is y = 0.
void level_floor(const CharacterModel& target, Retargeted& r) {
  SampledFrames& sf = r.frames;
  const int n = target.bodypart_count(), frames = sf.frame_count;
  auto collect = [&](std::vector<Vec3>& contacts, std::vector<double>& lows) {
    contacts.clear();
    lows.assign(frames, 0.0);
    const SampledPrimitive clip(target, sf);
    Pose pose;
    std::vector<Transform> world(n);
    std::array<std::vector<Vec3>, 2> foot;
    for (int f = 0; f < frames; ++f) {
      clip.pose(clip.frame_time(f), pose);
      world_transforms(target, pose, world);
      double low = 1e300;
      for (int s = 0; s < 2; ++s) {
        const int fb = target.bodypart_index(s == 0 ? "L_Foot" : "R_Foot");
        const double y = foot_lowest_point(target, world, s);
        foot[s].push_back(Vec3(world[fb].translation.x, y, world[fb].translation.z));
        low = std::min(low, y);
      }
      lows[f] = low;
    }
    for (int s = 0; s < 2; ++s) {
      for (int f = 0; f < frames; ++f) {
        const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
        const Vec3 d = foot[s][b] - foot[s][a];
        const double speed = b > a ? std::hypot(d.x, d.z) * sf.fps / (b - a) : 0.0;
        if (speed < 0.2) contacts.push_back(foot[s][f]);
      }
    }
  };
  std::vector<Vec3> contacts;
  std::vector<double> lows;
  collect(contacts, lows);
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  for (const Vec3& c : contacts) {
    xmin = std::min(xmin, c.x), xmax = std::max(xmax, c.x);
    zmin = std::min(zmin, c.z), zmax = std::max(zmax, c.z);
  }
  Vec3 plane(0.0);  // a, b, c
  const bool spread = contacts.size() >= 20 && std::max(xmax - xmin, zmax - zmin) > 1.0;
  if (spread) {
    std::vector<char> keep(contacts.size(), 1);
    for (int pass = 0; pass < 2; ++pass) {
      Mat3 ata(0.0);
      Vec3 atb(0.0);
      for (size_t i = 0; i < contacts.size(); ++i) {
        if (!keep[i]) continue;
        const Vec3 row(1.0, contacts[i].x, contacts[i].z);
        ata += glm::outerProduct(row, row);
        atb += row * contacts[i].y;
      }
      if (std::abs(glm::determinant(ata)) < 1e-9) break;
      plane = glm::inverse(ata) * atb;
      for (size_t i = 0; i < contacts.size(); ++i)
        keep[i] = std::abs(contacts[i].y - (plane.x + plane.y * contacts[i].x +
                                            plane.z * contacts[i].z)) < 0.02;
    }
    // A capture floor is level to a few degrees; a steeper fit means the points were not floor.
    if (std::hypot(plane.y, plane.z) > 0.1) plane = Vec3(0.0);
  }
  if (plane.y != 0.0 || plane.z != 0.0) {
    const Quat level = rotation_between(glm::normalize(Vec3(-plane.y, 1.0, -plane.z)),
                                        Vec3(0, 1, 0));
    for (int f = 0; f < frames; ++f) {
      sf.root[f] = level * sf.root[f];
      Vec3& r0 = sf.rotations[size_t(f) * n];
      r0 = quat_log(level * quat_exp(r0));
    }
    for (int s = 0; s < 2; ++s) {
      for (Vec3& p : r.source_heel[s]) p = level * p;
      for (Vec3& p : r.source_ball[s]) p = level * p;
    }
    collect(contacts, lows);
  }
  r.report.floor_tilt_degrees =
      std::atan(std::hypot(plane.y, plane.z)) * kRadToDeg;
  // The floor height: the median lowest point of the slow feet (a foot at rest stands on the
  // floor), or with no slow foot at all a low percentile of every frame's lowest point.
  std::vector<double> contact_y;
  for (const Vec3& c : contacts) contact_y.push_back(c.y);
  r.report.floor_height =
      contact_y.size() >= 10 ? percentile(contact_y, 0.5) : percentile(lows, 0.05);
  for (Vec3& p : sf.root) p.y -= r.report.floor_height;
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
  if (!(units > 1e-9)) throw Error(SourceLocation{m.source, 0, 0}, "the source legs have no length");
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

  std::vector<Quat> achieved(n);
  for (int f = 0; f < frames; ++f) {
    const int src = f + first;
    for (int j = 0; j < J; ++j) {
      const int p = m.joints[j].parent;
      const Quat local = bvh_local_rotation(m, j, src);
      const Vec3 t = bvh_local_translation(m, j, src);
      global[j] = p < 0 ? local : global[p] * local;
      position[j] = p < 0 ? t : position[p] + global[p] * t;
    }
    for (int s = 0; s < 2; ++s) {
      out.source_heel[s][f] = scale * position[heel_joint[s]];
      out.source_ball[s][f] = scale * position[ball_joint[s]];
    }
    Vec3* rot = sf.rotations.data() + size_t(f) * n;
    achieved[0] = glm::normalize(global[map.source[0]] * align[0]);
    rot[0] = quat_log(achieved[0]);
    sf.root[f] = scale * position[map.source[0]];
    for (int b = 1; b < n; ++b) {
      const Bodypart& part = target.bodypart(b);
      const int s = map.source[b];
      Quat local = identity_quat();
      if (s >= 0) {
        const Quat wanted = global[s] * align[b];
        local = glm::normalize(glm::inverse(achieved[part.parent]) * wanted);
        double d[3];
        joint_from_quat(part.joint, local, d);
        const Quat projected = joint_to_quat(part.joint, d);
        if (joint_clamp(part.joint, d)) {
          local = joint_to_quat(part.joint, d);
          const double deg = angle_between(projected, local) * kRadToDeg;
          ClampStats& cs = rep.clamping[b];
          ++cs.frames;
          cs.max_degrees = std::max(cs.max_degrees, deg);
        } else {
          local = projected;
        }
      }
      achieved[b] = achieved[part.parent] * local;
      rot[b] = quat_log(local);
    }
  }
  for (const ClampStats& cs : rep.clamping) {
    rep.clamped_joint_frames += cs.frames;
    rep.max_clamp_degrees = std::max(rep.max_clamp_degrees, cs.max_degrees);
  }

  level_floor(target, out);
  return out;
}

}  // namespace shaker

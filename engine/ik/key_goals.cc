#include "ik/key_goals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "ik/solver.h"
#include "skeleton/forward_kinematics.h"
#include "style/base_motion_clip.h"
#include "style/style_validator.h"

namespace shaker::ik {

namespace {

// The actor's frame (origin on the floor under the root at rest) in the frame the base motion's
// curves are written in, whose floor is y = 0.
Vec3 motion_frame_point(const CharacterModel& m, const Vec3& p) {
  const Vec3 root = m.bodypart(0).offset;
  return p + Vec3(root.x, 0.0, root.z);
}

// The bodyparts the key's goals move: those on a goal's chain that the key does not give.
std::vector<char> moved_bodyparts(const CharacterModel& m, const PoseKey& key) {
  std::vector<char> moved(size_t(m.bodypart_count()), 0);
  for (const KeyGoal& g : key.goals) {
    for (int b : key_goal_chain(m, g.handle.bodypart)) moved[b] = 1;
  }
  for (const JointValue& j : key.joints) moved[j.bodypart] = 0;
  return moved;
}

std::vector<char> live_of(const CharacterModel& m, const std::vector<char>& moved) {
  std::vector<char> live(size_t(m.dof_count()), 0);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    if (!moved[b]) continue;
    const int first = m.first_dof(b);
    for (int d = 0; d < dof_count(m.bodypart(b).joint.type); ++d) live[first + d] = 1;
  }
  return live;
}

// `held` with the key's values applied, and the root where the base motion's curves put it at
// the key's time (no goal moves the root, so its curve is the one the keys give).
Pose key_pose(const CharacterModel& m, const Pose& held, const PoseKey& key, const Clip& curves) {
  Pose p = held;
  for (const JointValue& j : key.joints) {
    p.rotations[j.bodypart] = joint_value_rotation(m, j.bodypart, j.dofs);
  }
  Pose at_time = m.rest_pose();
  curves.pose(key.time, at_time);
  p.root = at_time.root;
  p.rotations[0] = at_time.rotations[0];
  return p;
}

std::vector<ConstraintPtr> goal_constraints(const CharacterModel& m, const PoseKey& key) {
  std::vector<ConstraintPtr> cs;
  for (const KeyGoal& g : key.goals) {
    const ActorPoint handle{0, g.handle.bodypart, g.handle.point};
    const Vec3 target = motion_frame_point(m, g.target);
    if (g.kind == KeyGoalKind::kPosition) {
      cs.push_back(std::make_shared<NailConstraint>(handle, target, 0));
    } else {
      cs.push_back(std::make_shared<AimConstraint>(handle, g.axis, target, 0));
    }
  }
  return cs;
}

// How far the goal is from met in `pose`: metres for a position, radians for an aim.
double goal_residual(const CharacterModel& m, const Pose& pose, const KeyGoal& g) {
  Transform world[kMaxBodyparts];
  world_transforms(m, pose, std::span<Transform>(world, m.bodypart_count()));
  const Transform& frame = world[g.handle.bodypart];
  const Vec3 handle = frame.apply(g.handle.point);
  const Vec3 target = motion_frame_point(m, g.target);
  if (g.kind == KeyGoalKind::kPosition) return glm::length(handle - target);
  const Vec3 to = target - handle;
  if (glm::length(to) < 1e-9) return kPi;  // nothing to aim at from the handle itself
  const double c = glm::dot(glm::normalize(frame.rotation * g.axis), glm::normalize(to));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string point_text(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
  return buf;
}

std::string unmet_message(const CharacterModel& m, const KeyGoal& g, double residual,
                          const std::vector<char>& moved) {
  std::string names;
  for (int b : key_goal_chain(m, g.handle.bodypart)) {
    if (moved[b]) names += (names.empty() ? "" : ", ") + m.bodypart(b).name;
  }
  const std::string target = point_text(g.target);
  if (g.kind == KeyGoalKind::kPosition) {
    return "expected " + g.handle.handle + " within 1 mm of its target " + target + ", found it " +
           fixed(residual * 1000.0, 1) + " mm away (moving " + names + ")";
  }
  return "expected " + g.handle.handle + " to aim within 0.1 degrees of " + target + ", found it " +
         fixed(residual * kRadToDeg, 2) + " degrees off (moving " + names + ")";
}

// Where a goal's failure is reported: its line, or a path naming it.
struct GoalSite {
  const StyleLocations* where;
  const std::string* style;
  size_t base_motion, key;
};

[[noreturn]] void unmet(const GoalSite& site, const BaseMotion& b, size_t goal,
                        const std::string& message) {
  const BaseMotionLocations* bw = site.where && site.base_motion < site.where->base_motions.size()
                                      ? &site.where->base_motions[site.base_motion]
                                      : nullptr;
  if (bw && site.key < bw->goals.size() && goal < bw->goals[site.key].size() &&
      bw->goals[site.key][goal].goal.line > 0) {
    throw Error(bw->goals[site.key][goal].goal, message);
  }
  throw Error("style '" + *site.style + "': base motion '" + b.name + "', key " +
              std::to_string(site.key + 1) + ": " + message);
}

// Solves one key's goals from `start`; returns the pose that meets them.
Pose solve_key(const CharacterModel& m, const PoseKey& key, const Pose& start,
               const std::vector<char>& moved, Solver& solver, const GoalSite& site,
               const BaseMotion& b) {
  std::vector<IkActor> actors(1);
  actors[0].model = &m;
  actors[0].pose = start;
  actors[0].reference = &start;
  actors[0].live = live_of(m, moved);
  solver.solve(actors, goal_constraints(m, key));
  for (size_t g = 0; g < key.goals.size(); ++g) {
    const KeyGoal& goal = key.goals[g];
    const double r = goal_residual(m, actors[0].pose, goal);
    const double tolerance =
        goal.kind == KeyGoalKind::kPosition ? kKeyGoalPositionTolerance : kKeyGoalAimTolerance;
    if (!(r <= tolerance)) unmet(site, b, g, unmet_message(m, goal, r, moved));
  }
  return actors[0].pose;
}

BaseMotion resolve_base_motion(const BaseMotion& b, const CharacterModel& m, Solver& solver,
                               GoalSite site) {
  BaseMotion out = b;
  BaseMotion curves = b;  // the keys' own values: the root's curve, which no goal changes
  for (PoseKey& k : curves.keys) k.goals.clear();
  const ClipPtr clip = base_motion_clip(curves, m);
  Pose held = m.rest_pose();
  for (size_t k = 0; k < out.keys.size(); ++k) {
    PoseKey& key = out.keys[k];
    Pose pose = key_pose(m, held, key, *clip);
    if (!key.goals.empty()) {
      site.key = k;
      const std::vector<char> moved = moved_bodyparts(m, key);
      pose = solve_key(m, key, pose, moved, solver, site, b);
      for (int part = 0; part < m.bodypart_count(); ++part) {
        if (!moved[part]) continue;
        const int channel[1] = {part};
        key.joints.push_back({part, frame_from_pose(m, pose, channel)});
      }
      key.goals.clear();
    }
    held = pose;
  }
  return out;
}

}  // namespace

Style resolve_key_goals(const Style& style, const CharacterModel& model,
                        const StyleLocations* where) {
  const std::vector<Error> errors = validate_style(style, model, nullptr, where);
  if (!errors.empty()) throw errors.front();
  Style out = style;
  Solver solver;
  for (size_t i = 0; i < out.base_motions.size(); ++i) {
    if (!out.base_motions[i].has_goals()) continue;
    out.base_motions[i] =
        resolve_base_motion(style.base_motions[i], model, solver, {where, &style.name, i, 0});
  }
  return out;
}

}  // namespace shaker::ik

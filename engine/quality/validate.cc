// Everything measure_motion refuses, checked before it measures anything.
#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "quality/measures.h"

namespace shaker::quality {

namespace {

[[noreturn]] void fail(const std::string& what) { throw Error("quality: " + what); }

std::string frame_range(int frames) {
  return frames == 0 ? "the motion has no frames"
                     : "the motion has frames 0.." + std::to_string(frames - 1);
}

void validate_poses(const MotionFrames& motion) {
  const CharacterModel& model = *motion.model;
  for (size_t f = 0; f < motion.poses.size(); ++f) {
    const Pose& pose = motion.poses[f];
    const std::string at = "frame " + std::to_string(f) + ": ";
    if (!is_finite(pose.root)) fail(at + "the root translation is not finite");
    for (int b = 0; b < model.bodypart_count(); ++b) {
      const Quat& q = pose.rotations[b];
      const double norm = std::sqrt(glm::dot(q, q));
      if (!is_finite(q) || !(std::abs(norm - 1.0) <= 1e-6))
        fail(at + "the rotation of '" + model.bodypart(b).name +
             "' is not a unit quaternion (|q| = " + format_number(norm) + ")");
    }
  }
}

void require_handle(const CharacterModel& model, const std::string& name, const std::string& who) {
  if (model.find_handle(name) >= 0) return;
  std::vector<std::string> names;
  for (const Handle& h : model.handles()) names.push_back(h.name);
  fail(who + " names unknown handle " + describe_token(name) + did_you_mean(name, names));
}

void validate_plants(const MotionFrames& motion, std::span<const Plant> plants) {
  const int frames = int(motion.poses.size());
  for (size_t i = 0; i < plants.size(); ++i) {
    const Plant& p = plants[i];
    const std::string who = "plant " + std::to_string(i) + " (" + p.handle + " frames " +
                            std::to_string(p.first_frame) + ".." + std::to_string(p.last_frame) +
                            ")";
    require_handle(*motion.model, p.handle, who);
    if (p.first_frame > p.last_frame) fail(who + " ends before it starts");
    if (!std::isfinite(p.surface)) fail(who + " stands on a surface whose height is not finite");
    if (p.first_frame < 0 || p.last_frame >= frames)
      fail(who + " lies outside the motion: " + frame_range(frames));
    for (size_t j = 0; j < i; ++j) {
      const Plant& q = plants[j];
      if (q.handle == p.handle && q.first_frame <= p.last_frame && p.first_frame <= q.last_frame)
        fail(who + " overlaps plant " + std::to_string(j) + " of the same handle (frames " +
             std::to_string(std::max(p.first_frame, q.first_frame)) + ".." +
             std::to_string(std::min(p.last_frame, q.last_frame)) + ")");
    }
  }
}

void validate_goal(const MotionFrames& motion, const Goal& g, const std::string& who) {
  require_handle(*motion.model, g.handle, who);
  if (!std::isfinite(g.time)) fail(who + " has a time that is not finite");
  if (!is_finite(g.target)) fail(who + " has a target that is not finite");
  if (!is_finite(g.axis)) fail(who + " has an axis that is not finite");
  if (!std::isfinite(g.tolerance) || g.tolerance < 0.0)
    fail(who + " has tolerance " + format_number(g.tolerance) + "; expected a finite value >= 0");
  if (g.kind == GoalKind::kDirection && !(glm::length(g.axis) > 0.0))
    fail(who + " is a direction goal with a zero axis");
  const int frames = int(motion.poses.size());
  const double frame = std::round((g.time - motion.start) * motion.fps);
  if (!(frame >= 0.0 && frame <= frames - 1.0))
    fail(who + " at " + format_number(g.time) + " s lies outside the motion (" +
         (frames == 0 ? std::string("no frames")
                      : format_number(motion.start) + ".." +
                            format_number(motion.start + (frames - 1) / motion.fps) + " s") +
         ")");
}

void validate_goals(const MotionFrames& motion, std::span<const Goal> goals) {
  std::set<std::string> names;
  for (size_t i = 0; i < goals.size(); ++i) {
    const Goal& g = goals[i];
    const std::string who =
        "goal " + std::to_string(i) + (g.name.empty() ? "" : " " + describe_token(g.name));
    if (g.name.empty()) fail(who + " has no name");
    if (!names.insert(g.name).second) fail(who + " repeats the name of an earlier goal");
    validate_goal(motion, g, who);
  }
}

}  // namespace

void validate_inputs(const MotionFrames& motion, std::span<const Plant> plants,
                     std::span<const Goal> goals, const MetricOptions& options) {
  if (motion.model == nullptr) fail("the motion has no character model");
  if (!(motion.fps > 0.0) || !std::isfinite(motion.fps))
    fail("frame rate " + format_number(motion.fps) + " is not positive and finite");
  if (!std::isfinite(motion.start)) fail("the motion's start time is not finite");
  if (!std::isfinite(options.floor_height)) fail("the floor height is not finite");
  validate_poses(motion);
  validate_plants(motion, plants);
  validate_goals(motion, goals);
}

}  // namespace shaker::quality
